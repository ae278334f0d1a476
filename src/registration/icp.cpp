#include "tabletop/registration/icp.hpp"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/SVD>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tabletop::registration {

struct ModelIndex::Tree {
  pcl::KdTreeFLANN<pcl::PointXYZ> kd;
};

ModelIndex::ModelIndex(std::vector<Eigen::Vector3d> points)
    : points_(std::move(points)), tree_(std::make_unique<Tree>()) {
  if (points_.empty()) throw std::invalid_argument("ModelIndex: the model has no points");
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->reserve(points_.size());
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const auto& p = points_[i];
    if (!p.allFinite())
      throw std::invalid_argument("ModelIndex: model point " + std::to_string(i) +
                                  " is not finite");
    cloud->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                   static_cast<float>(p.z())));
  }
  tree_->kd.setSortedResults(false);
  tree_->kd.setInputCloud(cloud);
}

ModelIndex::~ModelIndex() = default;
ModelIndex::ModelIndex(ModelIndex&&) noexcept = default;
ModelIndex& ModelIndex::operator=(ModelIndex&&) noexcept = default;

std::pair<std::size_t, double> ModelIndex::nearest(const Eigen::Vector3d& q) const {
  pcl::Indices idx(1);
  std::vector<float> d2(1);
  const pcl::PointXYZ p(static_cast<float>(q.x()), static_cast<float>(q.y()),
                        static_cast<float>(q.z()));
  if (tree_->kd.nearestKSearch(p, 1, idx, d2) < 1)
    throw std::logic_error("ModelIndex: the k-d tree returned no neighbour");
  const auto i = static_cast<std::size_t>(idx[0]);
  // The tree works in float; the distance is recomputed exactly.
  return {i, (points_[i] - q).squaredNorm()};
}

namespace {

void check_weights(const std::vector<double>& weights, std::size_t n, const char* what) {
  if (weights.empty()) return;
  if (weights.size() != n)
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(weights.size()) +
                                " weights for " + std::to_string(n) + " points");
  double total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(weights[i]) || weights[i] < 0)
      throw std::invalid_argument(std::string(what) + ": weight " + std::to_string(i) + " is " +
                                  std::to_string(weights[i]) + " (must be finite and >= 0)");
    total += weights[i];
  }
  if (!(total > 0)) throw std::invalid_argument(std::string(what) + ": the weights sum to 0");
}

// Closest model point of every data point under `pose`: the model points matched and the
// (weighted) mean squared distance.
double correspond(const ModelIndex& model, const std::vector<Eigen::Vector3d>& data,
                  const std::vector<double>& weights, const Eigen::Isometry3d& pose,
                  std::vector<Eigen::Vector3d>* matched) {
  const Eigen::Isometry3d inv = pose.inverse();
  double sum = 0, wsum = 0;
  if (matched) matched->resize(data.size());
  for (std::size_t i = 0; i < data.size(); ++i) {
    const auto [j, d2] = model.nearest(inv * data[i]);
    const double w = weights.empty() ? 1.0 : weights[i];
    sum += w * d2;
    wsum += w;
    if (matched) (*matched)[i] = model.points()[j];
  }
  return sum / wsum;
}

}  // namespace

Eigen::Isometry3d weighted_rigid_fit(const std::vector<Eigen::Vector3d>& src,
                                     const std::vector<Eigen::Vector3d>& dst,
                                     const std::vector<double>& weights) {
  if (src.size() != dst.size())
    throw std::invalid_argument("weighted_rigid_fit: " + std::to_string(src.size()) +
                                " source and " + std::to_string(dst.size()) + " target points");
  if (src.empty()) throw std::invalid_argument("weighted_rigid_fit: no points");
  check_weights(weights, src.size(), "weighted_rigid_fit");
  Eigen::Vector3d cs = Eigen::Vector3d::Zero(), cd = Eigen::Vector3d::Zero();
  double wsum = 0;
  for (std::size_t i = 0; i < src.size(); ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    cs += w * src[i], cd += w * dst[i], wsum += w;
  }
  cs /= wsum, cd /= wsum;
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < src.size(); ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    h += w * (src[i] - cs) * (dst[i] - cd).transpose();
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d u = svd.matrixU(), v = svd.matrixV();
  // The reflection fix (eq. 7.5): flip the axis of the smallest singular value when V U^T is a
  // reflection.
  Eigen::Vector3d d(1, 1, (v * u.transpose()).determinant() < 0 ? -1 : 1);
  const Eigen::Matrix3d r = v * d.asDiagonal() * u.transpose();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r;
  t.translation() = cd - r * cs;
  return t;
}

double registration_mse(const ModelIndex& model, const std::vector<Eigen::Vector3d>& data,
                        const std::vector<double>& weights, const Eigen::Isometry3d& pose) {
  if (data.empty()) throw std::invalid_argument("registration_mse: no data points");
  check_weights(weights, data.size(), "registration_mse");
  return correspond(model, data, weights, pose, nullptr);
}

IcpResult icp(const ModelIndex& model, const std::vector<Eigen::Vector3d>& data,
              const std::vector<double>& weights, const Eigen::Isometry3d& initial,
              const IcpParams& params) {
  if (data.empty()) throw std::invalid_argument("icp: no data points");
  for (std::size_t i = 0; i < data.size(); ++i)
    if (!data[i].allFinite())
      throw std::invalid_argument("icp: data point " + std::to_string(i) + " is not finite");
  check_weights(weights, data.size(), "icp");
  if (params.max_iterations < 1)
    throw std::invalid_argument("icp: max_iterations is " + std::to_string(params.max_iterations) +
                                " (must be >= 1)");
  IcpResult r;
  r.pose = initial;
  std::vector<Eigen::Vector3d> matched;
  double err = correspond(model, data, weights, r.pose, &matched);
  r.queries = data.size();
  while (r.iterations < params.max_iterations) {
    const Eigen::Isometry3d next = weighted_rigid_fit(matched, data, weights);
    const Eigen::Isometry3d step = next * r.pose.inverse();
    const double angle = Eigen::AngleAxisd(step.linear()).angle();
    const double shift = step.translation().norm();
    std::vector<Eigen::Vector3d> next_matched;
    const double next_err = correspond(model, data, weights, next, &next_matched);
    r.queries += data.size();
    ++r.iterations;
    // The fit cannot raise the error for fixed pairs, nor re-pairing for a fixed pose; a rise is
    // float rounding at the optimum: keep the better pose and stop.
    if (next_err > err) {
      r.converged = true;
      break;
    }
    const bool small = err - next_err <= params.relative_tolerance * err ||
                       (angle < params.min_rotation_rad && shift < params.min_translation_m);
    r.pose = next, err = next_err, matched.swap(next_matched);
    if (small) {
      r.converged = true;
      break;
    }
  }
  r.mse = err;
  return r;
}

PoseError pose_error(const ModelIndex& model, const Eigen::Isometry3d& estimate,
                     const Eigen::Isometry3d& truth) {
  PoseError e;
  e.rotation_rad = Eigen::AngleAxisd(estimate.linear().transpose() * truth.linear()).angle();
  e.translation_m = (estimate.translation() - truth.translation()).norm();
  const Eigen::Isometry3d est_inv_truth = estimate.inverse() * truth;
  double add = 0, adds = 0;
  for (const auto& m : model.points()) {
    add += (estimate * m - truth * m).norm();
    adds += std::sqrt(model.nearest(est_inv_truth * m).second);
  }
  const double n = static_cast<double>(model.points().size());
  e.add_m = add / n;
  e.adds_m = adds / n;
  return e;
}

}  // namespace tabletop::registration
