#include "objects/object_views.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "recorded/recorded_scenes.hpp"
#include "tabletop/core/console_capture.hpp"
#include "tabletop/core/error.hpp"
#include "tabletop/io/mesh_io.hpp"
#include "tabletop/io/npy.hpp"
#include "tabletop/io/ycb_video.hpp"
#include "tabletop/shape/surface.hpp"
#include "tabletop/synth/household_meshes.hpp"

namespace tabletop::studies::objects {

namespace fs = std::filesystem;

namespace {

// ---- Objects: procedural household shapes (dimensions of common items), the YCB scans, or a
// user's mesh file.
const std::vector<std::string> kProcedural{"box_cereal", "box_cereal_lying", "box_tea",      "can",
                                           "can_lying",  "bottle",           "bottle_lying", "cup",
                                           "mug"};
const std::vector<std::string> kYcb{
    "YcbBanana",        "YcbCrackerBox",    "YcbFoamBrick",  "YcbGelatinBox", "YcbMasterChefCan",
    "YcbMustardBottle", "YcbPottedMeatCan", "YcbPowerDrill", "YcbScissors",   "YcbTomatoSoupCan"};
const std::vector<std::string> kMeshExtensions{".obj", ".ply", ".stl", ".off"};

TriangleMesh procedural_mesh(const std::string& name) {
  using namespace synth;
  if (name == "box_cereal") return box_mesh(0.19, 0.065, 0.27);
  if (name == "box_cereal_lying") return lying(box_mesh(0.19, 0.065, 0.27));
  if (name == "box_tea") return box_mesh(0.13, 0.075, 0.07);
  if (name == "can") return cylinder_mesh(0.033, 0.122);
  if (name == "can_lying") return lying(cylinder_mesh(0.033, 0.122));
  if (name == "bottle") return bottle_mesh(0.035, 0.013, 0.15, 0.05, 0.24);
  if (name == "bottle_lying") return lying(bottle_mesh(0.035, 0.013, 0.15, 0.05, 0.24));
  if (name == "cup") return cup_mesh(0.04, 0.004, 0.006, 0.095);
  if (name == "mug") return mug_mesh(0.04, 0.005, 0.008, 0.095, 0.03, 0.007);
  throw std::logic_error("no procedural object " + name);
}

// YCB-Video's models are point samples (2,621 per model): meshed once by Poisson at depth 7
// with PCA normals (16 neighbours) turned away from the sample's centroid. Right for convex
// shapes (cans, boxes, bottles); a concave part (a mug's inside, a bowl) gets inward normals
// turned out, so its mesh is a rough hull there.
constexpr const char* kYcbVideoPrefix = "ycb_video/";

TriangleMesh ycb_video_mesh(const fs::path& points_file) {
  const std::vector<Eigen::Vector3d> pts = io::read_xyz_points(points_file);
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& q : pts) c += q;
  c /= static_cast<double>(pts.size());
  std::vector<Eigen::Vector3d> normals = shape::estimate_normals(pts, 16, c);
  for (auto& n : normals) n = -n;  // estimate_normals faces the centroid: turn them outwards
  shape::PoissonParams pp;
  pp.depth = 7;
  const ConsoleCapture quiet;  // PCL's Poisson prints "Vertex pair not in list" for some models
  return shape::poisson_mesh(pts, normals, {}, pp);
}

bool is_mesh_path(const std::string& s) {
  std::string ext = fs::path(s).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return std::find(kMeshExtensions.begin(), kMeshExtensions.end(), ext) != kMeshExtensions.end();
}

}  // namespace

std::vector<std::string> catalogue() {
  std::vector<std::string> all = kProcedural;
  all.insert(all.end(), kYcb.begin(), kYcb.end());
  return all;
}

