#include "height_maps/methods.hpp"

#include <algorithm>
#include <cmath>

#include "tabletop/gp/compact_kernel.hpp"
#include "tabletop/gp/grid_regression.hpp"
#include "tabletop/gp/sparse_regression.hpp"
#include "tabletop/harness/stage_clock.hpp"
#include "tabletop/maps/interpolation.hpp"
#include "tabletop/maps/training_samples.hpp"

namespace tabletop::studies::height_maps {
namespace {

using harness::Clock;
using harness::seconds_since;

Prediction from(const gp::RegressionPrediction& pr, SubsetFit* fit) {
  Prediction out;
  out.mean.assign(pr.mean.data(), pr.mean.data() + pr.mean.size());
  out.variance.assign(pr.variance.data(), pr.variance.data() + pr.variance.size());
  out.fit = fit;
  return out;
}

Prediction failed(std::string status, std::string message, SubsetFit* fit) {
  Prediction out;
  out.status = std::move(status);
  out.message = std::move(message);
  out.fit = fit;
  return out;
}

Prediction no_data(SubsetFit* fit) {
  return failed("no_data", "no observed cells to train on", fit);
}

template <maps::Interpolated (*Interpolate)(const Eigen::MatrixXd&, const Eigen::VectorXd&,
                                            const Eigen::MatrixXd&)>
Prediction interpolate(Problem& p) {
  Prediction out;
  out.mean = Interpolate(p.x_train, p.y_train, p.x_query).value;
  return out;
}

// The exact GP of a subset, predicting the query cells.
Prediction sod_confidence(Problem& p) {
  const gp::GpRegressor* g = p.confidence.gp();
  return g ? from(g->predict(p.x_query), &p.confidence) : no_data(&p.confidence);
}

Prediction sod_uniform(Problem& p) {
  const gp::GpRegressor* g = p.uniform.gp();
  return g ? from(g->predict(p.x_query), &p.uniform) : no_data(&p.uniform);
}

// Subset of regressors: all training cells, the confidence subset's centres as inducing inputs.
Prediction sr(Problem& p) {
  const gp::GpRegressor* g = p.confidence.gp();
  if (!g) return no_data(&p.confidence);
  const gp::SrPosterior post =
      gp::sr_posterior(g->kernel(), g->noise_std(), p.confidence.inducing(), p.x_train, p.y_train);
  if (!post.ok) return failed("not_pd", "SR system not positive definite", &p.confidence);
  return from(gp::sr_predict(g->kernel(), p.confidence.inducing(), post, p.x_query), &p.confidence);
}

Prediction fitc(Problem& p) {
  const gp::GpRegressor* g = p.confidence.gp();
  if (!g) return no_data(&p.confidence);
  const gp::FitcPosterior post = gp::fitc_posterior(g->kernel(), g->noise_std(),
                                                    p.confidence.inducing(), p.x_train, p.y_train);
  if (!post.ok) return failed("not_pd", "FITC system not positive definite", &p.confidence);
  return from(gp::fitc_predict(g->kernel(), p.confidence.inducing(), post, p.x_query),
              &p.confidence);
}

// FITC with inducing inputs on a regular grid over the whole map (Kronecker structure) and the
// confidence subset's SE hyperparameters: mean and variance of f at the query cells.
Prediction fitc_grid(Problem& p) {
  const gp::GpRegressor* g = p.confidence.gp();
  if (!g) return no_data(&p.confidence);
  const FusedMap& m = p.map;
  const double ell = std::exp(g->kernel().params()(0));
  const auto axis = [&](int n) {
    Eigen::VectorXd a(n);
    for (int i = 0; i < n; ++i) a(i) = (i + 0.5) * m.cell_m;
    return a;
  };
  const auto inducing = [&](int n) {
    const double extent = n * m.cell_m;
    const double wanted = std::ceil(extent / (p.o.gp.grid_spacing * ell));
    const int count =
        static_cast<int>(std::clamp(wanted, 2.0, static_cast<double>(p.o.gp.grid_max_per_axis)));
    return gp::inducing_axis(0.0, extent, count);
  };
  const gp::GridSeParams params{.length_scale_x = ell,
                                .length_scale_y = ell,
                                .signal_std = std::exp(g->kernel().params()(1)),
                                .noise_std = g->noise_std()};
  const gp::GridGpResult res =
      gp::grid_gp_regression(params, gp::GridApproximation::kFitc, axis(m.cols), axis(m.rows),
                             p.train, p.y_train, inducing(m.cols), inducing(m.rows));
  if (!res.ok) return failed("not_pd", res.message, &p.confidence);
  Prediction out;
  out.fit = &p.confidence;
  for (auto c : p.query) {
    out.mean.push_back(res.mean(static_cast<Eigen::Index>(c)));
    out.variance.push_back(res.variance(static_cast<Eigen::Index>(c)));
  }
  return out;
}

// The exact GP with a compact-support kernel on a sparse Cholesky: support a multiple of the
// learned SE length scale, the SE fit's signal std.
Prediction compact(Problem& p) {
  const gp::GpRegressor* g = p.confidence.gp();
  if (!g) return no_data(&p.confidence);
  gp::KernelInit init;
  init.length_scale = p.o.gp.compact_support_factor * std::exp(g->kernel().params()(0));
  init.signal_std = std::exp(g->kernel().params()(1));
  const auto kernel = gp::make_compact_kernel(2, 2, init);
  gp::CompactGpOptions co;
  co.with_variance = p.o.gp.compact_variance;
  const gp::CompactGpResult res =
      gp::compact_gp_regression(*kernel, g->noise_std(), p.x_train, p.y_train, p.x_query, co);
  if (res.status != gp::SparseSolveStatus::kOk)
    return failed(gp::to_string(res.status), res.message, &p.confidence);
  Prediction out;
  out.fit = &p.confidence;
  out.mean.assign(res.mean.data(), res.mean.data() + res.mean.size());
  if (co.with_variance)
    out.variance.assign(res.variance.data(), res.variance.data() + res.variance.size());
  return out;
}

}  // namespace

const harness::MethodTable<Predictor>& predictors() {
  static const harness::MethodTable<Predictor> kTable{
      {"sod_confidence", {true, true, &sod_confidence}},
      {"sod_uniform", {true, true, &sod_uniform}},
      {"sr", {true, false, &sr}},
      {"fitc", {true, false, &fitc}},
      {"fitc_grid", {true, false, &fitc_grid}},
      {"compact", {true, false, &compact}},
      {"nearest", {false, false, &interpolate<maps::interpolate_nearest>}},
      {"natural", {false, false, &interpolate<maps::interpolate_natural_neighbor>}},
      {"trivial", {false, false, &interpolate<maps::interpolate_trivial>}}};
  return kTable;
}

const std::vector<std::string>& method_names() { return predictors().names(); }

std::vector<std::size_t> draw_subset(const Options& o, const FusedMap& m,
                                     const std::vector<std::size_t>& candidates, bool by_confidence,
                                     Rng& rng) {
  std::vector<double> w_free(candidates.size(), 0.0), w_occ(candidates.size(), 0.0);
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const std::size_t c = candidates[k];
    (m.mean[c] > o.fusion.occupied_height_m ? w_occ : w_free)[k] = 1.0 / m.variance[c];
  }
  const auto free = maps::sample_without_replacement(
      w_free, static_cast<std::size_t>(o.gp.free_samples), rng, by_confidence);
  const auto occ = maps::sample_without_replacement(
      w_occ, static_cast<std::size_t>(o.gp.occupied_samples), rng, by_confidence);
  std::vector<std::size_t> out;
  for (auto k : occ) out.push_back(candidates[k]);
  for (auto k : free) out.push_back(candidates[k]);
  return out;
}

