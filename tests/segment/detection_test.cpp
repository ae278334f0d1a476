#include "tabletop/segment/detection.hpp"

#include <vector>

#include <gtest/gtest.h>

#include "tabletop/core/error.hpp"
#include "tabletop/core/rng.hpp"

namespace tabletop::segment {
namespace {

// Two overlapping Gaussian classes in 3 features: incorrect segments shifted by `shift`.
void make_data(int per_class, double shift, Eigen::MatrixXd& x, std::vector<int>& y) {
  Rng rng(101);
  x.resize(2 * per_class, 3);
  y.clear();
  for (int i = 0; i < 2 * per_class; ++i) {
    const int label = i < per_class ? 0 : 1;
    for (int j = 0; j < 3; ++j)
      x(i, j) = 0.5 + 0.1 * rng.normal() + (label ? shift : 0.0) * (j == 0);
    y.push_back(label);
  }
}

TEST(Detection, PlattAndDecisionValuesRankAlike) {
  Eigen::MatrixXd x;
  std::vector<int> y;
  make_data(60, 0.15, x, y);
  DetectionParams p;
  p.grid.log2_c = {-1, 1, 3};
  p.grid.log2_gamma = {-3, -1, 1};
  p.splits = 3;
  const DetectionResult r = evaluate_detection(x, y, p);
  ASSERT_EQ(r.splits.size(), 3u);
  for (const DetectionSplit& s : r.splits) {
    EXPECT_EQ(s.test_correct, 35);
    EXPECT_EQ(s.test_incorrect, 35);
    // Platt's sigmoid is monotone in the decision value: the same order, the same AUC.
    EXPECT_NEAR(s.auc_decision, s.auc_probability, 1e-12);
    for (std::size_t a = 0; a < s.decision.size(); ++a) {
      for (std::size_t b = 0; b < s.decision.size(); ++b) {
        if (s.decision[a] < s.decision[b]) {
          EXPECT_LE(s.probability[a], s.probability[b]);
        }
      }
    }
    EXPECT_GT(s.auc_decision, 0.75);  // a 1.5-sigma shift: AUC about 0.86
  }
  ASSERT_EQ(r.mean_tpr.size(), r.fpr_grid.size());
  EXPECT_DOUBLE_EQ(r.mean_tpr.back(), 1.0);
}

TEST(Detection, IsReproducible) {
  Eigen::MatrixXd x;
  std::vector<int> y;
  make_data(40, 0.3, x, y);
  DetectionParams p;
  p.grid.log2_c = {1};
  p.grid.log2_gamma = {-1, 1};
  p.splits = 2;
  const DetectionResult a = evaluate_detection(x, y, p);
  const DetectionResult b = evaluate_detection(x, y, p);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(a.splits[k].test, b.splits[k].test);
    EXPECT_EQ(a.splits[k].probability, b.splits[k].probability);
  }
  EXPECT_NE(a.splits[0].test, a.splits[1].test);  // the splits differ
}

// Trained on one set, tested on another: every split tests on all of it; the sigmoid's slope
// sign says whether the probabilities rank with the decision values or in reverse.
TEST(Detection, TransferTestsOnTheWholeSetAndPlattSlopeGivesTheOrder) {
  Eigen::MatrixXd x, t;
  std::vector<int> y, ty;
  make_data(30, 0.15, x, y);
  make_data(12, 0.3, t, ty);
  DetectionParams p;
  p.grid.log2_c = {-1, 3};
  p.grid.log2_gamma = {-7, -1};
  p.splits = 6;
  const DetectionResult r = evaluate_transfer(x, y, t, ty, p);
  ASSERT_EQ(r.splits.size(), 6u);
  for (const DetectionSplit& s : r.splits) {
    EXPECT_EQ(s.test_correct, 12);
    EXPECT_EQ(s.test_incorrect, 12);
    EXPECT_EQ(s.test.size(), 24u);
    EXPECT_NEAR(s.auc_probability, s.platt_inverted ? 1 - s.auc_decision : s.auc_decision, 1e-12);
  }
  // The test set must hold both classes, and as many features as the training set.
  std::vector<int> one_class(ty.size(), 0);
  EXPECT_THROW(evaluate_transfer(x, y, t, one_class, p), DataError);
  EXPECT_THROW(evaluate_transfer(x, y, t.leftCols(2), ty, p), DataError);
  // 25 of each class suffice for training when the test set is separate.
  make_data(25, 0.15, x, y);
  EXPECT_NO_THROW(evaluate_transfer(x, y, t, ty, DetectionParams{.splits = 1}));
}

TEST(Detection, TooFewSegmentsThrow) {
  Eigen::MatrixXd x;
  std::vector<int> y;
  make_data(25, 0.3, x, y);  // 25 of each: nothing left to test
  EXPECT_THROW(evaluate_detection(x, y, DetectionParams{}), DataError);
  y[0] = 2;
  EXPECT_THROW(evaluate_detection(x, y, DetectionParams{}), DataError);
}

}  // namespace
}  // namespace tabletop::segment
