#pragma once
// A simulated stereo depth camera looking at a Scene3D (thesis ch. 4.2, stereo vision): one ray
// per pixel cast through the scene, stereo noise added in the image as Gaussian disparity noise,
// and the depth image turned into a point cloud in the table frame. Also the poses of the
// thesis's head beside the table, fixating a point.
//
// Camera frame: the usual optical convention, x right, y down, z forward (the optical axis) [m].
// The camera is the stereo pair's reference (left) camera; the baseline enters only the noise
// model (the second view's occlusions are not simulated).
#include <cstddef>
#include <functional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tabletop/core/rng.hpp"
#include "tabletop/synth/scene3d.hpp"

namespace tabletop::synth {

/// DepthImage::object_id of a pixel without a return.
inline constexpr int kNoReturnId = -2;

/// Pinhole intrinsics; the defaults are those of a Kinect-class sensor (VGA, 525 px focal
/// length). Pixel (u, v) has its centre at image coordinates (u, v), so cx = (width - 1) / 2 puts
/// the principal point at the image centre.
struct PinholeIntrinsics {
  int width = 640;    // [px]
  int height = 480;   // [px]
  double fx = 525.0;  // focal lengths [px]
  double fy = 525.0;
  double cx = 319.5;  // principal point [px]
  double cy = 239.5;
};

/// Stereo noise model: a pixel of true depth z (along the optical axis) has disparity
/// d = fx * baseline_m / z [px]; the measured disparity is d + e with e ~ N(0,
/// disparity_noise_px^2) and the measured depth z' = fx * baseline_m / (d + e), so to first order
/// sigma_z = z^2 * disparity_noise_px / (fx * baseline_m): the error grows with the square of the
/// distance. The measured point stays on the pixel's viewing ray.
struct StereoParams {
  PinholeIntrinsics intrinsics;
  double baseline_m = 0.09;
  double disparity_noise_px = 0.3;  // sigma_d, standard deviation of the disparity noise
  double max_range_m = 3.0;         // largest true depth z that gives a return (before noise)
};

struct CameraPose {
  // Maps camera-frame points to the table frame: p_table = table_from_camera * p_camera.
  Eigen::Isometry3d table_from_camera = Eigen::Isometry3d::Identity();
};

/// Pose of a camera at `eye` whose optical axis points at `target`, with its image "up" (-y) as
/// close to `up` as possible. Throws std::invalid_argument if a point is not finite, target ==
/// eye, or up is zero or parallel to the viewing direction.
CameraPose look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                   const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());

/// Camera-frame direction of the ray through image point (u, v) [px], scaled to z = 1:
/// ((u - cx) / fx, (v - cy) / fy, 1). A point of depth z on the ray is z times this.
Eigen::Vector3d pixel_direction(const PinholeIntrinsics& intrinsics, double u, double v);

struct DepthImage {
  int width = 0;
  int height = 0;
  // Row-major, index = v * width + u. Depth z along the optical axis [m], NaN = no return.
  std::vector<float> depth_m;
  // Object3D::id of the surface seen, kTableId for the table, kNoReturnId exactly where depth_m
  // is NaN.
  std::vector<int> object_id;

  std::size_t index(int u, int v) const { return static_cast<std::size_t>(v) * width + u; }
};

/// Renders the depth image: one ray per pixel through its centre, cast with cast_ray up to the
/// range at which the depth reaches max_range_m. With `noise` (nullptr = noise-free) each pixel
/// with a return draws one normal variate, in row-major order, and its disparity is perturbed as
/// in StereoParams; a non-positive noisy disparity gives no return. Noisy depths are not clipped
/// to max_range_m. Throws std::invalid_argument for invalid intrinsics or parameters, or a pose
/// whose rotation is not orthonormal.
DepthImage render_depth(const Scene3D& scene, const CameraPose& pose, const StereoParams& params,
                        Rng* noise);

/// Any scene a ray can be cast into: the nearest hit within max_range_m along the ray, as
/// cast_ray gives for a Scene3D (e.g. MeshRayCaster for a mesh on the table).
using RayCaster = std::function<RayHit(const Ray& ray, double max_range_m)>;

/// render_depth for any RayCaster: the same rays, noise and errors.
DepthImage render_depth(const RayCaster& cast, const CameraPose& pose, const StereoParams& params,
                        Rng* noise);

struct Cloud3D {
  std::vector<Eigen::Vector3f> points;  // table frame [m]
  std::vector<int> object_id;           // per point, from DepthImage::object_id
  std::vector<int> pixel;  // per point, the DepthImage index (v * width + u) it came from
  Eigen::Vector3d sensor_origin = Eigen::Vector3d::Zero();  // camera centre, table frame [m]
};

/// Back-projects every stride-th pixel in u and v (starting at 0) with a finite, positive depth
/// into the table frame. Throws std::invalid_argument if the image does not match the
/// intrinsics, stride < 1, or the pose's rotation is not orthonormal.
Cloud3D to_table_cloud(const DepthImage& image, const CameraPose& pose,
                       const PinholeIntrinsics& intrinsics, int stride = 1);

/// The thesis's head stands beside the table: its eyes are kHeadSetbackM behind the table's edge
/// x = 0 and kHeadHeightM above the table top (a person's eyes over a table some 0.75 m high),
/// which lets a Kinect-class field of view cover a 1 m table when fixating its middle.
inline constexpr double kHeadSetbackM = 0.5;
inline constexpr double kHeadHeightM = 0.6;

/// (-kHeadSetbackM, table_size_y_m / 2, kHeadHeightM): facing +x, centred on the edge x = 0.
/// Throws std::invalid_argument if table_size_y_m is not finite and > 0.
Eigen::Vector3d default_head_position(const Scene3DParams& params);

/// Camera pose of the head at `head_position_m` fixating `fixation_point_m` (table frame [m]),
/// upright: look_at with up = +z. Throws std::invalid_argument if the fixation point is the head
/// position or straight above or below it.
CameraPose head_pose_fixating(const Eigen::Vector3d& head_position_m,
                              const Eigen::Vector3d& fixation_point_m);

}  // namespace tabletop::synth
