// Study 1's trials. A trial is one (scene, free-sample count, kernel): the camera's occupancy
// grid of the scene, a confidence-weighted training draw from its observed cells (the same for
// every kernel: paired comparisons), a Laplace GP classifier with learned hyperparameters, and
// the AUC of its p(occ) per cell subset.
#include "occupancy_kernels/plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>

#include "tabletop/core/error.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/core/stats.hpp"
#include "tabletop/gp/classifier.hpp"
#include "tabletop/harness/external_files.hpp"
#include "tabletop/harness/stage_clock.hpp"
#include "tabletop/harness/typed_study.hpp"
#include "tabletop/maps/cloud_grid.hpp"
#include "tabletop/maps/occupancy_grid.hpp"
#include "tabletop/maps/training_samples.hpp"
#include "tabletop/synth/scene2d.hpp"

namespace tabletop::studies::occupancy_kernels {
namespace {

using harness::Clock;
using harness::seconds_since;
using harness::TrialOutput;

const std::vector<std::string> kOptimiserColumns{"lml_initial",           "lml",
                                                 "optimizer_status",      "optimizer_iterations",
                                                 "optimizer_evaluations", "laplace_converged"};

std::vector<std::string> with_fit_columns(std::vector<std::string> c) {
  c.insert(c.end(), kOptimiserColumns.begin(), kOptimiserColumns.end());
  c.insert(c.end(), hyperparameter_columns().begin(), hyperparameter_columns().end());
  return c;
}

// Result of one GP fit and prediction on a set of query cells.
struct GpOutcome {
  gp::HyperFitReport report;
  Eigen::VectorXd theta;
  std::vector<std::string> names;
  gp::LaplacePrediction prediction;
  double fit_s = 0, predict_s = 0;
};

using grid_scenes::TrainingSet;

// The kernel column's values: the config's kernels, then an outside method scored from files
// (`tabletop score`), compared with them like one more kernel.
std::vector<std::string> kernel_values(const Options& o, const harness::RunEnv& env) {
  std::vector<std::string> k = o.gp.kernels;
  harness::refuse_builtin_name(env.external, gp::kernel_names(), "a kernel of occupancy-kernels");
  if (env.external) k.push_back(env.external->name);
  return k;
}

// What the synthetic and recorded plans share: the trial grid (scene x n_free x kernel, keyed
// scene, kernel, n_free), the GP fit, the training draw, and the fit's columns and ROC curves.
class KernelPlan : public harness::GridPlan {
 protected:
  KernelPlan(const Options& o, const harness::RunEnv& env, std::vector<Cell> scenes,
             std::vector<std::string> results)
      : GridPlan(TrialGrid()
                     .add("scene", std::move(scenes))
                     .add("n_free", o.gp.free_samples)
                     .add("kernel", kernel_values(o, env))
                     .columns_in_order({"scene", "kernel", "n_free"}),
                 {.results = with_fit_columns(std::move(results)),
                  .curves = {"method", "subset", "fpr", "tpr"},
                  .timings = {"fit_s", "predict_s"}}),
        o_(o),
        seed_(env.seed),
        external_(env.external) {
    for (int i = 0; i < o.eval.roc_points; ++i)
      fpr_grid_.push_back(static_cast<double>(i) / (o.eval.roc_points - 1));
  }

  // An upper bound: the GP classifier's n training points (the largest free sample plus the
  // occupied ones; fewer when the scene has fewer observed cells) and m query cells: the Laplace
  // fit's seven n x n matrices (the Gram matrix, its derivatives for up to three hyperparameters,
  // the Cholesky factor, B^-1 and R) and the prediction's two n x m matrices, in doubles.
  std::optional<harness::MemoryEstimate> memory_estimate() const override {
    const double m = query_cells();
    const double n = std::min(  // samples are cells: never more than the grid has
        m, static_cast<double>(
               *std::max_element(o_.gp.free_samples.begin(), o_.gp.free_samples.end()) +
               o_.gp.max_occupied_samples));
    return harness::MemoryEstimate{8 * (7 * n * n + 2 * n * m), "gp.free_samples",
                                   "GP classification of up to " + std::to_string(std::lround(n)) +
                                       " samples over " + std::to_string(std::lround(m)) +
                                       " cells"};
  }
  virtual double query_cells() const = 0;

  // The kernel's classifier fitted to (x, y); the fit's report, time and hyperparameters in out.
  gp::GpClassifier fitted(const std::string& kernel, const Eigen::MatrixXd& x,
                          const Eigen::VectorXd& y, GpOutcome& out) const {
    gp::GpClassifier gpc(gp::make_kernel(kernel, 2, o_.gp.init),
                         gp::parse_likelihood(o_.gp.likelihood));
    const auto t = Clock::now();
    out.report = gpc.fit(x, y, o_.gp.fit);
    out.fit_s = seconds_since(t);
    out.theta = gpc.kernel().params();
    out.names = gpc.kernel().param_names();
    return gpc;
  }

  GpOutcome fit_and_predict(const std::string& kernel, const Eigen::MatrixXd& x,
                            const Eigen::VectorXd& y, const Eigen::MatrixXd& x_star) const {
    GpOutcome out;
    const gp::GpClassifier gpc = fitted(kernel, x, y, out);
    const auto t = Clock::now();
    out.prediction = gpc.predict(x_star);
    out.predict_s = seconds_since(t);
    return out;
  }

