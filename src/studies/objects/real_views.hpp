#pragma once
// The real object views of studies 5 and 6: every labelled object of the YCB-Video frames, its
// table found by RANSAC in the frame, its cloud in that table's frame, the frame's depth and
// labels as the view the symmetry search checks against, and its true pose with YCB-Video's
// model points.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tabletop/core/options.hpp"
#include "tabletop/core/trial_grid.hpp"
#include "tabletop/harness/study.hpp"
#include "tabletop/io/ycb_video.hpp"
#include "tabletop/shape/symmetry.hpp"

namespace tabletop::studies::objects {

struct RealViewOptions {
  std::string dir = "ycb_video";  // frames/ and models/; relative: under the data root
  int max_views = 0;              // the first this many labelled objects (0: all)
  double table_inlier_m = 0.01;   // RANSAC inlier distance of each frame's table plane
};

/// recorded.dir, recorded.max_views and recorded.table_inlier_m, filling the RealViewOptions at
/// `path`.
template <class O, class... Path>
void add_real_view_keys(OptionSchema<O>& s, Path... path) {
  using R = RealViewOptions;
  s.add("recorded.dir", "YCB-Video folder with frames/ and models/ (relative: to the data root).",
        path..., &R::dir);
  s.add("recorded.max_views", {0, 100000},
        "Use the first this many labelled objects of the frames (0: all).", path..., &R::max_views);
  s.add("recorded.table_inlier_m", {1e-4, 0.1},
        "RANSAC inlier distance of the table plane fitted to each frame [m].", path...,
        &R::table_inlier_m);
}

/// The frames, YCB-Video's model samples (object frame) and the views: (frame, object) pairs.
struct RealViews {
  std::vector<std::string> model_names;
  std::vector<std::vector<Eigen::Vector3d>> model_points;  // per model
  std::vector<io::YcbVideoFrame> frames;
  std::vector<std::pair<std::size_t, std::size_t>> views;  // (frame, object)
};

/// Reads recorded.dir (Params::fail on recorded.dir when it has no frames/ and models/; the
/// readers' DataErrors name the file).
RealViews read_real_views(const RealViewOptions& o, const harness::RunEnv& env, const Params& p);

/// The trial grid of the views: the compound key (object, frame).
TrialGrid real_view_grid(const RealViews& v);

/// One view, ready for the symmetry search.
struct RealView {
  std::string status = "ok", error;    // no_table | too_few_points
  std::size_t model = 0;               // index into model_names
  std::vector<Eigen::Vector3d> cloud;  // the object's pixels with a depth, table frame
  shape::ViewGeometry geom;            // the frame's intrinsics, depth and the object's mask
  Eigen::Isometry3d table_from_camera = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();  // model -> table
};

/// View `i`: the dominant plane of the frame (every other pixel, RANSAC seeded by `plane_seed`)
/// is the table; its frame has the object's centroid dropped onto the plane as origin.
/// Fewer than 50 object pixels with a depth: status too_few_points.
RealView prepare_real_view(const RealViews& v, std::size_t i, double table_inlier_m,
                           std::uint64_t plane_seed);

}  // namespace tabletop::studies::objects
