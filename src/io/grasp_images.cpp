#include "tabletop/io/grasp_images.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <sstream>

#include "image_file.hpp"
#include "tabletop/core/error.hpp"
#include "tabletop/core/inputs.hpp"

namespace fs = std::filesystem;

namespace tabletop::io {
namespace {

[[noreturn]] void fail(const fs::path& path, const std::string& what) {
  throw DataError(path.string() + ": " + what);
}
[[noreturn]] void fail_line(const fs::path& path, int line, const std::string& what) {
  throw DataError(path.string() + ":" + std::to_string(line) + ": " + what);
}

cv::Mat read_any(const fs::path& path, int flags) {
  return detail::read_image_file(path, flags, "image file");
}

// Numbers of one line split on `sep` (whitespace when sep is ' '); false if any is not a number.
bool parse_numbers(const std::string& line, char sep, std::vector<double>* out) {
  out->clear();
  std::string text = line;
  if (sep != ' ') std::replace(text.begin(), text.end(), sep, ' ');
  std::istringstream in(text);
  std::string tok;
  while (in >> tok) {
    char* end = nullptr;
    const double v = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0') return false;
    out->push_back(v);
  }
  return true;
}

GraspRectangle rectangle(const Eigen::Vector2d& c, double angle, double opening, double jaw) {
  GraspRectangle g;
  g.centre = c, g.angle_rad = angle, g.opening_px = opening, g.jaw_px = jaw;
  const Eigen::Vector2d u(std::cos(angle), -std::sin(angle));  // y down: ccw as displayed
  const Eigen::Vector2d v(-u.y(), u.x());
  const Eigen::Vector2d a = 0.5 * opening * u, b = 0.5 * jaw * v;
  g.corners = {c - a - b, c + a - b, c + a + b, c - a + b};
  return g;
}

}  // namespace

RgbImage read_rgb_image(const fs::path& path) {
  const cv::Mat bgr = read_any(path, cv::IMREAD_COLOR);
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  RgbImage out{rgb.cols, rgb.rows, {}};
  out.rgb.assign(rgb.data, rgb.data + rgb.total() * 3);
  return out;
}

Mask read_mask_image(const fs::path& path) {
  const cv::Mat g = read_any(path, cv::IMREAD_GRAYSCALE);
  Mask m(g.cols, g.rows, 0);
  for (int y = 0; y < g.rows; ++y)
    for (int x = 0; x < g.cols; ++x) m.at(x, y) = g.at<std::uint8_t>(y, x) != 0;
  return m;
}

std::vector<GraspRectangle> read_jacquard_grasps(const fs::path& path) {
  std::ifstream in(path);
  if (!in) fail(path, "cannot open the grasp file");
  note_input(path);
  std::vector<GraspRectangle> out;
  std::string line;
  std::vector<double> v;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (!parse_numbers(line, ';', &v) || v.size() != 5)
      fail_line(path, n, "expected x;y;theta_deg;opening;jaw_size, got '" + line + "'");
    for (double x : v)
      if (!std::isfinite(x)) fail_line(path, n, "a value is not finite: '" + line + "'");
    if (v[3] < 0 || v[4] < 0) fail_line(path, n, "a negative size: '" + line + "'");
    // Jacquard's theta turns clockwise as displayed (image y down); angle_rad counter-clockwise.
    out.push_back(rectangle({v[0], v[1]}, -v[2] * 3.14159265358979323846 / 180, v[3], v[4]));
  }
  if (out.empty()) fail(path, "no grasps in the file");
  return out;
}

std::vector<GraspRectangle> read_cornell_grasps(const fs::path& path) {
  std::ifstream in(path);
  if (!in) fail(path, "cannot open the grasp file");
  note_input(path);
  std::vector<Eigen::Vector2d> corners;
  std::string line;
  std::vector<double> v;
  int n = 0;
  for (n = 1; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (!parse_numbers(line, ' ', &v) || v.size() != 2)
      fail_line(path, n, "expected two numbers 'x y', got '" + line + "'");
    corners.emplace_back(v[0], v[1]);
  }
  if (corners.size() % 4 != 0)
    fail(path, std::to_string(corners.size()) + " corner lines: not a multiple of 4");
  std::vector<GraspRectangle> out;
  for (std::size_t k = 0; k < corners.size(); k += 4) {
    bool finite = true;
    for (int j = 0; j < 4; ++j) finite = finite && corners[k + j].allFinite();
    if (!finite) continue;
    // Corners 0-1 and 2-3 are the jaw (plate) edges in Cornell's files; 1-2 spans the opening.
    const Eigen::Vector2d c = (corners[k] + corners[k + 1] + corners[k + 2] + corners[k + 3]) / 4;
    const Eigen::Vector2d opening = corners[k + 2] - corners[k + 1];
    const double jaw = (corners[k + 1] - corners[k]).norm();
    GraspRectangle g = rectangle(c, std::atan2(-opening.y(), opening.x()), opening.norm(), jaw);
    for (int j = 0; j < 4; ++j) g.corners[static_cast<std::size_t>(j)] = corners[k + j];
    out.push_back(g);
  }
  return out;
}

