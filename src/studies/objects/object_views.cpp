#include "objects/object_views.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "tabletop/core/error.hpp"
#include "tabletop/io/mesh_io.hpp"
#include "tabletop/synth/household_meshes.hpp"

namespace tabletop::studies::detail {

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

std::vector<Object> load_objects(const Params& p, const harness::RunEnv& env) {
  std::vector<Object> out;
  for (const auto& entry : p.get_string_list("objects")) {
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

void add_objects_key(ParamSchema& s, const AppliesWhen& when) {
  std::vector<std::string> all = kProcedural;
  all.insert(all.end(), kYcb.begin(), kYcb.end());
  s.add_choice_list("objects", all, {},
                    "Objects: procedural (box_cereal, box_cereal_lying, box_tea, can, can_lying, "
                    "bottle, bottle_lying, cup, mug), the YCB scans by name (YcbBanana, "
                    "YcbCrackerBox, ... read from <data root>/ycb_meshes/<name>/mesh.obj), or a "
                    "mesh file path (.obj, .ply, .stl, .off, metres; relative to the working "
                    "directory).");
  if (!when.key.empty()) s.only_if(when.key, when.value);
}

void add_view_keys(ParamSchema& s, const AppliesWhen& when) {
  auto cond = [&] {
    if (!when.key.empty()) s.only_if(when.key, when.value);
  };
  s.add_double("view.distance_m", 0.8, 0.2, 5.0,
               "Camera centre to the object's bounding-box centre [m].");
  cond();
  s.add_double("view.elevation_deg", 35, 1, 89,
               "Camera elevation above the table plane, seen from the object [deg].");
  cond();
  s.add_double("view.baseline_m", 0.09, 0.01, 1.0, "Stereo baseline [m] (noise model only).");
  cond();
  s.add_double("view.disparity_noise_px", 0.3, 0.0, 10.0,
               "Std of the Gaussian disparity noise [px] (study 3's model).");
  cond();
  s.add_double("view.outlier_fraction", 0.01, 0.0, 1.0,
               "Object pixels with a stereo mismatch (an outlier).");
  cond();
  s.add_double("view.outlier_disparity_px", 8.0, 0.0, 100.0,
               "A mismatch adds a disparity error uniform in +-this [px].");
  cond();
  s.add_int("view.cloud_stride", 1, 1, 16, "Every k-th pixel in u and v goes into the cloud.");
  cond();
}

synth::ObjectViewParams view_params(const Params& p) {
  synth::ObjectViewParams vp;
  vp.distance_m = p.get_double("view.distance_m");
  vp.elevation_deg = p.get_double("view.elevation_deg");
  vp.stereo.baseline_m = p.get_double("view.baseline_m");
  vp.stereo.disparity_noise_px = p.get_double("view.disparity_noise_px");
  vp.outlier_fraction = p.get_double("view.outlier_fraction");
  vp.outlier_disparity_px = p.get_double("view.outlier_disparity_px");
  vp.cloud_stride = static_cast<int>(p.get_int("view.cloud_stride"));
  return vp;
}

void add_completion_keys(ParamSchema& s, const std::string& prefix) {
  s.add_int("symmetry.orientations", 9, 1, 361,
            "Orientation hypotheses alpha_i, evenly over [-max, max].");
  s.add_double("symmetry.max_orientation_deg", 20, 0, 90, "Largest |alpha| [deg].");
  s.add_int("symmetry.shifts", 33, 1, 10001, "Shift hypotheses d_j, evenly over [-max, max].");
  s.add_double("symmetry.max_shift_m", 0.08, 0.0, 1.0,
               "Largest |d| [m], from the footprint centroid along the plane normal.");
  s.add_double("symmetry.plaus_max", 0.9, 0.5, 1.0,
               "Plausibility of a point exactly where it should be (and of the originals).");
  s.add_double("symmetry.delta_max_m", 0.02, 1e-4, 1.0,
               "Depth difference at which the plausibility bottoms out [m].");
  s.add_int(prefix + "outlier_k", 16, 1, 500, "Neighbours of the statistical outlier removal.");
  s.add_double(prefix + "outlier_std", 2.0, 0.0, 100.0,
               "Outlier threshold: mean + this many stds of the neighbour distance.");
  s.add_int(prefix + "normal_k", 16, 3, 500, "Neighbours of the normals' plane fit.");
}

shape::CompletionParams completion_params(const Params& p, const std::string& prefix) {
  shape::CompletionParams cp;
  cp.outlier_k = static_cast<int>(p.get_int(prefix + "outlier_k"));
  cp.outlier_std = p.get_double(prefix + "outlier_std");
  cp.normal_k = static_cast<int>(p.get_int(prefix + "normal_k"));
  cp.symmetry.orientations = static_cast<int>(p.get_int("symmetry.orientations"));
  cp.symmetry.max_orientation_deg = p.get_double("symmetry.max_orientation_deg");
  cp.symmetry.shifts = static_cast<int>(p.get_int("symmetry.shifts"));
  cp.symmetry.max_shift_m = p.get_double("symmetry.max_shift_m");
  cp.symmetry.plaus_max = p.get_double("symmetry.plaus_max");
  cp.symmetry.delta_max_m = p.get_double("symmetry.delta_max_m");
  return cp;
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

}  // namespace tabletop::studies::detail
