// The libsvm pipeline: a separable toy set is separated perfectly, decisions and Platt
// probabilities rank alike, the grid search is reproducible and picks a perfect point.
#include "tabletop/learn/svm.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "tabletop/core/rng.hpp"
#include "tabletop/core/stats.hpp"

namespace tabletop::learn {
namespace {

// Two Gaussian blobs in 2D, `gap` apart, n each.
void blobs(int n, double gap, std::uint64_t seed, Eigen::MatrixXd* x, std::vector<int>* y) {
  Rng rng(seed);
  x->resize(2 * n, 2);
  y->clear();
  for (int i = 0; i < 2 * n; ++i) {
    const int l = i % 2;
    (*x)(i, 0) = rng.normal(l ? gap : 0.0, 1.0);
    (*x)(i, 1) = rng.normal(0.0, 1.0);
    y->push_back(l);
  }
}

TEST(Svm, SeparatesASeparableSetPerfectly) {
  Eigen::MatrixXd x, xt;
  std::vector<int> y, yt;
  blobs(40, 12.0, 1, &x, &y);
  blobs(40, 12.0, 2, &xt, &yt);
  const SvmModel m = train_svm(x, y, {.c = 10, .gamma = 0.1});
  for (Eigen::Index i = 0; i < xt.rows(); ++i) {
    EXPECT_EQ(m.decision(xt.row(i).transpose()) > 0, yt[static_cast<std::size_t>(i)] == 1) << i;
    const double p = m.probability(xt.row(i).transpose());
    EXPECT_EQ(p > 0.5, yt[static_cast<std::size_t>(i)] == 1) << i;
  }
  EXPECT_GT(m.support_vectors(), 0);
}

TEST(Svm, DecisionsAndProbabilitiesRankAlike) {
  Eigen::MatrixXd x, xt;
  std::vector<int> y, yt;
  blobs(60, 1.5, 3, &x, &y);  // overlapping
  blobs(100, 1.5, 4, &xt, &yt);
  const SvmModel m = train_svm(x, y, {.c = 1, .gamma = 0.5, .seed = 7});
  std::vector<double> dec, prob;
  for (Eigen::Index i = 0; i < xt.rows(); ++i) {
    dec.push_back(m.decision(xt.row(i).transpose()));
    prob.push_back(m.probability(xt.row(i).transpose()));
  }
  const double a = auc(dec, yt), b = auc(prob, yt);
  EXPECT_GT(a, 0.7);
  EXPECT_NEAR(a, b, 1e-12);  // Platt's sigmoid is monotone in the decision value
  // The same seed gives the same probabilities.
  const SvmModel again = train_svm(x, y, {.c = 1, .gamma = 0.5, .seed = 7});
  for (Eigen::Index i = 0; i < 10; ++i)
    EXPECT_EQ(again.probability(xt.row(i).transpose()), prob[static_cast<std::size_t>(i)]);
}

TEST(Svm, GridSearchIsReproducibleAndFindsAPerfectPoint) {
  Eigen::MatrixXd x;
  std::vector<int> y;
  blobs(30, 10.0, 5, &x, &y);
  const SvmGridParams gp{{-1, 1, 3}, {-5, -3, -1}, 5, 11};
  const SvmGridResult a = grid_search_svm(x, y, gp);
  const SvmGridResult b = grid_search_svm(x, y, gp);
  ASSERT_EQ(a.grid.size(), 9u);
  EXPECT_EQ(a.accuracy, 1.0);
  for (std::size_t k = 0; k < a.grid.size(); ++k) EXPECT_EQ(a.grid[k].accuracy, b.grid[k].accuracy);
  EXPECT_EQ(a.grid[0].c, 0.5);
  EXPECT_EQ(a.grid[0].gamma, 1.0 / 32);
}

// The precomputed kernel gives libsvm's solver the values it computes itself: on overlapping
// classes, where accuracies vary over the grid, every grid point's cross-validated accuracy is
// the same with either path.
TEST(Svm, GridSearchWithThePrecomputedKernelEqualsLibsvmsOwnRbf) {
  Eigen::MatrixXd x;
  std::vector<int> y;
  blobs(120, 1.5, 9, &x, &y);
  SvmGridParams gp{{-3, -1, 1, 3, 5}, {-7, -5, -3, -1, 1}, 5, 3};
  gp.precomputed_kernel = false;
  const SvmGridResult own = grid_search_svm(x, y, gp);
  gp.precomputed_kernel = true;
  const SvmGridResult pre = grid_search_svm(x, y, gp);
  ASSERT_EQ(own.grid.size(), pre.grid.size());
  std::set<double> distinct;
  for (std::size_t k = 0; k < own.grid.size(); ++k) {
    EXPECT_EQ(own.grid[k].c, pre.grid[k].c);
    EXPECT_EQ(own.grid[k].gamma, pre.grid[k].gamma);
    EXPECT_EQ(own.grid[k].accuracy, pre.grid[k].accuracy) << k;
    distinct.insert(own.grid[k].accuracy);
  }
  EXPECT_GT(distinct.size(), 3u);  // the grid is not flat: the comparison means something
  EXPECT_EQ(own.c, pre.c);
  EXPECT_EQ(own.gamma, pre.gamma);
}

// The fast prediction (the kernel row over every support vector at once, handed to libsvm's
// precomputed-kernel twin of the model) gives libsvm's own doubles: decision values and Platt
// probabilities are bit for bit those of svm_predict_values and svm_predict_probability on the
// model itself. 37 features and a few hundred support vectors, so that the panels of 32 support
// vectors end in a padded one; test points near the data and far from it (kernel values that
// underflow).
TEST(Svm, FastPredictionIsLibsvmsOwnBitForBit) {
  constexpr int d = 37;
  Rng rng(21);
  auto draw = [&](int n, double spread, Eigen::MatrixXd* x, std::vector<int>* y) {
    x->resize(n, d);
    y->clear();
    for (int i = 0; i < n; ++i) {
      const int l = i % 3 == 0;
      for (int k = 0; k < d; ++k) (*x)(i, k) = rng.normal(l ? 0.4 : 0.0, spread);
      y->push_back(l);
    }
  };
  Eigen::MatrixXd x, xt, far;
  std::vector<int> y, yt, unused;
  draw(300, 1.0, &x, &y);
  draw(200, 1.0, &xt, &yt);
  draw(20, 30.0, &far, &unused);
  for (const bool probability : {true, false}) {
    const SvmModel m =
        train_svm(x, y, {.c = 4, .gamma = 0.02, .probability = probability, .seed = 5});
    ASSERT_GT(m.support_vectors(), 130);
    ASSERT_NE(m.support_vectors() % 32, 0);
    std::set<double> distinct;
    for (const Eigen::MatrixXd* set : {&xt, &far}) {
      const Eigen::VectorXd batch = m.probabilities(*set);
      for (Eigen::Index i = 0; i < set->rows(); ++i) {
        const Eigen::VectorXd v = set->row(i).transpose();
        EXPECT_EQ(m.decision(v), m.libsvm_decision(v)) << i;
        distinct.insert(m.decision(v));
        if (!probability) {
          EXPECT_TRUE(std::isnan(m.probability(v)));
          continue;
        }
        EXPECT_EQ(m.probability(v), m.libsvm_probability(v)) << i;
        EXPECT_EQ(batch(i), m.probability(v)) << i;
      }
    }
    EXPECT_GT(distinct.size(), 200u);  // real, varied decision values
  }
  const SvmModel m = train_svm(x, y, {.c = 4, .gamma = 0.02, .seed = 5});
  EXPECT_THROW(m.probability(Eigen::VectorXd::Zero(d - 1)), std::invalid_argument);
}

TEST(Svm, RejectsBadInput) {
  Eigen::MatrixXd x(3, 1);
  x << 0, 1, 2;
  EXPECT_THROW(train_svm(x, {0, 0, 0}, {}), std::invalid_argument);  // one class
  EXPECT_THROW(train_svm(x, {0, 1}, {}), std::invalid_argument);
  EXPECT_THROW(train_svm(x, {0, 1, 3}, {}), std::invalid_argument);
  EXPECT_THROW(train_svm(x, {0, 1, 1}, {.c = -1}), std::invalid_argument);  // libsvm's check
  EXPECT_THROW(grid_search_svm(x, {0, 1, 1}, {.folds = 5}), std::invalid_argument);
}

}  // namespace
}  // namespace tabletop::learn
