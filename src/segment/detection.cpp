#include "tabletop/segment/detection.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "tabletop/core/error.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/core/stats.hpp"

namespace tabletop::segment {
namespace {

[[noreturn]] void fail_with(const std::string& what) { throw DataError("detection: " + what); }

std::vector<double> default_fpr_grid() {
  std::vector<double> g;
  for (int k = 0; k <= 100; ++k) g.push_back(k / 100.0);
  return g;
}

void shuffle(std::vector<int>& v, Rng& rng) {
  for (std::size_t i = v.size(); i > 1; --i) {
    std::swap(v[i - 1], v[rng.uniform_index(i)]);
  }
}

Eigen::MatrixXd rows_of(const Eigen::MatrixXd& x, const std::vector<int>& idx) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(idx.size()), x.cols());
  for (std::size_t r = 0; r < idx.size(); ++r)
    out.row(static_cast<Eigen::Index>(r)) = x.row(idx[r]);
  return out;
}

void check_data(const Eigen::MatrixXd& x, const std::vector<int>& labels) {
  if (!(static_cast<std::size_t>(x.rows()) == labels.size()))
    fail_with(std::to_string(labels.size()) + " labels for " + std::to_string(x.rows()) +
              " segments");
  if (!(x.allFinite())) fail_with("a feature is not finite");
  for (int l : labels)
    if (!(l == 0 || l == 1)) fail_with("label " + std::to_string(l) + " is not 0 or 1");
}

}  // namespace

void validate(const DetectionParams& p) {
  if (!(p.train_per_class >= 2))
    fail_with("train_per_class = " + std::to_string(p.train_per_class) + " must be at least 2");
  if (!(p.splits >= 1)) fail_with("splits = " + std::to_string(p.splits) + " must be at least 1");
  for (double f : p.fpr_grid)
    if (!(f >= 0 && f <= 1)) fail_with("an fpr_grid value is outside [0, 1]");
}

TrainedDetector train_detector(const Eigen::MatrixXd& x, const std::vector<int>& labels,
                               const learn::SvmGridParams& grid, std::uint64_t seed) {
  check_data(x, labels);
  learn::SvmGridParams g = grid;
  g.seed = seed;
  const learn::SvmGridResult best = learn::grid_search_svm(x, labels, g);
  TrainedDetector d;
  d.c = best.c;
  d.gamma = best.gamma;
  d.cv_accuracy = best.accuracy;
  d.model = learn::train_svm(x, labels, {.c = best.c, .gamma = best.gamma, .seed = seed});
  return d;
}

namespace {

// Split k of either design: the training rows drawn (train_per_class of each class of the pool,
// shuffled by Rng::derive(seed, "detection/split", k)), the classifier trained on them, and its
// decision values and probabilities on the test rows (the pool's rest, or a separate set).
DetectionSplit run_split(const Eigen::MatrixXd& pool, const std::vector<int>& pool_labels,
                         const std::vector<int> (&cls)[2], const Eigen::MatrixXd* test_x,
                         const std::vector<int>* test_labels, const DetectionParams& p, int k,
                         const std::vector<double>& fpr_grid) {
  Rng rng = Rng::derive(p.seed, "detection/split", static_cast<std::uint64_t>(k));
  std::vector<int> train, test;
  for (int c = 0; c < 2; ++c) {
    std::vector<int> v = cls[c];
    shuffle(v, rng);
    train.insert(train.end(), v.begin(), v.begin() + p.train_per_class);
    if (!test_x) test.insert(test.end(), v.begin() + p.train_per_class, v.end());
  }
  const Eigen::MatrixXd& tx = test_x ? *test_x : pool;
  const std::vector<int>& tl = test_labels ? *test_labels : pool_labels;
  if (test_x) {
    for (int i = 0; i < static_cast<int>(tl.size()); ++i) test.push_back(i);
  }
  std::sort(test.begin(), test.end());
  std::vector<int> ytrain, ytest;
  for (int i : train) ytrain.push_back(pool_labels[i]);
  for (int i : test) ytest.push_back(tl[i]);
  const TrainedDetector d =
      train_detector(rows_of(pool, train), ytrain, p.grid, p.seed + static_cast<std::uint64_t>(k));
  DetectionSplit s;
  s.c = d.c;
  s.gamma = d.gamma;
  s.cv_accuracy = d.cv_accuracy;
  s.platt_inverted = d.model.platt_slope() > 0;
  s.test = test;
  for (int i : test) {
    s.decision.push_back(d.model.decision(tx.row(i).transpose()));
    s.probability.push_back(d.model.probability(tx.row(i).transpose()));
    (tl[i] ? s.test_incorrect : s.test_correct) += 1;
  }
  s.auc_decision = auc(s.decision, ytest);
  s.auc_probability = auc(s.probability, ytest);
  s.tpr = roc_at(roc_curve(s.decision, ytest), fpr_grid);
  return s;
}

DetectionResult run_splits(const Eigen::MatrixXd& pool, const std::vector<int>& labels,
                           const Eigen::MatrixXd* test_x, const std::vector<int>* test_labels,
                           const DetectionParams& p) {
  validate(p);
  check_data(pool, labels);
  std::vector<int> cls[2];
  for (std::size_t i = 0; i < labels.size(); ++i) cls[labels[i]].push_back(static_cast<int>(i));
  // Without a separate test set a split must leave test segments of both classes.
  const int need = test_x ? p.train_per_class : p.train_per_class + 1;
  for (int c = 0; c < 2; ++c) {
    if (!(static_cast<int>(cls[c].size()) >= need))
      fail_with(std::to_string(cls[c].size()) + (c ? " incorrect" : " correct") +
                " segments: a split needs " + (test_x ? "at least" : "more than") +
                " train_per_class = " + std::to_string(p.train_per_class));
  }
  if (test_x) {
    check_data(*test_x, *test_labels);
    if (!(test_x->cols() == pool.cols()))
      fail_with("test segments have " + std::to_string(test_x->cols()) +
                " features, training segments " + std::to_string(pool.cols()));
    for (int c = 0; c < 2; ++c) {
      if (std::find(test_labels->begin(), test_labels->end(), c) == test_labels->end())
        fail_with(std::string("the test set has no ") + (c ? "incorrect" : "correct") + " segment");
    }
  }
  DetectionResult out;
  out.fpr_grid = p.fpr_grid.empty() ? default_fpr_grid() : p.fpr_grid;
  out.mean_tpr.assign(out.fpr_grid.size(), 0.0);
  for (int k = 0; k < p.splits; ++k) {
    DetectionSplit s = run_split(pool, labels, cls, test_x, test_labels, p, k, out.fpr_grid);
    for (std::size_t g = 0; g < s.tpr.size(); ++g) out.mean_tpr[g] += s.tpr[g] / p.splits;
    out.splits.push_back(std::move(s));
  }
  return out;
}

}  // namespace

DetectionResult evaluate_detection(const Eigen::MatrixXd& x, const std::vector<int>& labels,
                                   const DetectionParams& p) {
  return run_splits(x, labels, nullptr, nullptr, p);
}

DetectionResult evaluate_transfer(const Eigen::MatrixXd& train_x,
                                  const std::vector<int>& train_labels,
                                  const Eigen::MatrixXd& test_x,
                                  const std::vector<int>& test_labels, const DetectionParams& p) {
  return run_splits(train_x, train_labels, &test_x, &test_labels, p);
}

}  // namespace tabletop::segment
