// Study 3's trials. Synthetic: a table top seen by the stereo head, fused with and without the
// recognition sensor, and every method's map scored against the truth on all cells and on the
// observed ones. Recorded: a real cloud's fused map, its observed cells split into folds, and
// every method scored on the held-out cells against their fused observation.
#include "height_maps/plan.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>

#include "height_maps/exploration.hpp"
#include "height_maps/external.hpp"
#include "height_maps/fused_map.hpp"
#include "height_maps/methods.hpp"
#include "tabletop/core/error.hpp"
#include "tabletop/core/regression_metrics.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/gp/blocks.hpp"
#include "tabletop/harness/external_files.hpp"
#include "tabletop/harness/typed_study.hpp"

namespace tabletop::studies::height_maps {
namespace {

using harness::TrialOutput;

Eigen::VectorXd heights(const FusedMap& m, const std::vector<std::size_t>& cells) {
  Eigen::VectorXd y(static_cast<Eigen::Index>(cells.size()));
  for (std::size_t k = 0; k < cells.size(); ++k) y(static_cast<Eigen::Index>(k)) = m.mean[cells[k]];
  return y;
}

MeanVariance stats_of(const Eigen::VectorXd& y) {
  return mean_and_variance(std::vector<double>(y.data(), y.data() + y.size()));
}

std::size_t finite_count(const std::vector<double>& v) {
  return static_cast<std::size_t>(
      std::count_if(v.begin(), v.end(), [](double x) { return std::isfinite(x); }));
}

// ---------------------------------------------------------------- synthetic table tops
class SyntheticPlan final : public harness::GridPlan {
 public:
  SyntheticPlan(const Options& o, const harness::RunEnv& env)
      : GridPlan(TrialGrid()
                     .add_count("scene", static_cast<std::size_t>(o.scenes))
                     .add("resolution", o.resolutions)
                     .add("recognition", o.fusion.recognition),
                 {.inner_keys = {"method"},
                  .results = {"n_cells", "n_observed", "n_train", "n_subset", "coverage",
                              "smse_obs_truth", "smse_pred_obs", "smse_pred_truth_observed",
                              "smse_pred_truth_all", "msll_all", "msll_observed", "log_ell",
                              "log_sf", "log_noise", "fit_status", "fit_iterations"},
                  .timings = {"method", "predict_s"}}),
        o_(o),
        seed_(env.seed),
        external_(env.external) {
    harness::refuse_builtin_name(external_, predictors().names(), "a method of height-maps");
  }

  std::optional<harness::MemoryEstimate> memory_estimate() const override {
    return synthetic_trial_memory(o_);
  }

