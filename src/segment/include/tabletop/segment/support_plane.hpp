#pragma once
// Support-plane (table) fit by RANSAC. Written here rather than taken from PCL so that the sample
// sequence comes from tabletop::Rng and a fit is reproducible from its seed on every platform.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace tabletop::segment {

struct PlaneFitParams {
  double inlier_distance_m = 0.01;   // a point within this distance of the plane is an inlier
  int iterations = 500;              // number of 3-point hypotheses drawn (fixed, no early stop)
  double min_inlier_fraction = 0.2;  // of the finite points; fewer inliers -> ok = false
  std::uint64_t seed = 1;            // seed of the tabletop::Rng drawing the samples
};

struct PlaneFit {
  bool ok = false;
  std::string message;  // why ok is false; empty when ok
  // Plane n.x + offset = 0 in the frame of the input points, |n| = 1, n points towards the sensor
  // (n.sensor_origin + offset > 0), so for a table seen from above n is "up" and the signed height
  // of a point above the table is n.x + offset [m].
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  double offset = 0.0;  // [m]
  // Indices into the input vector of the points within inlier_distance_m of the final plane.
  std::vector<int> inliers;
};

/// Fits the dominant plane of `points` [m] (sensor frame):
///  1. `iterations` times, draw 3 distinct finite points with Rng(params.seed), build the plane
///     through them (degenerate, collinear samples are skipped) and count the points within
///     inlier_distance_m; keep the first hypothesis with the most inliers.
///  2. Refit by least squares (PCA: the normal is the eigenvector of the smallest eigenvalue of the
///     inliers' covariance), recollect the inliers of the refit plane, and repeat while the inlier
///     set grows (at most a few rounds).
///  3. Orient the normal towards sensor_origin.
/// Non-finite points are skipped (never inliers). The result depends only on the inputs and seed.
/// Outcomes, not errors: fewer than 3 finite points, no non-degenerate sample, or an inlier
/// fraction below min_inlier_fraction give ok = false with a message (the plane found, if any, is
/// still filled in). Invalid params (inlier_distance_m <= 0, iterations < 1, min_inlier_fraction
/// outside [0, 1]) and a non-finite sensor_origin throw tabletop::DataError.
PlaneFit fit_support_plane(const std::vector<Eigen::Vector3f>& points,
                           const Eigen::Vector3f& sensor_origin, const PlaneFitParams& params);

}  // namespace tabletop::segment
