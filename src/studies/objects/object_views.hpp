#pragma once
// What the shape-completion and ICP-recognition studies share: the object catalogue (procedural
// household shapes, the YCB scans, mesh files) and its key, the partial-view keys (study 5's
// camera and noise), the symmetry completion's keys, and the view as the symmetry search sees it.
#include <string>
#include <vector>

#include "tabletop/core/mesh.hpp"
#include "tabletop/core/options.hpp"
#include "tabletop/harness/study.hpp"
#include "tabletop/shape/completion.hpp"
#include "tabletop/synth/object_view.hpp"

namespace tabletop::studies::objects {

struct Object {
  std::string name;    // the trials' object column
  std::string source;  // procedural | ycb | ycb_video | file
  TriangleMesh mesh;   // object frame as given
};

/// Every name the `objects` key accepts besides mesh paths.
std::vector<std::string> catalogue();
inline const char* kObjectsDoc =
    "Objects: procedural (box_cereal, box_cereal_lying, box_tea, can, can_lying, bottle, "
    "bottle_lying, cup, mug), the YCB scans by name (YcbBanana, YcbCrackerBox, ... read from "
    "<data root>/ycb_meshes/<name>/mesh.obj), a YCB-Video model as ycb_video/<model> (e.g. "
    "ycb_video/002_master_chef_can: its 2,621-point sample under <data root>/ycb_video/models/, "
    "meshed by Poisson at depth 7 with outward normals; right for convex shapes), or a mesh "
    "file path (.obj, .ply, .stl, .off, metres; a relative path is under the data root, like "
    "every path in a config).";

/// `objects`, filling the std::vector<std::string> at `path` (names or mesh paths; its default,
/// the field's, is the whole catalogue).
template <class O, class... Path>
void add_objects_key(OptionSchema<O>& s, Path... path) {
  s.add("objects", kObjectsDoc, path...);
}

/// The listed objects, loaded and checked (DataError naming the entry for a bad mesh or a
/// missing data root; Params::fail on `objects` for an unknown name or a duplicate).
std::vector<Object> load(const std::vector<std::string>& entries, const harness::RunEnv& env,
                         const Params& p);

/// A view as an outside method sees it (`tabletop export`, docs/external-methods.md): view.ply
/// (`cloud`, the seen points in the table frame, as doubles, with the normals the study
/// estimates: a plane fit over `normal_k` neighbours facing `eye`, NaN where none fits),
/// camera.json (image size, pinhole intrinsics, camera_from_table, eye_m), depth.npy (float32
/// depth along the optical axis, NaN without a return) and mask.npy (uint8, 1 on the object).
harness::UnitFiles view_files(const std::vector<Eigen::Vector3d>& cloud,
                              const shape::ViewGeometry& geom, const Eigen::Vector3d& eye,
                              int normal_k);

/// view.*: the partial stereo view of one object, filling the ObjectViewParams at `path`.
template <class O, class... Path>
void add_view_keys(OptionSchema<O>& s, Path... path) {
  using V = synth::ObjectViewParams;
  s.add("view.distance_m", {0.2, 5.0}, "Camera centre to the object's bounding-box centre [m].",
        path..., &V::distance_m);
  s.add("view.elevation_deg", {1, 89},
        "Camera elevation above the table plane, seen from the object [deg].", path...,
        &V::elevation_deg);
  s.add("view.baseline_m", {0.01, 1.0}, "Stereo baseline [m] (noise model only).", path...,
        &V::stereo, &synth::StereoParams::baseline_m);
  s.add("view.disparity_noise_px", {0.0, 10.0},
        "Std of the Gaussian disparity noise [px] (study 3's model).", path..., &V::stereo,
        &synth::StereoParams::disparity_noise_px);
  s.add("view.outlier_fraction", {0.0, 1.0}, "Object pixels with a stereo mismatch (an outlier).",
        path..., &V::outlier_fraction);
  s.add("view.outlier_disparity_px", {0.0, 100.0},
        "A mismatch adds a disparity error uniform in +-this [px].", path...,
        &V::outlier_disparity_px);
  s.add("view.cloud_stride", {1, 16}, "Every k-th pixel in u and v goes into the cloud.", path...,
        &V::cloud_stride);
}

/// The completion keys' cross-checks beyond their ranges: symmetry.plaus_max must lie above 0.5
/// (the plausibility of a point far from where it should be), not only at or above it.
inline void check_completion_keys(const shape::CompletionParams& c, const Params& p) {
  if (!(c.symmetry.plaus_max > 0.5))
    p.fail("symmetry.plaus_max", "must be above 0.5 (a far point's plausibility), is " +
                                     number_label(c.symmetry.plaus_max));
}

/// symmetry.* (the search, not its shift-only switch) and the completion's outlier and normal
/// keys under `prefix` ("mesh." or "completion."), filling the CompletionParams at `path`.
template <class O, class... Path>
void add_completion_keys(OptionSchema<O>& s, const std::string& prefix, Path... path) {
  using C = shape::CompletionParams;
  using Sy = shape::SymmetryParams;
  s.add("symmetry.orientations", {1, 361},
        "Orientation hypotheses alpha_i, evenly over [-max, max].", path..., &C::symmetry,
        &Sy::orientations);
  s.add("symmetry.max_orientation_deg", {0, 90}, "Largest |alpha| [deg].", path..., &C::symmetry,
        &Sy::max_orientation_deg);
  s.add("symmetry.shifts", {1, 10001}, "Shift hypotheses d_j, evenly over [-max, max].", path...,
        &C::symmetry, &Sy::shifts);
  s.add("symmetry.max_shift_m", {0.0, 1.0},
        "Largest |d| [m], from the footprint centroid along the plane normal.", path...,
        &C::symmetry, &Sy::max_shift_m);
  s.add("symmetry.within_footprint",
        "Only planes that cut the seen footprint (shifts within its extent along the plane "
        "normal): a plane beside the object cannot mirror the seen part out of a narrow image.",
        path..., &C::symmetry, &Sy::within_footprint);
  s.add("symmetry.plaus_max", {0.5, 1.0},
        "Plausibility of a point exactly where it should be (and of the originals); above 0.5.",
        path..., &C::symmetry, &Sy::plaus_max);
  s.add("symmetry.delta_max_m", {1e-4, 1.0},
        "Depth difference at which the plausibility bottoms out [m].", path..., &C::symmetry,
        &Sy::delta_max_m);
  s.add(prefix + "outlier_k", {1, 500}, "Neighbours of the statistical outlier removal.", path...,
        &C::outlier_k);
  s.add(prefix + "outlier_std", {0.0, 100.0},
        "Outlier threshold: mean + this many stds of the neighbour distance.", path...,
        &C::outlier_std);
  s.add(prefix + "normal_k", {3, 500}, "Neighbours of the normals' plane fit.", path...,
        &C::normal_k);
}

/// The studies' completion defaults: 33 shifts over +-8 cm (the module's are 21 over +-5 cm).
inline shape::CompletionParams default_completion() {
  shape::CompletionParams c;
  c.symmetry.shifts = 33;
  c.symmetry.max_shift_m = 0.08;
  return c;
}

/// The view as the symmetry search sees it: intrinsics, camera, depth and mask.
shape::ViewGeometry view_geometry(const synth::ObjectView& view);

}  // namespace tabletop::studies::objects