  TrialOutput run_trial(std::size_t i) const override {
    const auto [s, r, g] = grid().split<3>(i);
    const TrialData d = data(i);
    const FusedMap& m = d.m;
    const std::size_t n = m.truth.size();
    const std::vector<std::size_t>& observed = d.observed;
    const Eigen::VectorXd& y_obs = d.y_obs;
    Subsets subsets(o_, d, seed_, s, static_cast<int>(o_.resolutions[r]));
    SubsetFit& confidence = subsets.confidence;
    Problem problem = subsets.problem(o_, d);

    const MeanVariance train = stats_of(y_obs);
    std::vector<std::uint8_t> obs_mask(n, 0);
    for (auto c : observed) obs_mask[c] = 1;
    TrialOutput out;
    std::vector<std::pair<std::string, std::vector<double>>> example;
    std::vector<std::string> methods = o_.gp.methods;
    if (external_) methods.push_back(external_->name);
    for (const auto& method : methods) {
      MethodOutcome mo = external_ && method == external_->name
                             ? outside_outcome(external_->predictions / trial_unit(i), n)
                             : run_method(method, problem);
      const std::vector<double>& mean = mo.prediction.mean;
      const bool ok = mo.prediction.status == "ok" && mean.size() == n;
      const bool has_var = ok && mo.noisy_variance.size() == n && train.variance > 0;
      const SubsetFit& subset = mo.prediction.fit ? *mo.prediction.fit : confidence;
      Row row = this->row();
      row["method"] = method;
      row["n_cells"] = static_cast<std::int64_t>(n);
      row["n_observed"] = static_cast<std::int64_t>(observed.size());
      // What the method conditions on (Predictor::on_subset), and the subset whose
      // hyperparameters a GP uses; neither for an outside method.
      if (!(external_ && method == external_->name))
        row["n_train"] = static_cast<std::int64_t>(mo.n_train);
      if (mo.prediction.fit) row["n_subset"] = static_cast<std::int64_t>(subset.cells().size());
      row["smse_obs_truth"] = number_cell(smse(m.truth, m.mean, obs_mask));
      if (ok) {
        row["coverage"] = number_cell(static_cast<double>(finite_count(mean)) / n);
        row["smse_pred_obs"] = number_cell(smse(m.mean, mean, obs_mask));
        row["smse_pred_truth_observed"] = number_cell(smse(m.truth, mean, obs_mask));
        row["smse_pred_truth_all"] = number_cell(smse(m.truth, mean));
      }
      if (has_var) {
        row["msll_all"] =
            number_cell(msll(m.truth, mean, mo.noisy_variance, train.mean, train.variance));
        row["msll_observed"] = number_cell(
            msll(m.truth, mean, mo.noisy_variance, train.mean, train.variance, obs_mask));
      }
      if (const gp::GpRegressor* h = mo.hyperparameters) {
        row["log_ell"] = number_cell(h->kernel().params()(0));
        row["log_sf"] = number_cell(h->kernel().params()(1));
        row["log_noise"] = number_cell(std::log(h->noise_std()));
        row["fit_status"] = subset.report().status;
        row["fit_iterations"] = static_cast<std::int64_t>(subset.report().iterations);
      }
      out.rows.push_back(row.cells());
      out.row_status.push_back(row_status(mo.status));
      Row t = timing_row();
      t["method"] = method;
      t["predict_s"] = number_cell(mo.seconds);
      out.timing_rows.push_back(t.cells());
      if (ok) example.emplace_back(method, std::move(mo.prediction.mean));
    }
    if (static_cast<int>(s) == o_.example_scene && r == 0 && g + 1 == o_.fusion.recognition.size())
      out.artifacts["example/example_map.csv"] = example_table(m, example).to_csv();
    return out;
  }

  // ---- outside methods: a unit is a trial (every method sees the same fused map)
  std::vector<harness::ExportUnit> export_units() const override { return trial_units(); }
  harness::UnitFiles export_files(std::size_t i) const override { return map_files(data(i).m); }
  harness::UnitFiles method_predictions(std::size_t i, const std::string& method) const override {
    harness::require_method(method, predictors().names(), "a method of height-maps");
    const auto [s, r, g] = grid().split<3>(i);
    const TrialData d = data(i);
    Subsets subsets(o_, d, seed_, s, static_cast<int>(o_.resolutions[r]));
    Problem problem = subsets.problem(o_, d);
    return every_cell_prediction_files(run_method(method, problem), d.m.mean.size(), method,
                                       trial_unit(i));
  }
  std::vector<std::string> check_predictions(std::size_t i,
                                             const std::filesystem::path& dir) const override {
    const auto [s, r, g] = grid().split<3>(i);
    const auto side = static_cast<std::size_t>(o_.resolutions[r]);
    (void)read_prediction(dir, side * side);
    return {"prediction.csv"};
  }

