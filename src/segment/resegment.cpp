#include "tabletop/segment/resegment.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <utility>

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>
#include <Eigen/Cholesky>
#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

#include "tabletop/core/error.hpp"
#include "tabletop/segment/graph_cut.hpp"

namespace tabletop::segment {
namespace {

// Cost of a label that has lost all its points: no point can take it again.
constexpr double kVanishedLabelCost = 1e9;
// Variance floors: colour in (0-1 RGB units)^2, position in m^2. They keep a model of identical
// colours (a synthetic flat colour) or a flat set of points (a table-top face) finite.
constexpr double kColourVarianceFloor = 1e-4;
constexpr double kPositionVarianceFloor = 1e-6;
constexpr double kLog2Pi = 1.8378770664093453;

[[noreturn]] void fail_with(const std::string& what) { throw DataError("resegment: " + what); }

Eigen::Vector3d rgb01(const Rgb& c) { return Eigen::Vector3d(c.r, c.g, c.b) / 255.0; }

// A Gaussian's -ln density through its Cholesky factor.
struct Gaussian {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d chol_l = Eigen::Matrix3d::Identity();  // lower factor of the covariance
  double log_norm = 0;                                   // ln((2 pi)^(3/2) |Sigma|^(1/2))

  void set(const Eigen::Vector3d& m, Eigen::Matrix3d cov, double floor) {
    mean = m;
    cov.diagonal().array() += floor;
    const Eigen::LLT<Eigen::Matrix3d> llt(cov);
    chol_l = llt.matrixL();
    log_norm = 1.5 * kLog2Pi + chol_l.diagonal().array().log().sum();
  }
  double log_density(const Eigen::Vector3d& x) const {
    const Eigen::Vector3d z = chol_l.triangularView<Eigen::Lower>().solve(x - mean);
    return -0.5 * z.squaredNorm() - log_norm;
  }
};

struct Mixture {
  std::vector<double> log_weight;
  std::vector<Gaussian> parts;
  double log_density(const Eigen::Vector3d& x) const {
    double best = -INFINITY;
    std::vector<double> terms(parts.size());
    for (std::size_t k = 0; k < parts.size(); ++k) {
      terms[k] = log_weight[k] + parts[k].log_density(x);
      best = std::max(best, terms[k]);
    }
    double s = 0;
    for (double t : terms) s += std::exp(t - best);
    return best + std::log(s);
  }
};

// Evenly strided subset of at most `cap` of the indices.
std::vector<int> strided(const std::vector<int>& members, int cap) {
  if (static_cast<int>(members.size()) <= cap) return members;
  std::vector<int> out;
  out.reserve(cap);
  const double step = static_cast<double>(members.size()) / cap;
  for (int k = 0; k < cap; ++k) out.push_back(members[static_cast<std::size_t>(k * step)]);
  return out;
}

Mixture fit_colour_mixture(const std::vector<Eigen::Vector3d>& colours,
                           const std::vector<int>& members, const ResegmentParams& p) {
  const std::vector<int> fit = strided(members, p.max_fit_points);
  const int k = std::max(1, std::min<int>(p.colour_components, static_cast<int>(fit.size()) / 10));
  Mixture m;
  if (k == 1) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int i : fit) mean += colours[i];
    mean /= static_cast<double>(fit.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (int i : fit) cov.noalias() += (colours[i] - mean) * (colours[i] - mean).transpose();
    cov /= static_cast<double>(fit.size());
    m.log_weight = {0.0};
    m.parts.resize(1);
    m.parts[0].set(mean, cov, kColourVarianceFloor);
    return m;
  }
  cv::Mat samples(static_cast<int>(fit.size()), 3, CV_64F);
  for (int r = 0; r < samples.rows; ++r) {
    for (int c = 0; c < 3; ++c) samples.at<double>(r, c) = colours[fit[r]][c];
  }
  cv::Ptr<cv::ml::EM> em = cv::ml::EM::create();
  em->setClustersNumber(k);
  em->setCovarianceMatrixType(cv::ml::EM::COV_MAT_GENERIC);
  em->setTermCriteria(
      cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, p.em_iterations, 1e-4));
  cv::theRNG().state = p.seed;  // deliberate-seed: EM's k-means start draws from cv::theRNG()
  em->trainEM(samples);
  const cv::Mat means = em->getMeans();
  const cv::Mat weights = em->getWeights();
  std::vector<cv::Mat> covs;
  em->getCovs(covs);
  for (int j = 0; j < k; ++j) {
    const double w = weights.at<double>(0, j);
    if (!(w > 0)) continue;
    Eigen::Vector3d mean;
    Eigen::Matrix3d cov;
    for (int a = 0; a < 3; ++a) {
      mean[a] = means.at<double>(j, a);
      for (int b = 0; b < 3; ++b) cov(a, b) = covs[j].at<double>(a, b);
    }
    m.log_weight.push_back(std::log(w));
    m.parts.emplace_back();
    m.parts.back().set(mean, cov, kColourVarianceFloor);
  }
  return m;
}