  TrainingSet draw_training(const std::vector<Eigen::Vector2d>& coords,
                            const std::vector<double>& prob, std::int64_t n_free, Rng& rng) const {
    return grid_scenes::draw_training(
        coords, prob, static_cast<std::size_t>(o_.gp.max_occupied_samples),
        static_cast<std::size_t>(n_free), o_.gp.sampling == "confidence", rng);
  }

  // The optimiser's outcome and the learned log hyperparameters of `fit`.
  static void set_fit(Row& r, const GpOutcome& fit) {
    r["lml_initial"] = number_cell(fit.report.initial_lml);
    r["lml"] = number_cell(fit.report.final_lml);
    r["optimizer_status"] = fit.report.status;
    r["optimizer_iterations"] = static_cast<std::int64_t>(fit.report.iterations);
    r["optimizer_evaluations"] = static_cast<std::int64_t>(fit.report.evaluations);
    r["laplace_converged"] = static_cast<std::int64_t>(fit.report.laplace_converged ? 1 : 0);
    for (std::size_t k = 0; k < fit.names.size(); ++k)
      r[fit.names[k]] = number_cell(fit.theta(static_cast<Eigen::Index>(k)));
  }

  void add_curve(TrialOutput& out, const std::string& method, const std::string& subset,
                 const std::vector<double>& scores, const std::vector<int>& labels) const {
    const auto tpr = roc_at(roc_curve(scores, labels), fpr_grid_);
    for (std::size_t k = 0; k < fpr_grid_.size(); ++k) {
      Row c = curve_row();
      c["method"] = method;
      c["subset"] = subset;
      c["fpr"] = fpr_grid_[k];
      c["tpr"] = number_cell(tpr[k]);
      out.curves.push_back(c.cells());
    }
  }

  void add_timing(TrialOutput& out, double fit_s, double predict_s) const {
    Row t = timing_row();
    t["fit_s"] = fit_s;
    t["predict_s"] = predict_s;
    out.timing_rows.push_back(t.cells());
  }

  Options o_;
  std::uint64_t seed_;
  std::optional<harness::ExternalMethod> external_;
  std::vector<double> fpr_grid_;
};

std::vector<Cell> scene_numbers(int n) {
  std::vector<Cell> v;
  for (int s = 0; s < n; ++s) v.emplace_back(static_cast<std::int64_t>(s));
  return v;
}

// ---------------------------------------------------------------- synthetic scenes
class SyntheticPlan final : public KernelPlan {
 public:
  SyntheticPlan(const Options& o, const harness::RunEnv& env)
      : KernelPlan(o, env, scene_numbers(o.scenes),
                   {"n_cells", "n_observed", "n_unobserved", "n_occupied", "n_occupied_unobserved",
                    "n_train", "n_train_occupied", "n_train_free", "auc_all", "auc_unobserved",
                    "auc_observed", "camera_auc_all", "camera_auc_unobserved"}),
        example_kernel_(example_kernel(o)),
        example_free_(example_free_samples(o)) {}

  double query_cells() const override {
    return static_cast<double>(o_.scene.cols) * static_cast<double>(o_.scene.rows);
  }

  TrialOutput run_trial(std::size_t i) const override {
    const auto [s, f, k] = grid().split<3>(i);
    const std::int64_t n_free = o_.gp.free_samples[f];
    const bool outside = k == o_.gp.kernels.size();  // the method scored from files
    const std::string kernel = outside ? external_->name : o_.gp.kernels[k];
    const Inputs in = inputs(s, f);
    const synth::Scene2D& scene = in.gs.scene;
    const maps::OccupancyGrid& camera = in.gs.camera;
    const std::size_t n = camera.size();
    const std::vector<Eigen::Vector2d>& coords = in.coords;
    const std::vector<double>& prob = in.prob;
    const std::size_t observed = in.observed;
    const TrainingSet& train = in.train;
    GpOutcome gp;
    if (outside) {
      const std::vector<double> p = read_prediction(external_->predictions / unit(s, f), n);
      gp.prediction.probability = Eigen::Map<const Eigen::VectorXd>(p.data(), p.size());
      gp.fit_s = gp.predict_s = NAN;  // the outside method's time is its own
    } else {
      gp = fit_and_predict(kernel, train.x, train.y, all_cells(coords));
    }

    std::vector<int> truth(scene.occupied.begin(), scene.occupied.end());
    std::vector<double> gp_p(gp.prediction.probability.data(),
                             gp.prediction.probability.data() + n);
    std::vector<double> gp_un, cam_un, gp_obs;
    std::vector<int> truth_un, truth_obs;
    std::int64_t occ = 0, occ_un = 0;
    for (std::size_t c = 0; c < n; ++c) {
      occ += truth[c];
      if (camera.observed(c)) {
        gp_obs.push_back(gp_p[c]), truth_obs.push_back(truth[c]);
      } else {
        gp_un.push_back(gp_p[c]), cam_un.push_back(prob[c]), truth_un.push_back(truth[c]);
        occ_un += truth[c];
      }
    }
    TrialOutput out;
    Row r = row();
    r["n_cells"] = static_cast<std::int64_t>(n);
    r["n_observed"] = static_cast<std::int64_t>(observed);
    r["n_unobserved"] = static_cast<std::int64_t>(n - observed);
    r["n_occupied"] = occ;
    r["n_occupied_unobserved"] = occ_un;
    r["n_train"] = static_cast<std::int64_t>(train.x.rows());
    r["n_train_occupied"] = static_cast<std::int64_t>(train.occupied);
    r["n_train_free"] = static_cast<std::int64_t>(train.free);
    r["auc_all"] = number_cell(auc(gp_p, truth));
    r["auc_unobserved"] = number_cell(auc(gp_un, truth_un));
    r["auc_observed"] = number_cell(auc(gp_obs, truth_obs));
    r["camera_auc_all"] = number_cell(auc(prob, truth));
    r["camera_auc_unobserved"] = number_cell(auc(cam_un, truth_un));
    if (!outside) set_fit(r, gp);
    out.rows.push_back(r.cells());
    add_timing(out, gp.fit_s, gp.predict_s);
    add_curve(out, kernel, "all", gp_p, truth);
    add_curve(out, kernel, "unobserved", gp_un, truth_un);
    if (k == 0) {  // the camera-only grid is the same for every kernel: once per (scene, n_free)
      add_curve(out, "camera", "all", prob, truth);
      add_curve(out, "camera", "unobserved", cam_un, truth_un);
    }
    if (!outside && static_cast<int>(s) == o_.eval.example_scene && kernel == example_kernel_ &&
        n_free == example_free_)
      out.artifacts["example/example_grid.csv"] =
          example_table(camera, truth, gp, train, coords).to_csv();
    return out;
  }

