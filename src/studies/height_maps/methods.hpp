#pragma once
// The predictors study 3 compares, registered once (name -> one call) and shared by the
// synthetic path (every cell predicted from all observed cells) and the recorded one (held-out
// cells predicted from the other folds): subsets of data by confidence or uniformly, SR, FITC,
// grid FITC and the compact-support GP, all on the SE hyperparameters learned by an exact GP on
// a training subset, against nearest, natural-neighbour and trivial interpolation.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "height_maps/fused_map.hpp"
#include "height_maps/options.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/gp/regression.hpp"
#include "tabletop/harness/method_table.hpp"

namespace tabletop::studies::height_maps {

/// The training subset: free and occupied cells of `candidates` drawn separately (a fused height
/// above fusion.occupied_height_m is occupied), by confidence (weight 1 / variance) or uniformly.
std::vector<std::size_t> draw_subset(const Options& o, const FusedMap& m,
                                     const std::vector<std::size_t>& candidates, bool by_confidence,
                                     Rng& rng);

/// An SE GP on a training subset, its hyperparameters learned by the exact GP; fitted when a
/// method first asks for it and shared by the methods that use it.
class SubsetFit {
 public:
  SubsetFit(const Options& o, const FusedMap& map, std::vector<std::size_t> cells);
  const std::vector<std::size_t>& cells() const { return cells_; }
  /// The fitted GP; nullptr when the subset is empty.
  const gp::GpRegressor* gp();
  /// The subset's cell centres (SR's and FITC's inducing inputs).
  const Eigen::MatrixXd& inducing() const { return x_; }
  bool fitted() const { return done_; }
  double seconds() const { return seconds_; }  // wall time of the fit
  /// The hyperparameter fit's outcome (valid once gp() has fitted a non-empty subset).
  const gp::HyperFitReport& report() const { return report_; }

 private:
  const Options& o_;
  const FusedMap& map_;
  std::vector<std::size_t> cells_;
  Eigen::MatrixXd x_;
  std::unique_ptr<gp::GpRegressor> gp_;
  gp::HyperFitReport report_;
  bool done_ = false;
  double seconds_ = 0;
};

/// What a predictor sees: the map, the training cells with their fused heights, the cells to
/// predict, and the two subset fits.
struct Problem {
  const Options& o;
  const FusedMap& map;
  const std::vector<std::size_t>& train;
  const Eigen::MatrixXd& x_train;
  const Eigen::VectorXd& y_train;
  const std::vector<std::size_t>& query;
  const Eigen::MatrixXd& x_query;
  SubsetFit& confidence;
  SubsetFit& uniform;
};

struct Prediction {
  std::vector<double> mean;      // per query cell (NaN where not predicted)
  std::vector<double> variance;  // latent variance per query cell (GP methods; empty: none)
  std::string status = "ok", message;
  SubsetFit* fit = nullptr;  // the subset GP whose hyperparameters it used (GP methods)
};

struct Predictor {
  bool gp;  // a GP: learned hyperparameters and (usually) a predictive variance
  // Conditions on its subset only (the subset GPs); the others on every training cell (SR and
  // FITC with the subset's cells as inducing inputs).
  bool on_subset;
  Prediction (*predict)(Problem& problem);
};

const harness::MethodTable<Predictor>& predictors();

/// One method's prediction with its cost and what the scores need.
struct MethodOutcome {
  Prediction prediction;
  std::string status;                  // "ok", or the outcome and its message
  std::vector<double> noisy_variance;  // + the noise variance: the predictive variance of y
  const gp::GpRegressor* hyperparameters = nullptr;
  double seconds = 0;       // the prediction and the subset fit it used
  std::size_t n_train = 0;  // the cells the method conditions on
};
/// Runs `method` on the problem; an exception is the outcome "error".
MethodOutcome run_method(const std::string& method, Problem& problem);

/// A method's outcome ("ok", or "<word>: <message>") as its trials.csv row's status and error:
/// a method that failed where the others of the trial succeeded is not shown as ok.
std::pair<std::string, std::string> row_status(const std::string& outcome);

}  // namespace tabletop::studies::height_maps