 private:
  // What every method of a trial sees: the fused map, its known cells and all cells' centres.
  struct TrialData {
    FusedMap m;
    std::vector<std::size_t> observed, all;
    Eigen::MatrixXd x_all, x_obs;
    Eigen::VectorXd y_obs;
  };
  TrialData data(std::size_t i) const {
    const auto [s, r, g] = grid().split<3>(i);
    const int res = static_cast<int>(o_.resolutions[r]);
    TrialData d{
        sense_and_fuse(o_, seed_, s, res, o_.fusion.recognition[g] == "with"), {}, {}, {}, {}, {}};
    d.observed = known_cells(d.m);
    d.all.resize(d.m.truth.size());
    for (std::size_t c = 0; c < d.all.size(); ++c) d.all[c] = c;
    d.x_all = cell_centres(d.m, d.all);
    d.x_obs = cell_centres(d.m, d.observed);
    d.y_obs = heights(d.m, d.observed);
    return d;
  }
  // The two training subsets of the subset GPs (their draws depend on the scene and resolution).
  struct Subsets {
    SubsetFit confidence, uniform;
    Subsets(const Options& o, const TrialData& d, std::uint64_t seed, std::size_t s, int res)
        : confidence(o, d.m, draw(o, d, seed, "height-maps/confidence", s, res, true)),
          uniform(o, d.m, draw(o, d, seed, "height-maps/uniform", s, res, false)) {}
    Problem problem(const Options& o, const TrialData& d) {
      return Problem{o, d.m, d.observed, d.x_obs, d.y_obs, d.all, d.x_all, confidence, uniform};
    }
    static std::vector<std::size_t> draw(const Options& o, const TrialData& d, std::uint64_t seed,
                                         const char* stream, std::size_t s, int res,
                                         bool by_confidence) {
      Rng rng = Rng::derive(seed, stream, s, static_cast<std::uint64_t>(res));
      return draw_subset(o, d.m, d.observed, by_confidence, rng);
    }
  };

  // Every cell of the example scene: truth, fused map, its variance, and each method's mean.
  static Table example_table(
      const FusedMap& m, const std::vector<std::pair<std::string, std::vector<double>>>& preds) {
    std::vector<std::string> cols{"w", "v", "truth", "fused", "fused_variance", "known"};
    for (const auto& [name, v] : preds) cols.push_back("pred_" + name);
    Table t(cols);
    for (std::size_t c = 0; c < m.truth.size(); ++c) {
      std::vector<Cell> row{static_cast<std::int64_t>(c % m.cols),
                            static_cast<std::int64_t>(c / m.cols),
                            m.truth[c],
                            number_cell(m.mean[c]),
                            number_cell(m.variance[c]),
                            static_cast<std::int64_t>(m.known[c])};
      for (const auto& [name, v] : preds) row.push_back(number_cell(v[c]));
      t.add_row(std::move(row));
    }
    return t;
  }

  Options o_;
  std::uint64_t seed_;
  std::optional<harness::ExternalMethod> external_;
};

// ---------------------------------------------------------------- recorded clouds
struct RecordedScene {
  std::string name;
  FusedMap map;  // truth left empty: there is no ground truth for a real scene
};

std::vector<Cell> scene_names(const std::vector<RecordedScene>& scenes) {
  std::vector<Cell> v;
  for (const auto& s : scenes) v.emplace_back(s.name);
  return v;
}

// One method's held-out predictions, pooled over the folds.
struct Pool {
  std::vector<double> truth, mean, var;
  double seconds = 0;
  std::size_t predicted = 0, queried = 0;
  std::string status = "ok";
};

// One hold-out of a recorded map: the observed cells it hides and those it trains on, its name
// ("fold2", "shadow1"), and the number its subset draws are seeded by (with the scene).
struct HoldOut {
  std::string name;
  bool fold = true;
  std::uint64_t split = 0;
  std::vector<std::size_t> train, held;
};

// The map as a hold-out's methods see it: its held cells unknown, the training cells' centres
// and heights, and the held cells' centres.
struct HeldView {
  FusedMap map;
  Eigen::MatrixXd x_train, x_held;
  Eigen::VectorXd y_train;
};

class RecordedPlan final : public harness::GridPlan {
 public:
  RecordedPlan(const Options& o, const harness::RunEnv& env, std::vector<RecordedScene> scenes)
      : GridPlan(TrialGrid().add("scene", scene_names(scenes)),
                 {.inner_keys = {"method"},
                  .results = {"n_cells", "n_observed", "folds", "coverage_heldout", "smse_heldout",
                              "msll_heldout", "n_shadow", "coverage_shadow", "smse_shadow",
                              "msll_shadow"},
                  .timings = {"method", "predict_s"}}),
        o_(o),
        seed_(env.seed),
        external_(env.external),
        scenes_(std::move(scenes)) {
    harness::refuse_builtin_name(external_, predictors().names(), "a method of height-maps");
    if (external_) std::call_once(indexed_, [this] { index_units(); });  // `score`
  }

