#include "tabletop/segment/support_plane.hpp"

#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <utility>

#include <Eigen/Eigenvalues>

#include "tabletop/core/error.hpp"
#include "tabletop/core/rng.hpp"

namespace tabletop::segment {
namespace {

// Refit rounds after RANSAC: the least-squares plane of the inliers gathers a slightly different
// inlier set; two or three rounds settle it on real clouds.
constexpr int kMaxRefitRounds = 5;

struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0.0;
};

std::size_t count_inliers(const std::vector<Eigen::Vector3d>& pts, const Plane& plane,
                          double threshold_m) {
  std::size_t n = 0;
  for (const Eigen::Vector3d& p : pts) {
    if (std::abs(plane.normal.dot(p) + plane.offset) <= threshold_m) ++n;
  }
  return n;
}

// Positions (into `pts`) of the points within threshold_m of `plane`.
std::vector<std::size_t> collect_inliers(const std::vector<Eigen::Vector3d>& pts,
                                         const Plane& plane, double threshold_m) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (std::abs(plane.normal.dot(pts[i]) + plane.offset) <= threshold_m) out.push_back(i);
  }
  return out;
}

// Least-squares plane (total least squares) through the selected points by PCA.
Plane pca_plane(const std::vector<Eigen::Vector3d>& pts, const std::vector<std::size_t>& sel) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t i : sel) mean += pts[i];
  mean /= static_cast<double>(sel.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t i : sel) {
    const Eigen::Vector3d d = pts[i] - mean;
    cov.noalias() += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
  Plane plane;
  plane.normal = solver.eigenvectors().col(0).normalized();  // eigenvalues are ascending
  plane.offset = -plane.normal.dot(mean);
  return plane;
}

std::string fraction_message(double fraction, double min_fraction) {
  std::ostringstream s;
  s << "fit_support_plane: inlier fraction " << fraction << " below min_inlier_fraction "
    << min_fraction;
  return s.str();
}

}  // namespace

PlaneFit fit_support_plane(const std::vector<Eigen::Vector3f>& points,
                           const Eigen::Vector3f& sensor_origin, const PlaneFitParams& params) {
  if (!(params.inlier_distance_m > 0.0) || !std::isfinite(params.inlier_distance_m)) {
    std::ostringstream s;
    s << "fit_support_plane: inlier_distance_m must be > 0, got " << params.inlier_distance_m;
    throw DataError(s.str());
  }
  if (params.iterations < 1) {
    throw DataError("fit_support_plane: iterations must be >= 1, got " +
                    std::to_string(params.iterations));
  }
  if (!(params.min_inlier_fraction >= 0.0 && params.min_inlier_fraction <= 1.0)) {
    std::ostringstream s;
    s << "fit_support_plane: min_inlier_fraction must be in [0, 1], got "
      << params.min_inlier_fraction;
    throw DataError(s.str());
  }
  if (!sensor_origin.allFinite()) {
    std::ostringstream s;
    s << "fit_support_plane: sensor_origin must be finite, got (" << sensor_origin.transpose()
      << ")";
    throw DataError(s.str());
  }

  PlaneFit fit;
  std::vector<Eigen::Vector3d> pts;  // finite points, in input order
  std::vector<int> index;            // pts[k] is points[index[k]]
  pts.reserve(points.size());
  index.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (points[i].allFinite()) {
      pts.push_back(points[i].cast<double>());
      index.push_back(static_cast<int>(i));
    }
  }
  if (pts.size() < 3) {
    fit.message =
        "fit_support_plane: " + std::to_string(pts.size()) + " finite points, need at least 3";
    return fit;
  }

  // 1. RANSAC over 3-point samples.
  Rng rng(params.seed);
  const std::uint64_t n = pts.size();
  Plane best;
  std::size_t best_count = 0;
  bool have_hypothesis = false;
  for (int it = 0; it < params.iterations; ++it) {
    const std::uint64_t a = rng.uniform_index(n);
    std::uint64_t b = rng.uniform_index(n);
    while (b == a) b = rng.uniform_index(n);
    std::uint64_t c = rng.uniform_index(n);
    while (c == a || c == b) c = rng.uniform_index(n);
    const Eigen::Vector3d e1 = pts[b] - pts[a];
    const Eigen::Vector3d e2 = pts[c] - pts[a];
    const Eigen::Vector3d cross = e1.cross(e2);
    // Collinear or coincident samples define no plane.
    if (!(cross.norm() > 1e-9 * e1.norm() * e2.norm())) continue;
    Plane h;
    h.normal = cross.normalized();
    h.offset = -h.normal.dot(pts[a]);
    const std::size_t count = count_inliers(pts, h, params.inlier_distance_m);
    if (!have_hypothesis || count > best_count) {
      best = h;
      best_count = count;
      have_hypothesis = true;
    }
  }
  if (!have_hypothesis) {
    fit.message = "fit_support_plane: all " + std::to_string(params.iterations) +
                  " samples were degenerate (collinear points)";
    return fit;
  }

  // 2. Least-squares refit on the inliers until the inlier set stops changing.
  std::vector<std::size_t> inliers = collect_inliers(pts, best, params.inlier_distance_m);
  for (int round = 0; round < kMaxRefitRounds && inliers.size() >= 3; ++round) {
    const Plane refit = pca_plane(pts, inliers);
    std::vector<std::size_t> next = collect_inliers(pts, refit, params.inlier_distance_m);
    if (next.size() < 3) break;
    best = refit;
    const bool settled = next == inliers;
    inliers = std::move(next);
    if (settled) break;
  }

  // 3. Orient towards the sensor.
  if (best.normal.dot(sensor_origin.cast<double>()) + best.offset < 0.0) {
    best.normal = -best.normal;
    best.offset = -best.offset;
  }
  fit.normal = best.normal;
  fit.offset = best.offset;
  fit.inliers.reserve(inliers.size());
  for (std::size_t k : inliers) fit.inliers.push_back(index[k]);

  const double fraction = static_cast<double>(inliers.size()) / static_cast<double>(pts.size());
  if (fraction < params.min_inlier_fraction) {
    fit.message = fraction_message(fraction, params.min_inlier_fraction);
    return fit;
  }
  fit.ok = true;
  return fit;
}

}  // namespace tabletop::segment
