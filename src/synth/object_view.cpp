#include "tabletop/synth/object_view.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "argument_checks.hpp"
#include "tabletop/synth/mesh_scene.hpp"

namespace tabletop::synth {
namespace {

constexpr double kPi = 3.14159265358979323846;
using detail::fail;
using detail::to_text;

}  // namespace

Eigen::Isometry3d table_pose(const TriangleMesh& object, double yaw_rad) {
  check_mesh(object, "table_pose");
  if (!std::isfinite(yaw_rad)) fail("table_pose", "yaw_rad", to_text(yaw_rad), "must be finite");
  // Area-weighted first and second moments of the footprint (exact for each triangle's
  // projection: the centroid and the covariance of a uniform triangle).
  double area = 0;
  Eigen::Vector2d first = Eigen::Vector2d::Zero();
  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
  for (std::size_t f = 0; f < object.faces.size(); ++f) {
    const double a = face_area(object, f);
    if (!(a > 0)) continue;
    Eigen::Vector2d v[3];
    for (int k = 0; k < 3; ++k) v[k] = object.vertices[object.faces[f][k]].head<2>();
    const Eigen::Vector2d c = (v[0] + v[1] + v[2]) / 3;
    // E[x x^T] over a triangle: (sum v_i v_i^T + 9 c c^T) / 12.
    Eigen::Matrix2d m = 9 * c * c.transpose();
    for (const auto& vi : v) m += vi * vi.transpose();
    area += a;
    first += a * c;
    second += a * m / 12;
  }
  if (!(area > 0))
    fail("table_pose", "object", "a mesh without area", "needs at least one face with area");
  const Eigen::Vector2d centre = first / area;
  const Eigen::Matrix2d cov = second / area - centre * centre.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  Eigen::Vector2d major = eig.eigenvectors().col(1);  // largest eigenvalue
  if (major.y() < 0 || (major.y() == 0 && major.x() < 0)) major = -major;
  // Rotate the major axis onto +y, then by yaw.
  const double to_y = kPi / 2 - std::atan2(major.y(), major.x());
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(to_y + yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  double z_min = INFINITY;
  for (const auto& p : object.vertices) z_min = std::min(z_min, p.z());
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = r;
  pose.translation() = -r * Eigen::Vector3d(centre.x(), centre.y(), z_min);
  return pose;
}

ObjectView render_object_view(const TriangleMesh& object, const ObjectViewParams& params,
                              Rng& rng) {
  constexpr const char* kFn = "render_object_view";
  if (!(params.distance_m > 0) || !std::isfinite(params.distance_m))
    fail(kFn, "ObjectViewParams.distance_m", to_text(params.distance_m), "must be finite and > 0");
  if (!(params.elevation_deg > 0 && params.elevation_deg < 90))
    fail(kFn, "ObjectViewParams.elevation_deg", to_text(params.elevation_deg),
         "must be in (0, 90)");
  if (!(params.outlier_fraction >= 0 && params.outlier_fraction <= 1))
    fail(kFn, "ObjectViewParams.outlier_fraction", to_text(params.outlier_fraction),
         "must be in [0, 1]");
  if (!(params.outlier_disparity_px >= 0) || !std::isfinite(params.outlier_disparity_px))
    fail(kFn, "ObjectViewParams.outlier_disparity_px", to_text(params.outlier_disparity_px),
         "must be finite and >= 0");
  if (params.cloud_stride < 1)
    fail(kFn, "ObjectViewParams.cloud_stride", std::to_string(params.cloud_stride), "must be >= 1");
  const MeshRayCaster cast(object, true);
  const Eigen::AlignedBox3d box = bounding_box(object);
  const Eigen::Vector3d centre = box.center();
  const double e = params.elevation_deg * kPi / 180;
  const Eigen::Vector3d eye =
      centre + params.distance_m * Eigen::Vector3d(-std::cos(e), 0, std::sin(e));

  ObjectView view;
  view.camera = look_at(eye, centre);
  view.intrinsics = params.stereo.intrinsics;
  view.image = render_depth(cast, view.camera, params.stereo, &rng);
  DepthImage& im = view.image;
  view.mask.assign(im.object_id.size(), 0);
  const double fb = params.stereo.intrinsics.fx * params.stereo.baseline_m;
  std::vector<std::uint8_t> mismatched(im.object_id.size(), 0);
  for (std::size_t i = 0; i < im.object_id.size(); ++i) {
    if (im.object_id[i] != kMeshObjectId) continue;
    view.mask[i] = 1;
    if (!(rng.uniform() < params.outlier_fraction)) continue;
    mismatched[i] = 1;
    const double d =
        fb / im.depth_m[i] + rng.uniform(-params.outlier_disparity_px, params.outlier_disparity_px);
    if (d > 0) {
      im.depth_m[i] = static_cast<float>(fb / d);
    } else {
      im.depth_m[i] = NAN;
      im.object_id[i] = kNoReturnId;
    }
  }
  const Eigen::Matrix3d r = view.camera.table_from_camera.linear();
  const Eigen::Vector3d t = view.camera.table_from_camera.translation();
  for (int v = 0; v < im.height; v += params.cloud_stride)
    for (int u = 0; u < im.width; u += params.cloud_stride) {
      const std::size_t i = im.index(u, v);
      if (!view.mask[i] || !(im.depth_m[i] > 0)) continue;
      const Eigen::Vector3d dir = pixel_direction(view.intrinsics, u, v);
      view.cloud.push_back(r * (static_cast<double>(im.depth_m[i]) * dir) + t);
      view.is_outlier.push_back(mismatched[i]);
    }
  return view;
}

}  // namespace tabletop::synth