  // The largest map's cells; its held-out cells (a fold or a shadow) are at most all of them.
  // The maps were fused while the plan was made, so the trials cast no votes.
  std::optional<harness::MemoryEstimate> memory_estimate() const override {
    double cells = 0, cell_m = o_.recorded.cell_size_m;
    for (const RecordedScene& s : scenes_)
      cells = std::max(cells, static_cast<double>(s.map.known.size()));
    return trial_memory(o_, cells, cells, cell_m, false, "recorded.cell_size_m");
  }

  TrialOutput run_trial(std::size_t i) const override {
    const FusedMap& m = scenes_[i].map;
    const int folds = o_.recorded.folds;
    std::vector<std::string> methods = o_.gp.methods;
    if (external_) methods.push_back(external_->name);  // scored from its files
    Split kfold(methods.size()), shadow(methods.size());
    std::size_t n_shadow = 0;
    const std::vector<HoldOut> splits = hold_outs(i);
    const std::size_t n_observed = known_cells(m).size();
    for (std::size_t j = 0; j < splits.size(); ++j) {
      if (!splits[j].fold) n_shadow += splits[j].held.size();
      predict_held(i, j, splits[j], splits[j].fold ? kfold : shadow);
    }
    TrialOutput out;
    for (std::size_t k = 0; k < methods.size(); ++k) {
      const Pool& pool = kfold.pools[k];
      const Pool& sp = shadow.pools[k];
      Row row = this->row();
      row["method"] = methods[k];
      row["n_cells"] = static_cast<std::int64_t>(m.known.size());
      row["n_observed"] = static_cast<std::int64_t>(n_observed);
      row["folds"] = static_cast<std::int64_t>(folds);
      set_scores(row, pool, kfold, "heldout");
      row["n_shadow"] = static_cast<std::int64_t>(n_shadow);
      set_scores(row, sp, shadow, "shadow");
      out.rows.push_back(row.cells());
      out.row_status.push_back(row_status(pool.status != "ok" ? pool.status : sp.status));
      Row t = timing_row();
      t["method"] = methods[k];
      t["predict_s"] = number_cell(pool.seconds / folds);
      out.timing_rows.push_back(t.cells());
    }
    return out;
  }