  // ---- outside methods: a unit is a (scene, n_free): every kernel sees its training draw
  std::vector<harness::ExportUnit> export_units() const override {
    std::vector<harness::ExportUnit> units;
    for (std::size_t s = 0; s < static_cast<std::size_t>(o_.scenes); ++s)
      for (std::size_t f = 0; f < o_.gp.free_samples.size(); ++f)
        units.push_back({unit(s, f), unit_key(s, f)});
    return units;
  }
  harness::UnitFiles export_files(std::size_t u) const override {
    const auto [s, f] = unit_of(u);
    const Inputs in = inputs(s, f);
    const maps::OccupancyGrid& camera = in.gs.camera;
    std::vector<double> w, v, observed, p_sensor, tw, tv, label;
    for (std::size_t c = 0; c < camera.size(); ++c) {
      w.push_back(in.coords[c].x()), v.push_back(in.coords[c].y());
      observed.push_back(camera.observed(c) ? 1 : 0), p_sensor.push_back(in.prob[c]);
    }
    for (Eigen::Index r = 0; r < in.train.x.rows(); ++r)
      tw.push_back(in.train.x(r, 0)), tv.push_back(in.train.x(r, 1)),
          label.push_back(in.train.y(r));
    return {{"grid.json", "{\"cols\": " + std::to_string(camera.cols) +
                              ", \"rows\": " + std::to_string(camera.rows) + "}\n"},
            {"cells.csv",
             harness::csv_columns({"w", "v", "observed", "p_sensor"}, {w, v, observed, p_sensor})},
            {"training.csv", harness::csv_columns({"w", "v", "label"}, {tw, tv, label})}};
  }
  harness::UnitFiles method_predictions(std::size_t u, const std::string& method) const override {
    harness::require_method(method, o_.gp.kernels, "one of the config's gp.kernels");
    const auto [s, f] = unit_of(u);
    const Inputs in = inputs(s, f);
    const GpOutcome gp = fit_and_predict(method, in.train.x, in.train.y, all_cells(in.coords));
    const Eigen::VectorXd& p = gp.prediction.probability;
    return {{"p_occupied.csv",
             harness::csv_columns({"p_occupied"},
                                  {std::vector<double>(p.data(), p.data() + p.size())})}};
  }
  std::vector<std::string> check_predictions(std::size_t /* every unit has the grid's cells */,
                                             const std::filesystem::path& dir) const override {
    (void)read_prediction(
        dir, static_cast<std::size_t>(o_.scene.cols) * static_cast<std::size_t>(o_.scene.rows));
    return {"p_occupied.csv"};
  }