namespace {

// Every regular file under `dir` whose name ends in `suffix`, sorted. Folders may be symbolic
// links (e.g. one link per object): followed, each real folder and file once, so a link cycle
// neither loops nor duplicates a view.
std::vector<fs::path> files_ending(const fs::path& dir, const std::string& suffix) {
  if (!fs::is_directory(dir)) fail(dir, "not a directory");
  std::vector<fs::path> found;
  std::set<fs::path> seen_dirs{fs::canonical(dir)}, seen_files;
  for (auto it =
           fs::recursive_directory_iterator(dir, fs::directory_options::follow_directory_symlink);
       it != fs::recursive_directory_iterator(); ++it) {
    std::error_code ec;
    const fs::path real = fs::canonical(it->path(), ec);
    if (ec) continue;  // a broken link
    if (it->is_directory()) {
      if (!seen_dirs.insert(real).second) it.disable_recursion_pending();
      continue;
    }
    const std::string name = it->path().filename().string();
    if (it->is_regular_file() && name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0 &&
        seen_files.insert(real).second)
      found.push_back(it->path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace

std::vector<LabelledImage> load_jacquard(const fs::path& dir) {
  const std::vector<fs::path> rgbs = files_ending(dir, "_RGB.png");
  if (rgbs.empty()) fail(dir, "no Jacquard views (*_RGB.png) found");
  std::vector<LabelledImage> out;
  for (const auto& rgb : rgbs) {
    const std::string file = rgb.filename().string();
    const std::string stem = file.substr(0, file.size() - 8);
    const fs::path mask_path = rgb.parent_path() / (stem + "_mask.png");
    const fs::path grasp_path = rgb.parent_path() / (stem + "_grasps.txt");
    LabelledImage li;
    li.name = stem;
    li.image = read_rgb_image(rgb);
    li.mask = read_mask_image(mask_path);
    if (li.mask.width != li.image.width || li.mask.height != li.image.height)
      fail(mask_path, "mask of " + std::to_string(li.mask.width) + " x " +
                          std::to_string(li.mask.height) + " for an image of " +
                          std::to_string(li.image.width) + " x " + std::to_string(li.image.height));
    if (std::none_of(li.mask.data.begin(), li.mask.data.end(), [](auto v) { return v != 0; }))
      fail(mask_path, "the mask has no object pixel");
    if (!fs::exists(grasp_path)) fail(grasp_path, "no such grasp file");
    li.grasps = read_jacquard_grasps(grasp_path);
    out.push_back(std::move(li));
  }
  return out;
}

LabelledImage load_cornell(const fs::path& rgb_png) {
  const std::string file = rgb_png.filename().string();
  if (file.size() < 6 || file.compare(file.size() - 5, 5, "r.png") != 0)
    fail(rgb_png, "not a Cornell image name (pcdNNNNr.png)");
  const std::string stem = file.substr(0, file.size() - 5);
  LabelledImage li;
  li.name = stem;
  li.image = read_rgb_image(rgb_png);
  const fs::path pos = rgb_png.parent_path() / (stem + "cpos.txt");
  if (!fs::exists(pos)) fail(pos, "no such grasp file");
  li.grasps = read_cornell_grasps(pos);
  return li;
}

std::vector<LabelledImage> load_cornell_dir(const fs::path& dir) {
  std::vector<LabelledImage> out;
  for (const auto& rgb : files_ending(dir, "r.png"))
    if (rgb.filename().string().rfind("pcd", 0) == 0) out.push_back(load_cornell(rgb));
  if (out.empty()) fail(dir, "no Cornell images (pcdNNNNr.png) found");
  return out;
}

namespace {

std::string encoded(const cv::Mat& m) {
  std::vector<unsigned char> bytes;
  if (!cv::imencode(".png", m, bytes)) throw std::runtime_error("png_bytes: OpenCV cannot encode");
  return std::string(bytes.begin(), bytes.end());
}

}  // namespace

std::string png_bytes(const RgbImage& image) {
  check_image(image, "png_bytes");
  cv::Mat bgr(image.height, image.width, CV_8UC3);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::size_t k = image.index(x, y);
      bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(image.rgb[k + 2], image.rgb[k + 1], image.rgb[k]);
    }
  return encoded(bgr);
}

std::string png_bytes(const Mask& mask) {
  check_mask(mask, mask.width, mask.height, "png_bytes");
  cv::Mat grey(mask.height, mask.width, CV_8UC1);
  for (int y = 0; y < mask.height; ++y)
    for (int x = 0; x < mask.width; ++x) grey.at<unsigned char>(y, x) = mask.at(x, y) ? 255 : 0;
  return encoded(grey);
}

}  // namespace tabletop::io
