#include "tabletop/synth/stereo_camera.hpp"

#include "argument_checks.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace tabletop::synth {
namespace {

// |R^T R - I| and |det R - 1| above this: not a rotation (allows poses built in float).
constexpr double kRotationTolerance = 1e-6;
// |forward x up| below this: up is parallel to the viewing direction.
constexpr double kParallelTolerance = 1e-9;

using detail::fail;
using detail::to_text;

void validate_intrinsics(const char* function, const std::string& name,
                         const PinholeIntrinsics& in) {
  if (in.width <= 0) fail(function, name + ".width", std::to_string(in.width), "must be > 0");
  if (in.height <= 0) fail(function, name + ".height", std::to_string(in.height), "must be > 0");
  if (!(in.fx > 0) || !std::isfinite(in.fx))
    fail(function, name + ".fx", to_text(in.fx), "must be finite and > 0");
  if (!(in.fy > 0) || !std::isfinite(in.fy))
    fail(function, name + ".fy", to_text(in.fy), "must be finite and > 0");
  if (!std::isfinite(in.cx)) fail(function, name + ".cx", to_text(in.cx), "must be finite");
  if (!std::isfinite(in.cy)) fail(function, name + ".cy", to_text(in.cy), "must be finite");
}

void validate_pose(const char* function, const CameraPose& pose) {
  const Eigen::Matrix3d r = pose.table_from_camera.linear();
  const Eigen::Vector3d t = pose.table_from_camera.translation();
  if (!r.allFinite() || !t.allFinite())
    fail(function, "CameraPose.table_from_camera", "(non-finite)", "must be finite");
  const double orthogonality = (r.transpose() * r - Eigen::Matrix3d::Identity()).norm();
  const double det_error = std::fabs(r.determinant() - 1.0);
  if (orthogonality > kRotationTolerance || det_error > kRotationTolerance)
    fail(function, "CameraPose.table_from_camera",
         "rotation with |R^T R - I| = " + to_text(orthogonality) +
             ", det R = " + to_text(r.determinant()),
         "must be a rigid transform");
}

CameraPose look_at_impl(const char* function, const char* eye_field, const Eigen::Vector3d& eye,
                        const char* target_field, const Eigen::Vector3d& target,
                        const char* up_field, const Eigen::Vector3d& up) {
  if (!eye.allFinite()) fail(function, eye_field, to_text(eye), "must be finite");
  if (!target.allFinite()) fail(function, target_field, to_text(target), "must be finite");
  if (!up.allFinite() || !(up.norm() > 0))
    fail(function, up_field, to_text(up), "must be finite and non-zero");
  const Eigen::Vector3d view = target - eye;
  if (!(view.norm() > 0))
    fail(function, target_field, to_text(target),
         std::string("must differ from ") + eye_field + " = " + to_text(eye));
  const Eigen::Vector3d z = view.normalized();
  Eigen::Vector3d x = z.cross(up.normalized());
  if (x.norm() < kParallelTolerance)
    fail(function, up_field, to_text(up),
         "must not be parallel to the viewing direction " + to_text(z));
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);  // down in the image
  CameraPose pose;
  pose.table_from_camera.linear().col(0) = x;
  pose.table_from_camera.linear().col(1) = y;
  pose.table_from_camera.linear().col(2) = z;
  pose.table_from_camera.translation() = eye;
  return pose;
}

}  // namespace

CameraPose look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                   const Eigen::Vector3d& up) {
  return look_at_impl("look_at", "eye", eye, "target", target, "up", up);
}

Eigen::Vector3d pixel_direction(const PinholeIntrinsics& in, double u, double v) {
  return Eigen::Vector3d((u - in.cx) / in.fx, (v - in.cy) / in.fy, 1.0);
}

DepthImage render_depth(const Scene3D& scene, const CameraPose& pose, const StereoParams& params,
                        Rng* noise) {
  return render_depth(
      [&scene](const Ray& ray, double max_range_m) { return cast_ray(scene, ray, max_range_m); },
      pose, params, noise);
}