 private:
  // What every kernel of a (scene, n_free) sees: the scene's camera grid and the training draw.
  // The scene and its observation depend on the scene only; the draw on the scene and the sample
  // count (paired comparisons).
  struct Inputs {
    grid_scenes::GridScene gs;
    std::vector<Eigen::Vector2d> coords;
    std::vector<double> prob;
    std::size_t observed = 0;
    TrainingSet train;
  };
  Inputs inputs(std::size_t s, std::size_t f) const {
    const std::int64_t n_free = o_.gp.free_samples[f];
    Inputs in{
        grid_scenes::synthetic_scene(o_.scene, o_.camera, seed_, "occupancy-kernels/scene", s),
        {},
        {},
        0,
        {}};
    const maps::OccupancyGrid& camera = in.gs.camera;
    const std::size_t n = camera.size();
    in.coords.resize(n);
    in.prob.resize(n);
    std::vector<Eigen::Vector2d> cand_coords;
    std::vector<double> cand_prob;
    for (std::size_t c = 0; c < n; ++c) {
      in.coords[c] = Eigen::Vector2d(static_cast<double>(c % camera.cols),
                                     static_cast<double>(c / camera.cols));
      in.prob[c] = camera.probability(c);
      if (!camera.observed(c)) continue;
      ++in.observed;
      cand_coords.push_back(in.coords[c]), cand_prob.push_back(in.prob[c]);
    }
    Rng sample_rng =
        Rng::derive(seed_, "occupancy-kernels/sample", s, static_cast<std::uint64_t>(n_free));
    in.train = draw_training(cand_coords, cand_prob, n_free, sample_rng);
    return in;
  }
  static Eigen::MatrixXd all_cells(const std::vector<Eigen::Vector2d>& coords) {
    Eigen::MatrixXd all(static_cast<Eigen::Index>(coords.size()), 2);
    for (std::size_t c = 0; c < coords.size(); ++c)
      all.row(static_cast<Eigen::Index>(c)) = coords[c].transpose();
    return all;
  }
  std::pair<std::size_t, std::size_t> unit_of(std::size_t u) const {
    return {u / o_.gp.free_samples.size(), u % o_.gp.free_samples.size()};
  }
  std::vector<std::pair<std::string, Cell>> unit_key(std::size_t s, std::size_t f) const {
    return {{"scene", static_cast<std::int64_t>(s)}, {"n_free", o_.gp.free_samples[f]}};
  }
  std::string unit(std::size_t s, std::size_t f) const { return harness::unit_id(unit_key(s, f)); }
  // p_occupied.csv: p(occupied) of every cell, in cells.csv's order (c = v * cols + w).
  static std::vector<double> read_prediction(const std::filesystem::path& dir, std::size_t n) {
    return harness::read_prediction_column(dir / "p_occupied.csv", "p_occupied", n, 0.0, 1.0);
  }

  // Every cell of the example scene: truth, camera grid, GP prediction and training labels.
  static Table example_table(const maps::OccupancyGrid& camera, const std::vector<int>& truth,
                             const GpOutcome& gp, const TrainingSet& train,
                             const std::vector<Eigen::Vector2d>& coords) {
    Table t(
        {"w", "v", "truth", "observed", "camera_p", "gp_p", "gp_mean", "gp_std", "train_label"});
    std::vector<Cell> label(camera.size());
    for (Eigen::Index r = 0; r < train.x.rows(); ++r) {
      const std::size_t c = static_cast<std::size_t>(train.x(r, 1)) * camera.cols +
                            static_cast<std::size_t>(train.x(r, 0));
      label[c] = static_cast<std::int64_t>(train.y(r));
    }
    for (std::size_t c = 0; c < camera.size(); ++c) {
      const auto ci = static_cast<Eigen::Index>(c);
      t.add_row({static_cast<std::int64_t>(coords[c].x()), static_cast<std::int64_t>(coords[c].y()),
                 static_cast<std::int64_t>(truth[c]), static_cast<std::int64_t>(camera.observed(c)),
                 camera.probability(c), gp.prediction.probability(ci), gp.prediction.mean(ci),
                 std::sqrt(gp.prediction.variance(ci)), label[c]});
    }
    return t;
  }

  std::string example_kernel_;
  std::int64_t example_free_;
};

// ---------------------------------------------------------------- recorded clouds
struct RecordedScene {
  std::string name;
  maps::CloudGrid grid;
};

std::vector<Cell> scene_names(const std::vector<RecordedScene>& scenes) {
  std::vector<Cell> v;
  for (const auto& s : scenes) v.emplace_back(s.name);
  return v;
}

// A real scene's cells: observed (with p(occ) from the points' evidence), occluded, unknown.
struct RecordedCells {
  std::vector<std::size_t> observed, occluded;
  std::vector<double> prob;  // per observed cell
  std::size_t unknown = 0, occupied = 0;
};

// One hold-out of a recorded scene at one free-sample count: the observed cells it hides
// (indices into RecordedCells::observed, in order) and the training draw from the other observed
// cells. A fold ("fold2") also predicts the scene's occluded cells (mean_p_occluded); a virtual
// camera's shadows ("shadow1") predict only what they hide.
struct HoldOut {
  std::string name;
  bool fold = true;
  std::vector<std::size_t> held;
  TrainingSet train;
};

// A scene's cells and its hold-outs: the folds of a seeded shuffle of the observed cells (shared
// by every kernel), then each virtual camera whose shadows hide any observed cell.
struct SceneHoldOuts {
  RecordedCells cells;
  std::vector<HoldOut> splits;
};

// A trial's (or a unit's) p(occ) of one hold-out's query cells: its held cells, then (a fold's)
// the occluded ones.
struct HeldPrediction {
  std::vector<double> p;
  GpOutcome fit;  // a built-in kernel's
};

class RecordedPlan final : public KernelPlan {
 public:
  RecordedPlan(const Options& o, const harness::RunEnv& env, std::vector<RecordedScene> scenes)
      : KernelPlan(o, env, scene_names(scenes),
                   {"n_cells", "n_observed", "n_occupied_observed", "n_occluded", "n_unknown",
                    "folds", "auc_heldout", "baseline_auc_heldout", "mean_p_occluded", "n_shadow",
                    "n_occupied_shadow", "auc_shadow", "baseline_auc_shadow"}),
        scenes_(std::move(scenes)),
        example_kernel_(example_kernel(o)),
        example_free_(example_free_samples(o)) {
    for (std::size_t s = 0; s < scenes_.size(); ++s)
      if (scenes_[s].name == o.eval.example_cloud) example_ = s;
    if (external_) std::call_once(indexed_, [this] { index_units(); });  // `score`
  }