  // ---- outside methods: a unit is a (scene, hold-out): the fused map with the hold-out's
  // cells unknown; every method sees the same
  std::vector<harness::ExportUnit> export_units() const override {
    std::call_once(indexed_, [this] { index_units(); });
    std::vector<harness::ExportUnit> units;
    for (std::size_t u = 0; u < units_.size(); ++u) units.push_back({unit(u), unit_key(u)});
    return units;
  }
  harness::UnitFiles export_files(std::size_t u) const override {
    const auto [i, j] = units_[u];
    return map_files(held_view(i, hold_outs(i)[j]).map);
  }
  // The method's height of every cell. The hold-out's cells are predicted exactly as a trial
  // predicts them (one query of the held cells: the same doubles); the others, which are not
  // scored, by a second query of the same problem, and where the method leaves one of them
  // unpredicted (outside an interpolator's hull) by the training cells' mean height.
  harness::UnitFiles method_predictions(std::size_t u, const std::string& method) const override {
    harness::require_method(method, predictors().names(), "a method of height-maps");
    const auto [i, j] = units_[u];
    const HoldOut ho = hold_outs(i)[j];
    const HeldView hv = held_view(i, ho);
    std::vector<std::uint8_t> held(hv.map.known.size(), 0);
    for (std::size_t c : ho.held) held[c] = 1;
    std::vector<std::size_t> rest;
    for (std::size_t c = 0; c < held.size(); ++c)
      if (!held[c]) rest.push_back(c);
    const Eigen::MatrixXd x_rest = cell_centres(hv.map, rest);
    SubsetFit confidence = subset(i, ho, hv, 0), uniform = subset(i, ho, hv, 1);
    Problem on_held{o_,      hv.map,    ho.train,   hv.x_train, hv.y_train,
                    ho.held, hv.x_held, confidence, uniform};
    Problem on_rest{o_,   hv.map, ho.train,   hv.x_train, hv.y_train,
                    rest, x_rest, confidence, uniform};
    const MethodOutcome a = run_method(method, on_held), b = run_method(method, on_rest);
    if (a.prediction.mean.size() != ho.held.size() ||
        finite_count(a.prediction.mean) != ho.held.size())
      throw DataError("--predictions-of " + method +
                      ": it does not predict every held-out cell of " + unit(u) + " (" + a.status +
                      "); an outside method must");
    const double fill = stats_of(hv.y_train).mean;
    const bool has_var =
        a.noisy_variance.size() == ho.held.size() && b.noisy_variance.size() == rest.size();
    std::vector<double> mean(held.size(), fill), variance(has_var ? held.size() : 0);
    const auto put = [&](const MethodOutcome& mo, const std::vector<std::size_t>& cells) {
      for (std::size_t q = 0; q < cells.size(); ++q) {
        const bool ok = q < mo.prediction.mean.size() && std::isfinite(mo.prediction.mean[q]);
        if (ok) mean[cells[q]] = mo.prediction.mean[q];
        if (has_var) variance[cells[q]] = ok ? mo.noisy_variance[q] : stats_of(hv.y_train).variance;
      }
    };
    put(a, ho.held);
    put(b, rest);
    return prediction_files(mean, variance);
  }
  std::vector<std::string> check_predictions(std::size_t u,
                                             const std::filesystem::path& dir) const override {
    (void)read_prediction(dir, scenes_[units_[u].first].map.known.size());
    return {"prediction.csv"};
  }

 private:
  // Every method's predictions of the held-out cells of one kind of split, pooled, and the
  // trivial model's training mean and variance summed over its splits (for MSLL).
  struct Split {
    explicit Split(std::size_t methods) : pools(methods) {}
    std::vector<Pool> pools;
    std::vector<double> means, variances;  // the training cells' of each split
  };

  // The map's hold-outs: the folds of a seeded shuffle of its known cells, then each virtual
  // camera's shadows behind the real objects (when they hide some cells and not all).
  std::vector<HoldOut> hold_outs(std::size_t i) const {
    const FusedMap& m = scenes_[i].map;
    const std::vector<std::size_t> observed = known_cells(m);
    std::vector<HoldOut> splits;
    Rng fold_rng = Rng::derive(seed_, "height-maps/folds", i);
    const std::vector<int> fold_of =
        recorded::fold_assignment(observed.size(), o_.recorded.folds, fold_rng);
    for (int fold = 0; fold < o_.recorded.folds; ++fold) {
      HoldOut ho{"fold" + std::to_string(fold), true, static_cast<std::uint64_t>(fold), {}, {}};
      for (std::size_t j = 0; j < observed.size(); ++j)
        (fold_of[j] == fold ? ho.held : ho.train).push_back(observed[j]);
      splits.push_back(std::move(ho));
    }
    std::vector<double> top(m.known.size(), NAN);
    for (std::size_t c : observed) top[c] = m.mean[c];
    const auto hidden =
        recorded::shadow_holdouts(top, m.cols, m.rows, m.cell_m, m.sensor_m, o_.recorded.shadow);
    for (std::size_t view = 0; view < hidden.size(); ++view) {
      HoldOut ho{"shadow" + std::to_string(view), false, view, {}, {}};
      for (std::size_t c : observed) (hidden[view][c] ? ho.held : ho.train).push_back(c);
      if (!ho.held.empty() && !ho.train.empty()) splits.push_back(std::move(ho));
    }
    return splits;
  }