DepthImage render_depth(const RayCaster& cast, const CameraPose& pose, const StereoParams& params,
                        Rng* noise) {
  constexpr const char* kFn = "render_depth";
  validate_intrinsics(kFn, "StereoParams.intrinsics", params.intrinsics);
  if (!(params.baseline_m > 0) || !std::isfinite(params.baseline_m))
    fail(kFn, "StereoParams.baseline_m", to_text(params.baseline_m), "must be finite and > 0");
  if (!(params.disparity_noise_px >= 0) || !std::isfinite(params.disparity_noise_px))
    fail(kFn, "StereoParams.disparity_noise_px", to_text(params.disparity_noise_px),
         "must be finite and >= 0");
  if (!(params.max_range_m > 0))
    fail(kFn, "StereoParams.max_range_m", to_text(params.max_range_m), "must be > 0");
  validate_pose(kFn, pose);

  const PinholeIntrinsics& in = params.intrinsics;
  DepthImage image;
  image.width = in.width;
  image.height = in.height;
  const std::size_t pixels = static_cast<std::size_t>(in.width) * in.height;
  image.depth_m.assign(pixels, std::numeric_limits<float>::quiet_NaN());
  image.object_id.assign(pixels, kNoReturnId);

  const Eigen::Matrix3d rotation = pose.table_from_camera.linear();
  Ray ray;
  ray.origin = pose.table_from_camera.translation();
  const double focal_baseline = in.fx * params.baseline_m;  // f b [px m]: d = f b / z
  for (int v = 0; v < in.height; ++v) {
    for (int u = 0; u < in.width; ++u) {
      const Eigen::Vector3d direction = pixel_direction(in, u, v);
      // Range along the ray per metre of depth: cast_ray measures range, the image holds depth.
      const double range_per_depth = direction.norm();
      ray.direction = rotation * direction;
      const RayHit hit = cast(ray, params.max_range_m * range_per_depth);
      if (!hit.hit) continue;
      double depth_m = hit.t / range_per_depth;
      if (noise != nullptr) {
        const double disparity_px =
            focal_baseline / depth_m + noise->normal(0.0, params.disparity_noise_px);
        if (!(disparity_px > 0)) continue;
        depth_m = focal_baseline / disparity_px;
      }
      const std::size_t i = image.index(u, v);
      image.depth_m[i] = static_cast<float>(depth_m);
      image.object_id[i] = hit.object_id;
    }
  }
  return image;
}

Cloud3D to_table_cloud(const DepthImage& image, const CameraPose& pose,
                       const PinholeIntrinsics& intrinsics, int stride) {
  constexpr const char* kFn = "to_table_cloud";
  validate_intrinsics(kFn, "PinholeIntrinsics", intrinsics);
  if (image.width != intrinsics.width)
    fail(kFn, "DepthImage.width", std::to_string(image.width),
         "must equal PinholeIntrinsics.width = " + std::to_string(intrinsics.width));
  if (image.height != intrinsics.height)
    fail(kFn, "DepthImage.height", std::to_string(image.height),
         "must equal PinholeIntrinsics.height = " + std::to_string(intrinsics.height));
  const std::size_t pixels = static_cast<std::size_t>(image.width) * image.height;
  if (image.depth_m.size() != pixels)
    fail(kFn, "DepthImage.depth_m.size()", std::to_string(image.depth_m.size()),
         "must equal width * height = " + std::to_string(pixels));
  if (image.object_id.size() != pixels)
    fail(kFn, "DepthImage.object_id.size()", std::to_string(image.object_id.size()),
         "must equal width * height = " + std::to_string(pixels));
  if (stride < 1) fail(kFn, "stride", std::to_string(stride), "must be >= 1");
  validate_pose(kFn, pose);

  Cloud3D cloud;
  cloud.sensor_origin = pose.table_from_camera.translation();
  for (int v = 0; v < image.height; v += stride) {
    for (int u = 0; u < image.width; u += stride) {
      const std::size_t i = image.index(u, v);
      const double depth_m = image.depth_m[i];
      if (!std::isfinite(depth_m) || !(depth_m > 0)) continue;
      const Eigen::Vector3d p =
          pose.table_from_camera * (depth_m * pixel_direction(intrinsics, u, v));
      cloud.points.push_back(p.cast<float>());
      cloud.object_id.push_back(image.object_id[i]);
      cloud.pixel.push_back(static_cast<int>(i));
    }
  }
  return cloud;
}

Eigen::Vector3d default_head_position(const Scene3DParams& params) {
  if (!(params.table_size_y_m > 0) || !std::isfinite(params.table_size_y_m))
    fail("default_head_position", "Scene3DParams.table_size_y_m", to_text(params.table_size_y_m),
         "must be finite and > 0");
  return Eigen::Vector3d(-kHeadSetbackM, 0.5 * params.table_size_y_m, kHeadHeightM);
}

CameraPose head_pose_fixating(const Eigen::Vector3d& head_position_m,
                              const Eigen::Vector3d& fixation_point_m) {
  return look_at_impl("head_pose_fixating", "head_position_m", head_position_m, "fixation_point_m",
                      fixation_point_m, "up (+z)", Eigen::Vector3d::UnitZ());
}

}  // namespace tabletop::synth