  double query_cells() const override {  // the largest scene's grid
    double m = 0;
    for (const auto& sc : scenes_)
      m = std::max(m, static_cast<double>(sc.grid.cols) * static_cast<double>(sc.grid.rows));
    return m;
  }

  TrialOutput run_trial(std::size_t i) const override {
    const auto [s, f, k] = grid().split<3>(i);
    const std::int64_t n_free = o_.gp.free_samples[f];
    const bool outside = k == o_.gp.kernels.size();  // the method scored from files
    const std::string kernel = outside ? external_->name : o_.gp.kernels[k];
    const maps::CloudGrid& g = scenes_[s].grid;
    const SceneHoldOuts h = hold_outs(s, n_free);
    const RecordedCells& cells = h.cells;
    const int folds = o_.recorded.folds;
    const std::size_t n_occluded = cells.occluded.size();
    std::vector<double> scores, baseline, shadow_scores;
    std::vector<int> labels, shadow_labels;
    double p_occluded_sum = 0, fit_s = 0, predict_s = 0;
    GpOutcome last;
    for (std::size_t split = 0; split < h.splits.size(); ++split) {
      const HoldOut& ho = h.splits[split];
      const HeldPrediction pred =
          outside ? read_held(UnitRef{s, f, split}, h) : predict_held(s, k, h, ho);
      for (std::size_t j = 0; j < ho.held.size(); ++j) {
        const int label = cells.prob[ho.held[j]] > 0.5 ? 1 : 0;
        (ho.fold ? scores : shadow_scores).push_back(pred.p[j]);
        (ho.fold ? labels : shadow_labels).push_back(label);
        if (ho.fold) baseline.push_back(0.5);  // no evidence in the camera-only grid
      }
      if (!ho.fold) continue;
      for (std::size_t j = 0; j < n_occluded; ++j) p_occluded_sum += pred.p[ho.held.size() + j];
      fit_s += pred.fit.fit_s, predict_s += pred.fit.predict_s;
      last = pred.fit;
    }
    TrialOutput out;
    Row r = row();
    r["n_cells"] = static_cast<std::int64_t>(g.evidence.size());
    r["n_observed"] = static_cast<std::int64_t>(cells.observed.size());
    r["n_occupied_observed"] = static_cast<std::int64_t>(cells.occupied);
    r["n_occluded"] = static_cast<std::int64_t>(n_occluded);
    r["n_unknown"] = static_cast<std::int64_t>(cells.unknown);
    r["folds"] = static_cast<std::int64_t>(folds);
    r["auc_heldout"] = number_cell(auc(scores, labels));
    r["baseline_auc_heldout"] = number_cell(auc(baseline, labels));
    if (n_occluded) r["mean_p_occluded"] = number_cell(p_occluded_sum / (folds * n_occluded));
    const std::vector<double> shadow_baseline(shadow_labels.size(), 0.5);
    r["n_shadow"] = static_cast<std::int64_t>(shadow_labels.size());
    r["n_occupied_shadow"] =
        static_cast<std::int64_t>(std::count(shadow_labels.begin(), shadow_labels.end(), 1));
    r["auc_shadow"] = number_cell(auc(shadow_scores, shadow_labels));
    r["baseline_auc_shadow"] = number_cell(auc(shadow_baseline, shadow_labels));
    if (!outside) set_fit(r, last);  // the last fold's fit
    out.rows.push_back(r.cells());
    add_timing(out, fit_s / folds, predict_s / folds);
    add_curve(out, kernel, "heldout", scores, labels);
    if (k == 0) add_curve(out, "camera", "heldout", baseline, labels);
    add_curve(out, kernel, "shadow", shadow_scores, shadow_labels);
    if (k == 0) add_curve(out, "camera", "shadow", shadow_baseline, shadow_labels);
    if (!outside && s == example_ && kernel == example_kernel_ && n_free == example_free_)
      out.artifacts["example/recorded_map.csv"] = map_table(s, k, n_free, cells).to_csv();
    return out;
  }

