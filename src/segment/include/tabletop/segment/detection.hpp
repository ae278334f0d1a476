#pragma once
// Detecting incorrect (merged) hypotheses from their entropy features (thesis ch. 5.2.2): an RBF
// SVM with Platt probabilities (learn/svm.hpp), C and gamma by a seeded cross-validated grid
// search on the training set; the protocol's random splits (25 correct + 25 incorrect segments
// for training, the rest for testing), and per split the ROC and AUC of the test segments, from
// the decision values and from the Platt probabilities.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "tabletop/learn/svm.hpp"

namespace tabletop::segment {

struct DetectionParams {
  int train_per_class = 25;      // training segments of each class per split
  int splits = 5;                // random splits
  learn::SvmGridParams grid;     // C, gamma grid and folds; grid.seed is replaced per split
  std::vector<double> fpr_grid;  // ROC sampling points; empty: 0, 0.01, ..., 1
  std::uint64_t seed = 1;
};
void validate(const DetectionParams& params);

struct DetectionSplit {
  double c = 0, gamma = 0, cv_accuracy = 0;  // the grid search's choice
  double auc_decision = 0;                   // test AUC of the decision values
  double auc_probability = 0;                // test AUC of the Platt probabilities
  bool platt_inverted = false;               // libsvm's sigmoid slope came out positive
  int test_correct = 0, test_incorrect = 0;
  std::vector<double> tpr;                    // ROC (decision values) at fpr_grid
  std::vector<double> decision, probability;  // per test segment, in `test` order
  std::vector<int> test;                      // the test segments (row indices)
};

struct DetectionResult {
  std::vector<double> fpr_grid;
  std::vector<DetectionSplit> splits;
  std::vector<double> mean_tpr;  // vertical average of the splits' ROCs (Fawcett 2006)
};

/// Runs the splits on the rows of `features` with labels 1 = incorrect, 0 = correct. Split k
/// shuffles each class by Rng::derive(seed, "detection/split", k) and takes the first
/// train_per_class of each for training. Throws tabletop::DataError for mismatched sizes, other
/// labels, non-finite features, fewer than train_per_class + 1 segments of a class, or invalid
/// params.
DetectionResult evaluate_detection(const Eigen::MatrixXd& features, const std::vector<int>& labels,
                                   const DetectionParams& params);

/// Transfer: split k draws its training segments from (train_features, train_labels) as
/// evaluate_detection does (train_per_class of each class, at least that many needed) and tests
/// on every row of test_features, which must hold both classes (e.g. trained on synthetic
/// segments, tested on recorded ones; `test` then indexes test_features).
DetectionResult evaluate_transfer(const Eigen::MatrixXd& train_features,
                                  const std::vector<int>& train_labels,
                                  const Eigen::MatrixXd& test_features,
                                  const std::vector<int>& test_labels,
                                  const DetectionParams& params);

/// A classifier trained on all the given segments (grid search, then Platt): for ranking
/// hypotheses by their probability of being incorrect.
struct TrainedDetector {
  learn::SvmModel model;
  double c = 0, gamma = 0, cv_accuracy = 0;
};
TrainedDetector train_detector(const Eigen::MatrixXd& features, const std::vector<int>& labels,
                               const learn::SvmGridParams& grid, std::uint64_t seed);

}  // namespace tabletop::segment
