#include "objects/object_views.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "tabletop/core/error.hpp"
#include "tabletop/io/mesh_io.hpp"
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
    } else if (is_mesh_path(entry)) {
      o = {fs::path(entry).stem().string(), "file", io::read_mesh(entry)};
    } else {
      std::string known;
      for (const auto& v : {kProcedural, kYcb})
        for (const auto& n : v) known += (known.empty() ? "" : ", ") + n;
      p.fail("objects", "'" + entry + "' is not a known object (" + known +
                            ") or a mesh file (.obj, .ply, .stl, .off)");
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