  // ---- outside methods: a unit is a (scene, n_free, hold-out): the scene's grid with that
  // hold-out's cells unobserved, and its training draw; every kernel sees the same
  std::vector<harness::ExportUnit> export_units() const override {
    std::call_once(indexed_, [this] { index_units(); });
    std::vector<harness::ExportUnit> units;
    for (const UnitRef& u : units_) units.push_back({unit(u), unit_key(u)});
    return units;
  }
  harness::UnitFiles export_files(std::size_t u) const override {
    const UnitRef& ref = units_[u];
    const maps::CloudGrid& g = scenes_[ref.scene].grid;
    const SceneHoldOuts h = hold_outs(ref.scene, o_.gp.free_samples[ref.free]);
    const HoldOut& ho = h.splits[ref.split];
    const std::size_t n = g.evidence.size();
    std::vector<double> w(n), v(n), observed(n, 0.0), p_sensor(n, 0.5), tw, tv, label;
    for (std::size_t c = 0; c < n; ++c)
      w[c] = static_cast<double>(c % g.cols), v[c] = static_cast<double>(c / g.cols);
    for (std::size_t j = 0; j < h.cells.observed.size(); ++j)
      observed[h.cells.observed[j]] = 1, p_sensor[h.cells.observed[j]] = h.cells.prob[j];
    for (std::size_t j : ho.held)  // hidden: as unknown to the method as a cell never seen
      observed[h.cells.observed[j]] = 0, p_sensor[h.cells.observed[j]] = 0.5;
    for (Eigen::Index r = 0; r < ho.train.x.rows(); ++r)
      tw.push_back(ho.train.x(r, 0)), tv.push_back(ho.train.x(r, 1)),
          label.push_back(ho.train.y(r));
    char cell[32];
    std::snprintf(cell, sizeof cell, "%.17g", g.cell_size_m);
    return {{"grid.json", "{\"cols\": " + std::to_string(g.cols) + ", \"rows\": " +
                              std::to_string(g.rows) + ", \"cell_size_m\": " + cell + "}\n"},
            {"cells.csv",
             harness::csv_columns({"w", "v", "observed", "p_sensor"}, {w, v, observed, p_sensor})},
            {"training.csv", harness::csv_columns({"w", "v", "label"}, {tw, tv, label})}};
  }
  // The kernel's p(occ) of every cell, trained on the unit's draw. The hold-out's query cells
  // are predicted exactly as a trial does (one query of the held and occluded cells, so the
  // same doubles); the other cells, which are not scored, by a second query of the same fit.
  harness::UnitFiles method_predictions(std::size_t u, const std::string& method) const override {
    harness::require_method(method, o_.gp.kernels, "one of the config's gp.kernels");
    const UnitRef& ref = units_[u];
    const maps::CloudGrid& g = scenes_[ref.scene].grid;
    const SceneHoldOuts h = hold_outs(ref.scene, o_.gp.free_samples[ref.free]);
    const HoldOut& ho = h.splits[ref.split];
    GpOutcome fit;
    const gp::GpClassifier gpc = fitted(method, ho.train.x, ho.train.y, fit);
    const std::vector<std::size_t> query = query_cells_of(h, ho);
    std::vector<std::uint8_t> queried(g.evidence.size(), 0);
    for (std::size_t c : query) queried[c] = 1;
    std::vector<std::size_t> rest;
    for (std::size_t c = 0; c < queried.size(); ++c)
      if (!queried[c]) rest.push_back(c);
    std::vector<double> p(g.evidence.size());
    const auto predict = [&](const std::vector<std::size_t>& cells) {
      const Eigen::VectorXd q = gpc.predict(coords_of(g, cells)).probability;
      for (std::size_t j = 0; j < cells.size(); ++j) p[cells[j]] = q(static_cast<Eigen::Index>(j));
    };
    predict(query);
    predict(rest);
    return {{"p_occupied.csv", harness::csv_columns({"p_occupied"}, {p})}};
  }
  std::vector<std::string> check_predictions(std::size_t u,
                                             const std::filesystem::path& dir) const override {
    (void)read_prediction(dir, scenes_[units_[u].scene].grid.evidence.size());
    return {"p_occupied.csv"};
  }

 private:
  SceneHoldOuts hold_outs(std::size_t s, std::int64_t n_free) const {
    const maps::CloudGrid& g = scenes_[s].grid;
    SceneHoldOuts h{classify(g), {}};
    const RecordedCells& cells = h.cells;
    const auto draw = static_cast<std::uint64_t>(n_free);
    Rng fold_rng = Rng::derive(seed_, "occupancy-kernels/folds", s);
    const std::vector<int> fold_of =
        recorded::fold_assignment(cells.observed.size(), o_.recorded.folds, fold_rng);
    for (int fold = 0; fold < o_.recorded.folds; ++fold) {
      Rng rng = Rng::derive(seed_, "occupancy-kernels/recorded-sample",
                            s * 1000 + static_cast<std::uint64_t>(fold), draw);
      h.splits.push_back(hold_out("fold" + std::to_string(fold), true, g, cells, n_free, rng,
                                  [&](std::size_t j) { return fold_of[j] == fold; }));
    }
    // The occlusion-shaped hold-outs: for each virtual camera, the observed cells in its
    // shadows behind the real objects (pooled over the views).
    std::vector<double> top(g.evidence.size(), NAN);
    for (std::size_t j = 0; j < cells.observed.size(); ++j) {
      const std::size_t c = cells.observed[j];
      top[c] = g.evidence[c] == maps::CellEvidence::kOccupied ? g.top_height_m[c] : 0.0;
    }
    const auto hidden = recorded::shadow_holdouts(top, g.cols, g.rows, g.cell_size_m, g.sensor_m,
                                                  o_.recorded.shadow);
    for (std::size_t view = 0; view < hidden.size(); ++view) {
      const auto in_shadow = [&](std::size_t j) { return hidden[view][cells.observed[j]] != 0; };
      bool any = false;
      for (std::size_t j = 0; j < cells.observed.size() && !any; ++j) any = in_shadow(j);
      if (!any) continue;
      Rng rng = Rng::derive(seed_, "occupancy-kernels/shadow-sample", s * 1000 + view, draw);
      h.splits.push_back(
          hold_out("shadow" + std::to_string(view), false, g, cells, n_free, rng, in_shadow));
    }
    return h;
  }