std::vector<Object> load(const std::vector<std::string>& entries, const harness::RunEnv& env,
                         const Params& p) {
  std::vector<Object> out;
  for (const auto& entry : entries) {
    Object o;
    if (std::find(kProcedural.begin(), kProcedural.end(), entry) != kProcedural.end()) {
      o = {entry, "procedural", procedural_mesh(entry)};
    } else if (std::find(kYcb.begin(), kYcb.end(), entry) != kYcb.end()) {
      if (env.data_root.empty())
        throw DataError("objects: " + entry +
                        " needs the data root (ycb_meshes/); none found: pass --data-root or set "
                        "TABLETOP_DATA");
      o = {entry, "ycb", io::read_mesh(env.data_root / "ycb_meshes" / entry / "mesh.obj")};
    } else if (entry.rfind(kYcbVideoPrefix, 0) == 0) {
      const std::string model = entry.substr(std::string(kYcbVideoPrefix).size());
      if (env.data_root.empty())
        throw DataError("objects: " + entry +
                        " needs the data root (ycb_video/models/); none found: pass --data-root or "
                        "set TABLETOP_DATA");
      const fs::path file = env.data_root / "ycb_video/models" / model / "points.xyz";
      std::error_code ec;  // the path named as resolve_path names data paths: canonical
      if (model.empty() || model.find('/') != std::string::npos || !fs::exists(file))
        p.fail("objects",
               "'" + entry + "': no YCB-Video model " + fs::weakly_canonical(file, ec).string());
      o = {model, "ycb_video", ycb_video_mesh(file)};
    } else if (is_mesh_path(entry)) {
      // The rule of every path in a config: a relative one is under the data root.
      const fs::path file = recorded::resolve_path(entry, "objects", env, p);
      o = {fs::path(entry).stem().string(), "file", io::read_mesh(file)};
    } else {
      std::string known;
      for (const auto& v : {kProcedural, kYcb})
        for (const auto& n : v) known += (known.empty() ? "" : ", ") + n;
      p.fail("objects", "'" + entry + "' is not a known object (" + known +
                            "), ycb_video/<model> or a mesh file (.obj, .ply, .stl, .off)");
    }
    try {
      check_mesh(o.mesh, o.name);
      synth::table_pose(o.mesh, 0.0);  // needs a face with area
    } catch (const std::invalid_argument& e) {
      throw DataError("objects: " + entry + ": " + e.what());
    }
    for (const auto& prev : out)
      if (prev.name == o.name) p.fail("objects", "'" + o.name + "' is listed twice");
    out.push_back(std::move(o));
  }
  return out;
}

harness::UnitFiles view_files(const std::vector<Eigen::Vector3d>& cloud,
                              const shape::ViewGeometry& g, const Eigen::Vector3d& eye,
                              int normal_k) {
  io::PlyContent points;
  points.vertices = cloud;
  points.normals = shape::estimate_normals(cloud, normal_k, eye);
  nlohmann::ordered_json pose = nlohmann::ordered_json::array();
  for (int r = 0; r < 4; ++r) {
    nlohmann::ordered_json row = nlohmann::ordered_json::array();
    for (int c = 0; c < 4; ++c) row.push_back(g.camera_from_table.matrix()(r, c));
    pose.push_back(row);
  }
  const nlohmann::ordered_json camera{{"width", g.width},
                                      {"height", g.height},
                                      {"fx", g.fx},
                                      {"fy", g.fy},
                                      {"cx", g.cx},
                                      {"cy", g.cy},
                                      {"camera_from_table", pose},
                                      {"eye_m", {eye.x(), eye.y(), eye.z()}}};
  const auto h = static_cast<std::size_t>(g.height), w = static_cast<std::size_t>(g.width);
  return {{"view.ply", io::exact_ply_bytes(points)},
          {"camera.json", camera.dump(2) + "\n"},
          {"depth.npy", io::npy_bytes(g.depth_m, h, w)},
          {"mask.npy", io::npy_bytes(g.mask, h, w)}};
}

shape::ViewGeometry view_geometry(const synth::ObjectView& view) {
  shape::ViewGeometry geom;
  geom.width = view.intrinsics.width;
  geom.height = view.intrinsics.height;
  geom.fx = view.intrinsics.fx, geom.fy = view.intrinsics.fy;
  geom.cx = view.intrinsics.cx, geom.cy = view.intrinsics.cy;
  geom.camera_from_table = view.camera.table_from_camera.inverse();
  geom.depth_m = view.image.depth_m;
  geom.mask = view.mask;
  return geom;
}

}  // namespace tabletop::studies::objects
