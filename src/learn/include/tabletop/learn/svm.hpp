#pragma once
// RBF support vector machines through libsvm (Chang & Lin), as the thesis used them: C-SVC with
// k(x, y) = exp(-gamma |x - y|^2) (gamma = 1 / (2 sigma^2)), Platt-scaled probabilities, and a
// grid search over C and gamma by k-fold cross-validation (the libsvm guide's procedure).
//
// libsvm draws its random numbers (the folds of the cross-validation, and those inside Platt
// scaling) from the C library's rand(): every call here seeds it first (deliberate-seed), so
// results are reproducible, but two calls must not run at once in one process (a study using
// these says it is not thread-safe, and its trials run in worker processes).
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace tabletop::learn {

struct SvmParams {
  double c = 1.0;
  double gamma = 0.5;
  bool probability = true;  // fit Platt's sigmoid (libsvm's internal 5-fold cross-validation)
  double eps = 1e-3;        // libsvm's stopping tolerance
  double cache_mb = 100;
  std::uint64_t seed = 1;
};

class SvmModel {
 public:
  SvmModel();
  ~SvmModel();
  SvmModel(SvmModel&&) noexcept;
  SvmModel& operator=(SvmModel&&) noexcept;
  /// Signed distance-like decision value, positive for class 1.
  double decision(const Eigen::VectorXd& x) const;
  /// Platt probability of class 1 (requires SvmParams::probability); NaN otherwise.
  double probability(const Eigen::VectorXd& x) const;
  /// probability() of every row of x.
  Eigen::VectorXd probabilities(const Eigen::MatrixXd& x) const;
  /// decision() and probability() through libsvm's own per-support-vector kernel evaluation
  /// (svm_predict_values / svm_predict_probability on the model itself): the reference the fast
  /// path above is tested against, bit for bit. Several times slower.
  double libsvm_decision(const Eigen::VectorXd& x) const;
  double libsvm_probability(const Eigen::VectorXd& x) const;
  /// Slope A of Platt's sigmoid p = 1 / (1 + exp(A * decision + B)) on libsvm's own decision
  /// value (probA); negative when the probability rises with the decision value, as it should.
  /// libsvm fits it on an unstratified internal 5-fold cross-validation, which can give A > 0
  /// for a weak, strongly regularised model: the probabilities then rank in reverse. NaN
  /// without probabilities.
  double platt_slope() const;
  int support_vectors() const;

 private:
  friend SvmModel train_svm(const Eigen::MatrixXd&, const std::vector<int>&, const SvmParams&);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Trains on the rows of x with labels 0 / 1 (both present). Throws std::invalid_argument for
/// size mismatches, other labels, a single class, non-finite features, or parameters libsvm
/// rejects (its message).
SvmModel train_svm(const Eigen::MatrixXd& x, const std::vector<int>& labels,
                   const SvmParams& params);

struct SvmGridParams {
  std::vector<double> log2_c = {-5, -3, -1, 1, 3, 5, 7, 9, 11, 13, 15};  // the libsvm guide's
  std::vector<double> log2_gamma = {-15, -13, -11, -9, -7, -5, -3, -1, 1, 3};
  int folds = 5;
  std::uint64_t seed = 1;
  // Hand libsvm each gamma's kernel matrix, computed once, instead of letting it evaluate the
  // kernel in every fold of every C (same solver input; see grid_search_svm). Off: libsvm's RBF.
  bool precomputed_kernel = true;
};

struct SvmGridPoint {
  double c = 0, gamma = 0, accuracy = 0;  // cross-validated accuracy
};

struct SvmGridResult {
  double c = 0, gamma = 0, accuracy = 0;  // the best point (first in grid order on ties)
  std::vector<SvmGridPoint> grid;         // every point, C outer, gamma inner
};

/// k-fold cross-validation (libsvm's svm_cross_validation, seeded) at every grid point.
/// Throws std::invalid_argument as train_svm, and for folds < 2 or more folds than samples.
SvmGridResult grid_search_svm(const Eigen::MatrixXd& x, const std::vector<int>& labels,
                              const SvmGridParams& params);

}  // namespace tabletop::learn