  // The observed cells j with held_out(j) are hidden; n_free samples (and the occupied ones)
  // are drawn from the others.
  template <class HeldOut>
  HoldOut hold_out(std::string name, bool fold, const maps::CloudGrid& g,
                   const RecordedCells& cells, std::int64_t n_free, Rng& rng,
                   HeldOut held_out) const {
    HoldOut ho{std::move(name), fold, {}, {}};
    std::vector<Eigen::Vector2d> cand_coords;
    std::vector<double> cand_prob;
    for (std::size_t j = 0; j < cells.observed.size(); ++j) {
      if (held_out(j))
        ho.held.push_back(j);
      else
        cand_coords.push_back(coord(g, cells.observed[j])), cand_prob.push_back(cells.prob[j]);
    }
    ho.train = draw_training(cand_coords, cand_prob, n_free, rng);
    return ho;
  }

  static Eigen::Vector2d coord(const maps::CloudGrid& g, std::size_t c) {
    return {static_cast<double>(c % g.cols), static_cast<double>(c / g.cols)};
  }
  static Eigen::MatrixXd coords_of(const maps::CloudGrid& g,
                                   const std::vector<std::size_t>& cells) {
    Eigen::MatrixXd x(static_cast<Eigen::Index>(cells.size()), 2);
    for (std::size_t j = 0; j < cells.size(); ++j)
      x.row(static_cast<Eigen::Index>(j)) = coord(g, cells[j]).transpose();
    return x;
  }
  // The grid cells a hold-out's fit predicts, in order: its held cells, then (a fold's) the
  // occluded ones.
  static std::vector<std::size_t> query_cells_of(const SceneHoldOuts& h, const HoldOut& ho) {
    std::vector<std::size_t> q;
    for (std::size_t j : ho.held) q.push_back(h.cells.observed[j]);
    if (ho.fold) q.insert(q.end(), h.cells.occluded.begin(), h.cells.occluded.end());
    return q;
  }
  HeldPrediction predict_held(std::size_t s, std::size_t k, const SceneHoldOuts& h,
                              const HoldOut& ho) const {
    HeldPrediction out;
    out.fit = fit_and_predict(o_.gp.kernels[k], ho.train.x, ho.train.y,
                              coords_of(scenes_[s].grid, query_cells_of(h, ho)));
    const Eigen::VectorXd& p = out.fit.prediction.probability;
    out.p.assign(p.data(), p.data() + p.size());
    return out;
  }

  // ---- the units of outside methods: every (scene, n_free, hold-out), scene-major
  struct UnitRef {
    std::size_t scene, free, split;
  };
  // The hold-outs' names per scene (the same at every n_free) and the units in order.
  void index_units() const {
    for (std::size_t s = 0; s < scenes_.size(); ++s) {
      std::vector<std::string> names;
      for (const HoldOut& ho : hold_outs(s, o_.gp.free_samples.front()).splits)
        names.push_back(ho.name);
      for (std::size_t f = 0; f < o_.gp.free_samples.size(); ++f)
        for (std::size_t j = 0; j < names.size(); ++j) units_.push_back({s, f, j});
      split_names_.push_back(std::move(names));
    }
  }
  std::vector<std::pair<std::string, Cell>> unit_key(const UnitRef& u) const {
    return {{"scene", scenes_[u.scene].name},
            {"n_free", o_.gp.free_samples[u.free]},
            {"split", split_names_[u.scene][u.split]}};
  }
  std::string unit(const UnitRef& u) const { return harness::unit_id(unit_key(u)); }
  // p_occupied.csv: p(occupied) of every cell of the scene's grid (c = v * cols + w).
  static std::vector<double> read_prediction(const std::filesystem::path& dir, std::size_t n) {
    return harness::read_prediction_column(dir / "p_occupied.csv", "p_occupied", n, 0.0, 1.0);
  }
  // The outside method's p(occ) of a hold-out's query cells, from its unit's file.
  HeldPrediction read_held(const UnitRef& u, const SceneHoldOuts& h) const {
    const std::vector<double> all =
        read_prediction(external_->predictions / unit(u), scenes_[u.scene].grid.evidence.size());
    HeldPrediction out;
    for (std::size_t c : query_cells_of(h, h.splits[u.split])) out.p.push_back(all[c]);
    out.fit.fit_s = out.fit.predict_s = NAN;  // the outside method's time is its own
    return out;
  }

