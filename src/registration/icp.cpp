#include "tabletop/registration/icp.hpp"

#include <flann/flann.hpp>

#include <Eigen/SVD>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tabletop::registration {

// FLANN (PCL's k-d tree library) used directly: one exact single-tree search for a whole batch
// of queries costs far less per query than PCL's one-point wrapper.
struct ModelIndex::Tree {
  std::vector<float> coords;  // row-major n x 3, owned here (FLANN keeps a view)
  std::unique_ptr<flann::Index<flann::L2_Simple<float>>> index;
};

ModelIndex::ModelIndex(std::vector<Eigen::Vector3d> points)
    : points_(std::move(points)), tree_(std::make_unique<Tree>()) {
  if (points_.empty()) throw std::invalid_argument("ModelIndex: the model has no points");
  tree_->coords.reserve(3 * points_.size());
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const auto& p = points_[i];
    if (!p.allFinite())
      throw std::invalid_argument("ModelIndex: model point " + std::to_string(i) +
                                  " is not finite");
    for (int k = 0; k < 3; ++k) tree_->coords.push_back(static_cast<float>(p[k]));
  }
  const flann::Matrix<float> data(tree_->coords.data(), points_.size(), 3);
  tree_->index = std::make_unique<flann::Index<flann::L2_Simple<float>>>(
      data, flann::KDTreeSingleIndexParams(15));
  tree_->index->buildIndex();
}

ModelIndex::~ModelIndex() = default;
ModelIndex::ModelIndex(ModelIndex&&) noexcept = default;
ModelIndex& ModelIndex::operator=(ModelIndex&&) noexcept = default;

std::pair<std::size_t, double> ModelIndex::nearest(const Eigen::Vector3d& q) const {
  std::vector<std::size_t> idx;
  std::vector<double> d2;
  nearest(std::vector<Eigen::Vector3d>{q}, &idx, &d2);
  return {idx[0], d2[0]};
}

void ModelIndex::nearest(const std::vector<Eigen::Vector3d>& queries,
                         std::vector<std::size_t>* indices, std::vector<double>* sq_dists) const {
  const std::size_t n = queries.size();
  indices->resize(n);
  sq_dists->resize(n);
  if (n == 0) return;
  std::vector<float> q(3 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) q[3 * i + k] = static_cast<float>(queries[i][k]);
  std::vector<std::size_t> found(n);
  std::vector<float> dist(n);
  flann::Matrix<std::size_t> fi(found.data(), n, 1);
  flann::Matrix<float> fd(dist.data(), n, 1);
  flann::SearchParams params(flann::FLANN_CHECKS_UNLIMITED, 0.0f, /*sorted=*/false);
  params.cores = 1;
  if (tree_->index->knnSearch(flann::Matrix<float>(q.data(), n, 3), fi, fd, 1, params) !=
      static_cast<int>(n))
    throw std::logic_error("ModelIndex: the k-d tree did not return a neighbour for every query");
  for (std::size_t i = 0; i < n; ++i) {
    (*indices)[i] = found[i];
    // The tree works in float; the distance is recomputed exactly.
    (*sq_dists)[i] = (points_[found[i]] - queries[i]).squaredNorm();
  }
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
  std::vector<Eigen::Vector3d> local(data.size());
  for (std::size_t i = 0; i < data.size(); ++i) local[i] = inv * data[i];
  std::vector<std::size_t> idx;
  std::vector<double> d2;
  model.nearest(local, &idx, &d2);
  double sum = 0, wsum = 0;
  if (matched) matched->resize(data.size());
  for (std::size_t i = 0; i < data.size(); ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    sum += w * d2[i];
    wsum += w;
    if (matched) (*matched)[i] = model.points()[idx[i]];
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
  std::vector<Eigen::Vector3d> moved(model.points().size());
  double add = 0, adds = 0;
  for (std::size_t i = 0; i < moved.size(); ++i) {
    const auto& m = model.points()[i];
    add += (estimate * m - truth * m).norm();
    moved[i] = est_inv_truth * m;
  }
  std::vector<std::size_t> idx;
  std::vector<double> d2;
  model.nearest(moved, &idx, &d2);
  for (double v : d2) adds += std::sqrt(v);
  const double n = static_cast<double>(model.points().size());
  e.add_m = add / n;
  e.adds_m = adds / n;
  return e;
}

}  // namespace tabletop::registration