Gaussian fit_position(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& members,
                      int cap) {
  const std::vector<int> fit = strided(members, cap);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i : fit) mean += points[i].cast<double>();
  mean /= static_cast<double>(fit.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int i : fit) {
    const Eigen::Vector3d d = points[i].cast<double>() - mean;
    cov.noalias() += d * d.transpose();
  }
  cov /= static_cast<double>(fit.size());
  Gaussian g;
  g.set(mean, cov, kPositionVarianceFloor);
  return g;
}

// Unary costs of every point under every label's current models.
Eigen::MatrixXd unary_costs(const std::vector<Eigen::Vector3f>& points,
                            const std::vector<Eigen::Vector3d>& colours,
                            const std::vector<int>& labels, int k, const ResegmentParams& p) {
  std::vector<std::vector<int>> members(k);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] >= 0) members[labels[i]].push_back(static_cast<int>(i));
  }
  const int n = static_cast<int>(points.size());
  Eigen::MatrixXd unary(n, k);
  for (int l = 0; l < k; ++l) {
    if (members[l].empty()) {
      unary.col(l).setConstant(kVanishedLabelCost);
      continue;
    }
    const Mixture colour = fit_colour_mixture(colours, members[l], p);
    const Gaussian position = fit_position(points, members[l], p.max_fit_points);
    for (int i = 0; i < n; ++i) {
      unary(i, l) = -colour.log_density(colours[i]) -
                    p.position_weight * position.log_density(points[i].cast<double>());
    }
  }
  return unary;
}

}  // namespace

void validate(const ResegmentParams& p) {
  auto fail = [](const std::string& field, double value, const std::string& rule) {
    std::ostringstream os;
    os << "resegment params: " << field << " = " << value << " " << rule;
    throw DataError(os.str());
  };
  if (p.neighbours < 1) fail("neighbours", p.neighbours, "must be at least 1");
  if (p.colour_components < 1) fail("colour_components", p.colour_components, "must be >= 1");
  if (p.max_fit_points < 10) fail("max_fit_points", p.max_fit_points, "must be at least 10");
  if (!(std::isfinite(p.smoothness) && p.smoothness >= 0)) {
    fail("smoothness", p.smoothness, "must be finite and >= 0");
  }
  if (!(std::isfinite(p.position_weight) && p.position_weight >= 0)) {
    fail("position_weight", p.position_weight, "must be finite and >= 0");
  }
  if (p.max_iterations < 1) fail("max_iterations", p.max_iterations, "must be at least 1");
  if (p.em_iterations < 1) fail("em_iterations", p.em_iterations, "must be at least 1");
  if (!(p.settled_share >= 0 && p.settled_share < 1)) {
    fail("settled_share", p.settled_share, "must be in [0, 1)");
  }
  if (p.max_sweeps < 1) fail("max_sweeps", p.max_sweeps, "must be at least 1");
}