  // The map figure's cells: what the sensor gave each cell, its observed p(occ), and the
  // kernel's p(occ) of every cell trained on n_free samples of all observed cells.
  Table map_table(std::size_t s, std::size_t k, std::int64_t n_free,
                  const RecordedCells& cells) const {
    const maps::CloudGrid& g = scenes_[s].grid;
    std::vector<Eigen::Vector2d> coords;
    for (auto c : cells.observed)
      coords.emplace_back(static_cast<double>(c % g.cols), static_cast<double>(c / g.cols));
    Rng rng =
        Rng::derive(seed_, "occupancy-kernels/map-sample", s, static_cast<std::uint64_t>(n_free));
    const TrainingSet train = draw_training(coords, cells.prob, n_free, rng);
    Eigen::MatrixXd query(static_cast<Eigen::Index>(g.evidence.size()), 2);
    for (std::size_t c = 0; c < g.evidence.size(); ++c)
      query.row(static_cast<Eigen::Index>(c)) << static_cast<double>(c % g.cols),
          static_cast<double>(c / g.cols);
    const GpOutcome fit = fit_and_predict(o_.gp.kernels[k], train.x, train.y, query);
    std::vector<Cell> label(g.evidence.size()), observed_p(g.evidence.size());
    for (Eigen::Index r = 0; r < train.x.rows(); ++r)
      label[static_cast<std::size_t>(train.x(r, 1)) * g.cols +
            static_cast<std::size_t>(train.x(r, 0))] = static_cast<std::int64_t>(train.y(r));
    for (std::size_t j = 0; j < cells.observed.size(); ++j)
      observed_p[cells.observed[j]] = cells.prob[j];
    Table t({"w", "v", "evidence", "observed_p", "gp_p", "train_label"});
    for (std::size_t c = 0; c < g.evidence.size(); ++c) {
      const auto e = g.evidence[c];
      const char* evidence = e == maps::CellEvidence::kOccupied   ? "occupied"
                             : e == maps::CellEvidence::kFree     ? "free"
                             : e == maps::CellEvidence::kOccluded ? "occluded"
                                                                  : "unknown";
      t.add_row({static_cast<std::int64_t>(c % g.cols), static_cast<std::int64_t>(c / g.cols),
                 std::string(evidence), observed_p[c],
                 fit.prediction.probability(static_cast<Eigen::Index>(c)), label[c]});
    }
    return t;
  }

  RecordedCells classify(const maps::CloudGrid& g) const {
    // Evidence of the points in the cell, combined as independent measurements.
    const std::vector<double> l =
        grid_scenes::point_log_odds(g, o_.recorded.p_point_occupied, o_.recorded.p_point_free);
    RecordedCells cells;
    for (std::size_t c = 0; c < g.evidence.size(); ++c) {
      const auto e = g.evidence[c];
      if (e == maps::CellEvidence::kOccupied || e == maps::CellEvidence::kFree) {
        cells.observed.push_back(c);
        cells.prob.push_back(1.0 / (1.0 + std::exp(-l[c])));
        cells.occupied += e == maps::CellEvidence::kOccupied;
      } else if (e == maps::CellEvidence::kOccluded) {
        cells.occluded.push_back(c);
      } else {
        ++cells.unknown;
      }
    }
    return cells;
  }

  std::vector<RecordedScene> scenes_;
  std::string example_kernel_;
  std::int64_t example_free_;
  std::size_t example_ = 0;
  mutable std::once_flag indexed_;
  mutable std::vector<UnitRef> units_;
  mutable std::vector<std::vector<std::string>> split_names_;
};

std::vector<RecordedScene> load_recorded(const Options& o, const Params& p,
                                         const harness::RunEnv& env) {
  std::vector<RecordedScene> scenes;
  for (const auto& file : recorded::files(o.recorded.folder, env, p)) {
    const recorded::TableScene ts =
        recorded::load_table_scene(file, o.recorded.plane_inlier_distance_m, env.seed);
    scenes.push_back(
        {file.filename().string(),
         maps::project_cloud_to_grid(ts.cloud.points, ts.cloud.sensor_origin, ts.plane.normal,
                                     ts.plane.offset, ts.plane.inliers, o.recorded.grid)});
  }
  return scenes;
}

}  // namespace

const std::vector<std::string>& hyperparameter_columns() {
  static const std::vector<std::string> kColumns{"log_ell",   "log_ell1",   "log_ell2", "log_sf",
                                                 "log_alpha", "log_sigma0", "log_sigma"};
  return kColumns;
}

std::unique_ptr<harness::StudyPlan> make_plan(const Options& o, const Params& p,
                                              const harness::RunEnv& env) {
  if (o.source == Source::kSynthetic) return std::make_unique<SyntheticPlan>(o, env);
  std::vector<RecordedScene> scenes = load_recorded(o, p, env);
  if (!o.eval.example_cloud.empty()) {
    std::string names;
    bool found = false;
    for (const auto& s : scenes) {
      found = found || s.name == o.eval.example_cloud;
      names += (names.empty() ? "" : ", ") + s.name;
    }
    if (!found)
      p.fail("eval.example_cloud",
             "'" + o.eval.example_cloud + "' is not one of the clouds read (" + names + ")");
  }
  return std::make_unique<RecordedPlan>(o, env, std::move(scenes));
}

}  // namespace tabletop::studies::occupancy_kernels