  HeldView held_view(std::size_t i, const HoldOut& ho) const {
    const FusedMap& m = scenes_[i].map;
    HeldView hv{m, {}, {}, heights(m, ho.train)};
    for (auto c : ho.held) hv.map.known[c] = 0;  // unknown for training
    hv.x_train = cell_centres(hv.map, ho.train);
    hv.x_held = cell_centres(hv.map, ho.held);
    return hv;
  }

  // The hold-out's training subset by confidence (which 0) or uniformly (1), seeded by its
  // stream with (scene, split).
  SubsetFit subset(std::size_t i, const HoldOut& ho, const HeldView& hv, int which) const {
    static constexpr std::array<std::array<const char*, 2>, 2> kStreams{
        {{"height-maps/recorded-confidence", "height-maps/recorded-uniform"},
         {"height-maps/shadow-confidence", "height-maps/shadow-uniform"}}};
    Rng rng = Rng::derive(seed_, kStreams[ho.fold ? 0 : 1][which], i, ho.split);
    return SubsetFit(o_, hv.map, draw_subset(o_, hv.map, ho.train, which == 0, rng));
  }

  // Trains every method on the hold-out's training cells and predicts its held ones (unknown
  // for training); the outside method's predictions are read from its unit's file.
  void predict_held(std::size_t i, std::size_t j, const HoldOut& ho, Split& out) const {
    const FusedMap& m = scenes_[i].map;
    const HeldView hv = held_view(i, ho);
    const MeanVariance mv = stats_of(hv.y_train);
    out.means.push_back(mv.mean);
    out.variances.push_back(mv.variance);
    SubsetFit confidence = subset(i, ho, hv, 0), uniform = subset(i, ho, hv, 1);
    Problem problem{o_,      hv.map,    ho.train,   hv.x_train, hv.y_train,
                    ho.held, hv.x_held, confidence, uniform};
    for (std::size_t k = 0; k < out.pools.size(); ++k) {
      Pool& pool = out.pools[k];
      if (pool.status != "ok") continue;  // a method that failed on a split is not scored
      const MethodOutcome mo =
          k < o_.gp.methods.size() ? run_method(o_.gp.methods[k], problem) : outside_held(i, j, ho);
      pool.seconds += mo.seconds;
      if (mo.prediction.status != "ok") {
        pool.status = mo.status;
        continue;
      }
      for (std::size_t q = 0; q < ho.held.size(); ++q) {
        pool.truth.push_back(m.mean[ho.held[q]]);
        pool.mean.push_back(mo.prediction.mean[q]);
        pool.var.push_back(mo.noisy_variance.empty() ? NAN : mo.noisy_variance[q]);
      }
      pool.predicted += finite_count(mo.prediction.mean);
      pool.queried += ho.held.size();
    }
  }

  // The outside method's heights (and variances) of a hold-out's held cells, from its file.
  MethodOutcome outside_held(std::size_t i, std::size_t j, const HoldOut& ho) const {
    const std::vector<std::vector<double>> p =
        read_prediction(external_->predictions / unit(unit_of(i, j)), scenes_[i].map.known.size());
    MethodOutcome mo;
    mo.status = "ok";
    for (std::size_t c : ho.held) {
      mo.prediction.mean.push_back(p[0][c]);
      if (!p[1].empty()) mo.noisy_variance.push_back(p[1][c]);
    }
    mo.seconds = NAN;  // the outside method's time is its own
    return mo;
  }

  static void set_scores(Row& row, const Pool& pool, const Split& split, const std::string& tag) {
    if (pool.status != "ok" || split.means.empty()) return;
    const auto n = static_cast<double>(split.means.size());
    double train_mean = 0, train_var = 0;  // the trivial model's, averaged over the splits
    for (std::size_t k = 0; k < split.means.size(); ++k) {
      train_mean += split.means[k] / n;
      train_var += split.variances[k] / n;
    }
    if (pool.queried)
      row["coverage_" + tag] = number_cell(static_cast<double>(pool.predicted) / pool.queried);
    row["smse_" + tag] = number_cell(smse(pool.truth, pool.mean));
    if (finite_count(pool.var) > 0 && train_var > 0)
      row["msll_" + tag] =
          number_cell(msll(pool.truth, pool.mean, pool.var, train_mean, train_var));
  }