std::vector<std::pair<int, int>> knn_graph(const std::vector<Eigen::Vector3f>& points,
                                           int neighbours) {
  if (!(neighbours >= 1)) fail_with("neighbours = " + std::to_string(neighbours) + " must be >= 1");
  std::vector<std::pair<int, int>> edges;
  if (points.size() < 2) return edges;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(points.size());
  for (const Eigen::Vector3f& p : points) {
    if (!(p.allFinite())) fail_with("a point is not finite");
    cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setSortedResults(true);
  tree.setInputCloud(cloud);
  const int k = std::min<int>(neighbours + 1, static_cast<int>(points.size()));
  std::vector<int> idx;
  std::vector<float> dist;
  edges.reserve(points.size() * neighbours);
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    tree.nearestKSearch((*cloud)[i], k, idx, dist);
    for (int j : idx) {
      if (j != i) edges.emplace_back(std::min(i, j), std::max(i, j));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

namespace {

void check_resegment_input(const std::vector<Eigen::Vector3f>& points,
                           const std::vector<Rgb>& colours, const std::vector<int>& initial,
                           int labels, const std::vector<bool>& fixed) {
  if (!(labels >= 1)) fail_with("labels = " + std::to_string(labels) + " must be at least 1");
  if (!(points.size() == colours.size() && points.size() == initial.size()))
    fail_with(std::to_string(points.size()) + " points, " + std::to_string(colours.size()) +
              " colours, " + std::to_string(initial.size()) + " labels");
  if (!(fixed.empty() || fixed.size() == points.size()))
    fail_with(std::to_string(fixed.size()) + " fixed flags for " + std::to_string(points.size()) +
              " points");
  bool any = points.empty();
  for (std::size_t i = 0; i < initial.size(); ++i) {
    if (!(initial[i] >= -1 && initial[i] < labels))
      fail_with("initial label " + std::to_string(initial[i]) + " of point " + std::to_string(i) +
                " is not in [-1, " + std::to_string(labels) + ")");
    if (!(fixed.empty() || !fixed[i] || initial[i] >= 0))
      fail_with("fixed point " + std::to_string(i) + " has no label");
    any = any || initial[i] >= 0;
  }
  if (!(any)) fail_with("no point has a label");
}

// Seeds keep their label: cost 0 for it, the vanished-label cost for every other.
void clamp_fixed(Eigen::MatrixXd& unary, const std::vector<int>& initial,
                 const std::vector<bool>& fixed) {
  for (std::size_t i = 0; i < fixed.size(); ++i) {
    if (!fixed[i]) continue;
    unary.row(static_cast<Eigen::Index>(i)).setConstant(kVanishedLabelCost);
    unary(static_cast<Eigen::Index>(i), initial[i]) = 0.0;
  }
}

// A start for the cut: the labelled points' labels, the cheapest label for the others.
std::vector<int> complete_labels(const std::vector<int>& labels, const Eigen::MatrixXd& unary) {
  std::vector<int> out = labels;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (out[i] >= 0) continue;
    Eigen::Index best = 0;
    unary.row(static_cast<Eigen::Index>(i)).minCoeff(&best);
    out[i] = static_cast<int>(best);
  }
  return out;
}

}  // namespace

ResegmentResult resegment(const std::vector<Eigen::Vector3f>& points,
                          const std::vector<Rgb>& colours, const std::vector<int>& initial,
                          int labels, const ResegmentParams& params,
                          const std::vector<bool>& fixed) {
  validate(params);
  check_resegment_input(points, colours, initial, labels, fixed);
  ResegmentResult out;
  out.labels = initial;
  if (points.empty()) {
    out.converged = true;
    return out;
  }
  std::vector<Eigen::Vector3d> c01(colours.size());
  for (std::size_t i = 0; i < colours.size(); ++i) c01[i] = rgb01(colours[i]);
  const std::vector<std::pair<int, int>> graph = knn_graph(points, params.neighbours);
  double mean_sq = 0;
  for (const auto& [a, b] : graph) mean_sq += (c01[a] - c01[b]).squaredNorm();
  mean_sq = graph.empty() ? 0 : mean_sq / static_cast<double>(graph.size());
  const double beta = mean_sq > 0 ? 1.0 / (2.0 * mean_sq) : 0.0;
  PottsEnergy energy;
  energy.edges.reserve(graph.size());
  for (const auto& [a, b] : graph) {
    energy.edges.push_back(
        {a, b, params.smoothness * std::exp(-beta * (c01[a] - c01[b]).squaredNorm())});
  }
  while (out.iterations < params.max_iterations) {
    ++out.iterations;
    energy.unary = unary_costs(points, c01, out.labels, labels, params);
    clamp_fixed(energy.unary, initial, fixed);
    const ExpansionResult cut =
        minimize_potts(energy, complete_labels(out.labels, energy.unary), params.max_sweeps);
    int changed = 0;
    for (std::size_t i = 0; i < cut.labels.size(); ++i) changed += cut.labels[i] != out.labels[i];
    out.labels = cut.labels;
    out.energy.push_back(cut.energy);
    out.changed.push_back(changed);
    if (changed <= params.settled_share * static_cast<double>(points.size())) {
      out.converged = true;
      break;
    }
  }
  return out;
}

}  // namespace tabletop::segment