SubsetFit::SubsetFit(const Options& o, const FusedMap& map, std::vector<std::size_t> cells)
    : o_(o), map_(map), cells_(std::move(cells)), x_(cell_centres(map, cells_)) {}

const gp::GpRegressor* SubsetFit::gp() {
  if (done_ || cells_.empty()) {
    done_ = true;
    return gp_.get();
  }
  const auto t0 = Clock::now();
  gp::KernelInit init;
  init.length_scale = o_.gp.init_length_scale_m;
  init.signal_std = o_.gp.init_signal_std_m;
  gp_ = std::make_unique<gp::GpRegressor>(gp::make_kernel("SE", 2, init), o_.gp.init_noise_std_m);
  Eigen::VectorXd y(static_cast<Eigen::Index>(cells_.size()));
  for (std::size_t k = 0; k < cells_.size(); ++k)
    y(static_cast<Eigen::Index>(k)) = map_.mean[cells_[k]];
  gp::HyperFitOptions fit;
  fit.max_iterations = o_.gp.max_iterations;
  report_ = gp_->fit(x_, y, fit);
  done_ = true;
  seconds_ = seconds_since(t0);
  return gp_.get();
}

MethodOutcome run_method(const std::string& method, Problem& p) {
  const Predictor& predictor = predictors().at(method);
  const bool had_confidence = p.confidence.fitted(), had_uniform = p.uniform.fitted();
  MethodOutcome out;
  const auto t0 = Clock::now();
  try {
    out.prediction = predictor.predict(p);
  } catch (const std::exception& e) {
    out.prediction = failed("error", e.what(), nullptr);
  }
  out.seconds = seconds_since(t0);
  const Prediction& pr = out.prediction;
  out.status = pr.status + (pr.message.empty() ? "" : ": " + pr.message);
  out.n_train =
      predictor.on_subset ? (pr.fit ? pr.fit : &p.confidence)->cells().size() : p.train.size();
  if (SubsetFit* fit = pr.fit) {
    // A shared fit made for an earlier method counts in this one's time too.
    const bool earlier = fit == &p.confidence ? had_confidence : had_uniform;
    if (earlier) out.seconds += fit->seconds();
    out.hyperparameters = fit->gp();
  }
  if (out.hyperparameters && !pr.variance.empty()) {
    const double noise2 = out.hyperparameters->noise_std() * out.hyperparameters->noise_std();
    for (double v : pr.variance) out.noisy_variance.push_back(std::isfinite(v) ? v + noise2 : NAN);
  }
  return out;
}

std::pair<std::string, std::string> row_status(const std::string& outcome) {
  const std::size_t colon = outcome.find(": ");
  if (colon == std::string::npos) return {outcome, ""};
  return {outcome.substr(0, colon), outcome.substr(colon + 2)};
}

}  // namespace tabletop::studies::height_maps
