#include "tabletop/io/ycb_video.hpp"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "image_file.hpp"
#include "tabletop/core/error.hpp"
#include "tabletop/core/inputs.hpp"

namespace tabletop::io {

namespace fs = std::filesystem;

std::vector<std::string> ycb_video_model_names(const fs::path& models_dir) {
  if (!fs::is_directory(models_dir))
    throw DataError(models_dir.string() + ": no such folder of YCB-Video models");
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(models_dir))
    if (e.is_directory()) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  if (names.empty()) throw DataError(models_dir.string() + ": no model folders");
  return names;
}

std::vector<std::string> ycb_video_frame_ids(const fs::path& frames_dir) {
  if (!fs::is_directory(frames_dir))
    throw DataError(frames_dir.string() + ": no such folder of YCB-Video frames");
  const std::string suffix = "-meta.json";
  std::vector<std::string> ids;
  for (const auto& e : fs::directory_iterator(frames_dir)) {
    const std::string f = e.path().filename().string();
    if (f.size() > suffix.size() && f.compare(f.size() - suffix.size(), suffix.size(), suffix) == 0)
      ids.push_back(f.substr(0, f.size() - suffix.size()));
  }
  std::sort(ids.begin(), ids.end());
  if (ids.empty()) throw DataError(frames_dir.string() + ": no <id>-meta.json frames");
  return ids;
}

namespace {

cv::Mat read_image(const fs::path& path) {
  return detail::read_image_file(path, cv::IMREAD_UNCHANGED, "file");
}

double number(const nlohmann::json& j, const fs::path& file, const std::string& field) {
  if (!j.is_number()) throw DataError(file.string() + ": " + field + ": not a number");
  return j.get<double>();
}

// A value that may be stored as a scalar or as a one-element array (MATLAB exports).
const nlohmann::json& scalar(const nlohmann::json& j) {
  return (j.is_array() && j.size() == 1) ? j[0] : j;
}

}  // namespace