  // ---- the units: every (scene, hold-out), scene-major
  void index_units() const {
    for (std::size_t i = 0; i < scenes_.size(); ++i) {
      first_unit_.push_back(units_.size());
      std::vector<std::string> names;
      for (const HoldOut& ho : hold_outs(i)) names.push_back(ho.name);
      for (std::size_t j = 0; j < names.size(); ++j) units_.emplace_back(i, j);
      split_names_.push_back(std::move(names));
    }
  }
  std::size_t unit_of(std::size_t i, std::size_t j) const { return first_unit_[i] + j; }
  std::vector<std::pair<std::string, Cell>> unit_key(std::size_t u) const {
    const auto [i, j] = units_[u];
    return {{"scene", scenes_[i].name}, {"split", split_names_[i][j]}};
  }
  std::string unit(std::size_t u) const { return harness::unit_id(unit_key(u)); }

  Options o_;
  std::uint64_t seed_;
  std::optional<harness::ExternalMethod> external_;
  std::vector<RecordedScene> scenes_;
  mutable std::once_flag indexed_;
  mutable std::vector<std::pair<std::size_t, std::size_t>> units_;  // (scene, hold-out)
  mutable std::vector<std::size_t> first_unit_;
  mutable std::vector<std::vector<std::string>> split_names_;
};

std::vector<RecordedScene> load_recorded(const Options& o, const Params& p,
                                         const harness::RunEnv& env) {
  std::vector<RecordedScene> scenes;
  for (const auto& file : recorded::files(o.recorded.folder, env, p))
    scenes.push_back({file.filename().string(),
                      fuse_recorded(o, recorded::load_table_scene(
                                           file, o.recorded.plane_inlier_distance_m, env.seed))});
  return scenes;
}

}  // namespace

harness::MemoryEstimate trial_memory(const Options& o, double cells, double queries, double cell_m,
                                     bool voxels, const std::string& key) {
  const double column = std::ceil(o.votes.max_height_m / cell_m);
  const double voxel_phase = voxels ? 6.0 * cells * column : 0.0;
  const double n = std::min(cells, static_cast<double>(o.gp.free_samples + o.gp.occupied_samples));
  // The predictors hold an n x block cross-covariance (and two working copies) of a block of
  // query cells at a time (gp/blocks.hpp; the larger of the exact and the sparse GPs' blocks),
  // and mean and variance of every query.
  const double block =
      std::min(queries, static_cast<double>(std::max(gp::kExactPredictionBlock, gp::kSparseBlock)));
  const double gp_phase = 8.0 * (3.0 * n * block + 7.0 * n * n + 2.0 * queries);
  const double maps = 10.0 * 8.0 * cells;
  const bool voxels_lead = voxel_phase > gp_phase;
  return {std::max(voxel_phase, gp_phase) + maps, key,
          "at least: " + std::to_string(std::lround(cells)) + " cells, " +
              (voxels_lead ? std::to_string(std::lround(column)) + " voxels per column"
                           : "GP prediction from " + std::to_string(std::lround(n)) + " samples") +
              "; the compact GP's sparse factor comes on top"};
}

harness::MemoryEstimate synthetic_trial_memory(const Options& o) {
  const double res =
      static_cast<double>(*std::max_element(o.resolutions.begin(), o.resolutions.end()));
  return trial_memory(o, res * res, res * res, o.scene.table_size_m / res, true,
                      "grid.resolutions");
}

std::unique_ptr<harness::StudyPlan> make_plan(const Options& o, const Params& p,
                                              const harness::RunEnv& env) {
  if (o.source == Source::kRecorded)
    return std::make_unique<RecordedPlan>(o, env, load_recorded(o, p, env));
  if (o.mode == Mode::kExploration) return make_exploration_plan(o, env);
  return std::make_unique<SyntheticPlan>(o, env);
}

}  // namespace tabletop::studies::height_maps
