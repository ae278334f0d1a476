#pragma once
// One partial view of a single object on the table (the shape-completion study, thesis ch. 6):
// the object turned about the vertical, a stereo camera looking down at it, ray-cast depth with
// the stereo noise of study 3, a few stereo mismatches, and the object's segmentation mask. The
// depth image and mask are kept: the symmetry search's plausibility needs them.
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tabletop/core/mesh.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/synth/stereo_camera.hpp"

namespace tabletop::synth {

/// The rotation about the vertical (through the footprint centre, which goes to the origin) that
/// puts the object's longest footprint axis along the table's y axis, then turns it by yaw_rad,
/// and lifts it to rest on z = 0. The footprint axes are the eigenvectors of the area-weighted
/// second moment of the surface projected on the table. With yaw 0 a camera on the -x side sees
/// the longest axis parallel to its image plane (the study's orientation 0).
Eigen::Isometry3d table_pose(const TriangleMesh& object, double yaw_rad);

struct ObjectViewParams {
  StereoParams stereo;              // intrinsics and disparity noise, as in study 3
  double distance_m = 0.8;          // from the camera centre to the object's bounding-box centre
  double elevation_deg = 35;        // of the camera above the table, seen from the object
  double outlier_fraction = 0.01;   // object pixels with a stereo mismatch
  double outlier_disparity_px = 8;  // a mismatch adds a disparity error uniform in +-this
  int cloud_stride = 1;             // every k-th pixel in u and v goes into the cloud
};

struct ObjectView {
  CameraPose camera;  // on the -x side of the object, looking at its centre
  PinholeIntrinsics intrinsics;
  DepthImage image;                      // noisy depth, mismatches included; ids of the hits
  std::vector<std::uint8_t> mask;        // 1 where the pixel shows the object (the segmentation)
  std::vector<Eigen::Vector3d> cloud;    // the object's pixels with a depth, table frame [m]
  std::vector<std::uint8_t> is_outlier;  // per cloud point: from a mismatched pixel
};

/// Renders the view of `object` (table frame, resting on z = 0) with a table plane around it.
/// Noise: render_depth's disparity noise (drawn first, from `rng`), then each object pixel with
/// a return is mismatched with probability outlier_fraction (one uniform draw per object pixel in
/// row-major order, two for a mismatched one); a mismatch whose disparity is not positive leaves
/// the pixel without a return. Throws std::invalid_argument naming the field for bad parameters
/// or a mesh failing check_mesh.
ObjectView render_object_view(const TriangleMesh& object, const ObjectViewParams& params, Rng& rng);

}  // namespace tabletop::synth