YcbVideoFrame read_ycb_video_frame(const fs::path& frames_dir, const std::string& id,
                                   const std::vector<std::string>& model_names) {
  YcbVideoFrame f;
  f.id = id;
  const fs::path meta_path = frames_dir / (id + "-meta.json");
  nlohmann::json meta;
  {
    std::ifstream in(meta_path);
    if (!in) throw DataError(meta_path.string() + ": no such file");
    note_input(meta_path);
    try {
      in >> meta;
    } catch (const nlohmann::json::exception& e) {
      throw DataError(meta_path.string() + ": invalid JSON: " + e.what());
    }
  }
  for (const char* key : {"cls_indexes", "poses", "intrinsic_matrix", "factor_depth"})
    if (!meta.contains(key)) throw DataError(meta_path.string() + ": " + key + ": missing");
  const auto& k = meta["intrinsic_matrix"];
  if (!k.is_array() || k.size() != 3 || !k[0].is_array() || k[0].size() != 3 || !k[1].is_array() ||
      k[1].size() != 3)
    throw DataError(meta_path.string() + ": intrinsic_matrix: not a 3 x 3 matrix");
  f.fx = number(k[0][0], meta_path, "intrinsic_matrix[0][0]");
  f.cx = number(k[0][2], meta_path, "intrinsic_matrix[0][2]");
  f.fy = number(k[1][1], meta_path, "intrinsic_matrix[1][1]");
  f.cy = number(k[1][2], meta_path, "intrinsic_matrix[1][2]");
  if (!(f.fx > 0) || !(f.fy > 0))
    throw DataError(meta_path.string() + ": intrinsic_matrix: focal lengths " +
                    std::to_string(f.fx) + ", " + std::to_string(f.fy) + " (must be > 0)");
  const double factor = number(scalar(meta["factor_depth"]), meta_path, "factor_depth");
  if (!(factor > 0))
    throw DataError(meta_path.string() + ": factor_depth: " + std::to_string(factor) +
                    " (must be > 0)");

  // cls_indexes: a list (or a scalar for one object); poses: 3 x 4 x n (MATLAB order) or
  // n x 3 x 4.
  nlohmann::json cls = meta["cls_indexes"];
  if (!cls.is_array()) cls = nlohmann::json::array({cls});
  const auto& poses = meta["poses"];
  const std::size_t n = cls.size();
  auto pose_entry = [&](std::size_t obj, int r, int c) -> const nlohmann::json& {
    if (poses.is_array() && poses.size() == n && poses[obj].is_array() && poses[obj].size() == 3 &&
        poses[obj][r].is_array() && poses[obj][r].size() == 4)
      return poses[obj][r][c];
    if (poses.is_array() && poses.size() == 3 && poses[r].is_array() && poses[r].size() == 4 &&
        poses[r][c].is_array() && poses[r][c].size() == n)
      return poses[r][c][obj];
    if (n == 1 && poses.is_array() && poses.size() == 3 && poses[r].is_array() &&
        poses[r].size() == 4)
      return poses[r][c];
    throw DataError(meta_path.string() + ": poses: not " + std::to_string(n) + " 3 x 4 matrices");
  };
  for (std::size_t o = 0; o < n; ++o) {
    YcbVideoObject obj;
    const double ci = number(scalar(cls[o]), meta_path, "cls_indexes[" + std::to_string(o) + "]");
    obj.class_index = static_cast<int>(ci);
    if (obj.class_index != ci || obj.class_index < 1 ||
        obj.class_index > static_cast<int>(model_names.size()))
      throw DataError(meta_path.string() + ": cls_indexes[" + std::to_string(o) +
                      "]: " + std::to_string(ci) + " is not a model index (1 to " +
                      std::to_string(model_names.size()) + ")");
    obj.model = model_names[static_cast<std::size_t>(obj.class_index - 1)];
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) m(r, c) = number(pose_entry(o, r, c), meta_path, "poses");
    const Eigen::Matrix3d rot = m.topLeftCorner<3, 3>();
    if ((rot.transpose() * rot - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-4 ||
        rot.determinant() < 0)
      throw DataError(meta_path.string() + ": poses[" + std::to_string(o) +
                      "]: not a rotation (R^T R != I or det < 0)");
    obj.camera_from_object.matrix() = m;
    f.objects.push_back(obj);
  }

  const fs::path depth_path = frames_dir / (id + "-depth.png");
  const fs::path label_path = frames_dir / (id + "-label.png");
  const cv::Mat depth = read_image(depth_path), label = read_image(label_path);
  if (depth.channels() != 1 || depth.depth() != CV_16U)
    throw DataError(depth_path.string() + ": not a one-channel 16-bit depth image");
  if (label.channels() != 1 || label.depth() != CV_8U)
    throw DataError(label_path.string() + ": not a one-channel 8-bit label image");
  if (label.rows != depth.rows || label.cols != depth.cols)
    throw DataError(label_path.string() + ": " + std::to_string(label.cols) + " x " +
                    std::to_string(label.rows) + ", but the depth image is " +
                    std::to_string(depth.cols) + " x " + std::to_string(depth.rows));
  f.width = depth.cols, f.height = depth.rows;
  f.depth_m.resize(static_cast<std::size_t>(f.width) * f.height);
  f.label.resize(f.depth_m.size());
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * f.width + u;
      const std::uint16_t d = depth.at<std::uint16_t>(v, u);
      f.depth_m[i] = d ? static_cast<float>(d / factor) : NAN;
      f.label[i] = label.at<std::uint8_t>(v, u);
    }
  return f;
}

std::vector<Eigen::Vector3d> read_xyz_points(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw DataError(path.string() + ": no such file");
  note_input(path);
  std::vector<Eigen::Vector3d> pts;
  std::string line;
  for (int ln = 1; std::getline(in, line); ++ln) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream is(line);
    Eigen::Vector3d p;
    std::string rest;
    if (!(is >> p.x() >> p.y() >> p.z()) || (is >> rest) || !p.allFinite())
      throw DataError(path.string() + ":" + std::to_string(ln) + ": '" + line +
                      "' is not three finite numbers x y z");
    pts.push_back(p);
  }
  if (pts.empty()) throw DataError(path.string() + ": no points");
  return pts;
}

}  // namespace tabletop::io
