#include "height_maps/exploration.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <mutex>

#include "height_maps/external.hpp"
#include "height_maps/fused_map.hpp"
#include "height_maps/methods.hpp"
#include "height_maps/plan.hpp"
#include "tabletop/core/error.hpp"
#include "tabletop/core/regression_metrics.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/explore/coverage.hpp"
#include "tabletop/explore/roadmap.hpp"
#include "tabletop/explore/variance_field.hpp"
#include "tabletop/harness/external_files.hpp"
#include "tabletop/harness/stage_clock.hpp"
#include "tabletop/harness/typed_study.hpp"
#include "tabletop/synth/stereo_camera.hpp"

namespace tabletop::studies::height_maps {
namespace {

using harness::Clock;
using harness::seconds_since;
using harness::TrialOutput;

// One method's map at one step, scored against the truth.
struct Score {
  std::string status = "ok";
  double smse_all = NAN, msll_all = NAN, smse_unseen = NAN, msll_unseen = NAN, coverage = NAN;
  double seconds = 0;
};

// Every method's prediction of the whole map at one step, and the confidence subset's GP that
// the planner's variance comes from (kept alive while the field refers to it).
struct Round {
  std::vector<Score> scores;
  std::unique_ptr<SubsetFit> confidence, uniform;
  Eigen::VectorXd confidence_variance;  // sod_confidence's latent variance, when it ran
};

// What stays fixed over a trial: the truth, the cells the camera left unknown, every cell; the
// methods each round predicts with, and (`tabletop score`) the outside method's folder of a step.
struct Frame {
  const Options& o;
  std::uint64_t seed;
  std::size_t scene;
  int resolution;
  std::vector<double> truth;
  std::vector<std::uint8_t> unseen;  // unknown after the camera (and recognition)
  std::vector<std::size_t> all;
  Eigen::MatrixXd x_all;
  std::vector<std::string> methods;  // built-in
  std::function<std::filesystem::path(int step)> outside;
  bool keep_maps = false;  // keep the map of every checkpoint (`tabletop export`)
};

Score score(const Frame& f, const FusedMap& m, const std::vector<std::size_t>& observed,
            const MethodOutcome& mo) {
  Score s;
  s.status = mo.status;
  s.seconds = mo.seconds;
  const std::vector<double>& mean = mo.prediction.mean;
  if (mo.prediction.status != "ok" || mean.size() != f.truth.size()) return s;
  std::size_t finite = 0;
  for (double v : mean) finite += std::isfinite(v);
  s.coverage = static_cast<double>(finite) / static_cast<double>(mean.size());
  s.smse_all = smse(f.truth, mean);
  s.smse_unseen = smse(f.truth, mean, f.unseen);
  std::vector<double> y;
  for (auto c : observed) y.push_back(m.mean[c]);
  const MeanVariance train = mean_and_variance(y);
  if (mo.noisy_variance.size() == mean.size() && train.variance > 0) {
    s.msll_all = msll(f.truth, mean, mo.noisy_variance, train.mean, train.variance);
    s.msll_unseen = msll(f.truth, mean, mo.noisy_variance, train.mean, train.variance, f.unseen);
  }
  return s;
}

// What every method of a round at `step` predicts from: the known cells, their centres and
// fused heights, and the two training subsets (drawn per scene, resolution and step).
struct RoundInputs {
  std::vector<std::size_t> observed;
  Eigen::MatrixXd x_obs;
  Eigen::VectorXd y_obs;
  std::unique_ptr<SubsetFit> confidence, uniform;
};

RoundInputs round_inputs(const Frame& f, const FusedMap& m, int step) {
  RoundInputs in;
  in.observed = known_cells(m);
  in.x_obs = cell_centres(m, in.observed);
  in.y_obs.resize(static_cast<Eigen::Index>(in.observed.size()));
  for (std::size_t k = 0; k < in.observed.size(); ++k)
    in.y_obs(static_cast<Eigen::Index>(k)) = m.mean[in.observed[k]];
  const std::uint64_t at =
      (static_cast<std::uint64_t>(f.resolution) << 32) | static_cast<std::uint64_t>(step);
  Rng rng_c = Rng::derive(f.seed, "height-maps/explore-confidence", f.scene, at);
  Rng rng_u = Rng::derive(f.seed, "height-maps/explore-uniform", f.scene, at);
  in.confidence =
      std::make_unique<SubsetFit>(f.o, m, draw_subset(f.o, m, in.observed, true, rng_c));
  in.uniform = std::make_unique<SubsetFit>(f.o, m, draw_subset(f.o, m, in.observed, false, rng_u));
  return in;
}

Round predict_round(const Frame& f, const FusedMap& m, int step) {
  RoundInputs in = round_inputs(f, m, step);
  Problem problem{f.o,   m,       in.observed,    in.x_obs,   in.y_obs,
                  f.all, f.x_all, *in.confidence, *in.uniform};
  Round r;
  for (const auto& method : f.methods) {
    const MethodOutcome mo = run_method(method, problem);
    r.scores.push_back(score(f, m, in.observed, mo));
    if (method == "sod_confidence" && mo.prediction.status == "ok")
      r.confidence_variance = Eigen::Map<const Eigen::VectorXd>(
          mo.prediction.variance.data(), static_cast<Eigen::Index>(mo.prediction.variance.size()));
  }
  if (f.outside)
    r.scores.push_back(score(f, m, in.observed, outside_outcome(f.outside(step), m.known.size())));
  in.confidence->gp();  // fitted now, on this map, if no method asked for it
  r.confidence = std::move(in.confidence);
  r.uniform = std::move(in.uniform);
  return r;
}

// A built-in method's prediction of every cell of checkpoint map `m` at `step`, as the round
// makes it (the same subset draws).
MethodOutcome method_at(const Frame& f, const FusedMap& m, int step, const std::string& method) {
  RoundInputs in = round_inputs(f, m, step);
  Problem problem{f.o,   m,       in.observed,    in.x_obs,   in.y_obs,
                  f.all, f.x_all, *in.confidence, *in.uniform};
  return run_method(method, problem);
}

// The arm starts at the table's cell nearest the stereo head (beside the table).
std::size_t start_cell(const Options& o, int resolution) {
  synth::Scene3DParams sp;
  sp.table_size_x_m = sp.table_size_y_m = o.scene.table_size_m;
  const Eigen::Vector3d head = synth::default_head_position(sp);
  const double cell = o.scene.table_size_m / resolution;
  const auto index = [&](double x) {
    return static_cast<std::size_t>(std::clamp(static_cast<int>(x / cell), 0, resolution - 1));
  };
  return index(head.y()) * static_cast<std::size_t>(resolution) + index(head.x());
}

// The map's uncertainty the planner samples and scores by: a measured cell's fused variance
// (stereo, recognition, touch), and the GP's predictive variance where nothing was measured.
std::vector<double> planning_variance(const FusedMap& m, const explore::VarianceField& field) {
  std::vector<double> v(m.known.size());
  for (std::size_t c = 0; c < v.size(); ++c)
    v[c] = m.known[c] ? m.variance[c] : field.variance()(static_cast<Eigen::Index>(c));
  return v;
}

struct Checkpoint {
  int step = 0, path_length = 0, plans = 0;
  std::size_t known = 0;
  std::vector<Score> scores;
};

struct Outcome {
  std::vector<Checkpoint> checkpoints;
  std::string stop = "budget";
  std::size_t seen = 0;
  double plan_s = 0, field_s = 0;
  std::vector<FusedMap> maps;  // the map at each checkpoint (Frame::keep_maps)
};

Outcome explore_heights(Frame& f, FusedMap m) {
  const ExplorationOptions& e = f.o.exploration;
  Outcome out;
  out.seen = known_cells(m).size();
  explore::CoverageGrid grid;  // the finger lifts over objects: every cell is reachable
  grid.cols = m.cols, grid.rows = m.rows;
  grid.traversable.assign(m.known.size(), 1);
  grid.unknown.assign(m.known.size(), 0);
  explore::RoadmapParams rp = e.roadmap;
  rp.utility = explore::Utility::kDiscounted;
  const double r3 = e.haptic_std_m * e.haptic_std_m;
  Rng plan_rng = Rng::derive(f.seed, "height-maps/explore-plan", f.scene,
                             static_cast<std::uint64_t>(f.resolution));
  Rng touch_rng =
      Rng::derive(f.seed, "height-maps/haptic", f.scene, static_cast<std::uint64_t>(f.resolution));
  std::size_t arm = start_cell(f.o, f.resolution);
  Checkpoint now;
  for (;;) {
    Round round = predict_round(f, m, now.step);
    if (f.keep_maps) out.maps.push_back(m);
    now.known = known_cells(m).size();
    now.scores = round.scores;
    out.checkpoints.push_back(now);
    if (now.step >= e.budget || out.stop != "budget") break;
    const gp::GpRegressor* g = round.confidence->gp();
    if (!g) {
      out.stop = "no_data";
      break;
    }
    auto t0 = Clock::now();
    explore::VarianceField field(g->kernel(), round.confidence->inducing(), g->posterior(), f.x_all,
                                 round.confidence_variance);
    out.field_s += seconds_since(t0);
    std::vector<std::size_t> path;
    std::size_t next = 0;
    for (int k = 0; k < e.every; ++k) {
      if (next == path.size()) {
        t0 = Clock::now();
        const explore::RoadmapPlan plan =
            explore::plan_roadmap(grid, planning_variance(m, field), arm, rp, plan_rng);
        out.plan_s += seconds_since(t0);
        ++now.plans;
        path = plan.path, next = 0;
        if (path.empty()) {
          out.stop = "no_reachable_goal";
          break;
        }
      }
      arm = path[next++];
      ++now.path_length, ++now.step;
      fuse_measurement(m, arm, touch_rng.normal(f.truth[arm], e.haptic_std_m), r3);
      t0 = Clock::now();
      field.add(static_cast<Eigen::Index>(arm), r3);
      out.field_s += seconds_since(t0);
    }
  }
  return out;
}

class ExplorationPlan final : public harness::GridPlan {
 public:
  ExplorationPlan(const Options& o, const harness::RunEnv& env)
      : GridPlan(TrialGrid()
                     .add_count("scene", static_cast<std::size_t>(o.scenes))
                     .add("resolution", o.resolutions)
                     .add("recognition", o.fusion.recognition),
                 {.inner_keys = {"method"},
                  .results = {"n_cells", "n_seen", "n_known_final", "steps", "stop", "path_length",
                              "plans", "smse_all_camera", "smse_all_final", "msll_all_camera",
                              "msll_all_final", "smse_unseen_camera", "smse_unseen_final",
                              "msll_unseen_camera", "msll_unseen_final"},
                  .curves = {"method", "step", "smse_all", "msll_all", "smse_unseen", "msll_unseen",
                             "coverage", "n_known", "path_length", "plans"},
                  .timings = {"stage", "seconds"}}),
        o_(o),
        seed_(env.seed),
        external_(env.external) {
    harness::refuse_builtin_name(external_, predictors().names(), "a method of height-maps");
  }

  // As a prediction trial's (every method re-predicts every cell).
  std::optional<harness::MemoryEstimate> memory_estimate() const override {
    return synthetic_trial_memory(o_);
  }

  TrialOutput run_trial(std::size_t i) const override {
    const auto t0 = Clock::now();
    std::vector<std::string> names = o_.gp.methods;
    if (external_) names.push_back(external_->name);  // scored from its files
    const auto [f, ex] = explore(i, o_.gp.methods, false, external_.has_value());
    TrialOutput out;
    for (std::size_t k = 0; k < names.size(); ++k) {
      out.rows.push_back(result_row(f, ex, k, names[k]).cells());
      out.row_status.push_back(row_status(method_outcome(ex, k)));
    }
    std::vector<double> predict_s(names.size(), 0.0);
    for (const auto& cp : ex.checkpoints)
      for (std::size_t k = 0; k < cp.scores.size(); ++k) {
        const Score& sc = cp.scores[k];
        predict_s[k] += sc.seconds;
        Row c = curve_row();
        c["method"] = names[k];
        c["step"] = static_cast<std::int64_t>(cp.step);
        c["smse_all"] = number_cell(sc.smse_all);
        c["msll_all"] = number_cell(sc.msll_all);
        c["smse_unseen"] = number_cell(sc.smse_unseen);
        c["msll_unseen"] = number_cell(sc.msll_unseen);
        c["coverage"] = number_cell(sc.coverage);
        c["n_known"] = static_cast<std::int64_t>(cp.known);
        c["path_length"] = static_cast<std::int64_t>(cp.path_length);
        c["plans"] = static_cast<std::int64_t>(cp.plans);
        out.curves.push_back(c.cells());
      }
    std::vector<std::pair<std::string, double>> stages;
    for (std::size_t k = 0; k < o_.gp.methods.size(); ++k)  // an outside method's time is its own
      stages.emplace_back("predict " + o_.gp.methods[k], predict_s[k]);
    stages.emplace_back("variance field", ex.field_s);
    stages.emplace_back("plan", ex.plan_s);
    stages.emplace_back("total", seconds_since(t0));
    for (const auto& [stage, seconds] : stages) {
      Row t = timing_row();
      t["stage"] = stage;
      t["seconds"] = seconds;
      out.timing_rows.push_back(t.cells());
    }
    return out;
  }

  // ---- outside methods: a unit is a trial's checkpoint (step=0, every, ...): the fused map as
  // the exploration left it there; every method predicts from the same. The exploration's path
  // depends on the confidence-subset GP only, so it is the same whatever else is predicted.
  std::vector<harness::ExportUnit> export_units() const override {
    std::vector<harness::ExportUnit> units;
    for (std::size_t u = 0; u < num_trials() * checkpoints(); ++u)
      units.push_back({harness::unit_id(unit_key(u)), unit_key(u)});
    return units;
  }
  harness::UnitFiles export_files(std::size_t u) const override {
    const Explored& e = explored(u / checkpoints());
    const std::size_t k = u % checkpoints();
    if (k >= e.ex.maps.size())
      return {{"status.json",
               "{\"status\": \"the exploration stopped before this step (" + e.ex.stop + ")\"}\n"}};
    return map_files(e.ex.maps[k]);
  }
  harness::UnitFiles method_predictions(std::size_t u, const std::string& method) const override {
    harness::require_method(method, predictors().names(), "a method of height-maps");
    const Explored& e = explored(u / checkpoints());
    const std::size_t k = u % checkpoints();
    if (k >= e.ex.maps.size()) return {};  // the exploration stopped before this step
    return every_cell_prediction_files(method_at(e.f, e.ex.maps[k], step_of(k), method),
                                       e.f.truth.size(), method, harness::unit_id(unit_key(u)));
  }
  std::vector<std::string> check_predictions(std::size_t u,
                                             const std::filesystem::path& dir) const override {
    const auto [s, r, g] = grid().split<3>(u / checkpoints());
    const auto side = static_cast<std::size_t>(o_.resolutions[r]);
    (void)read_prediction(dir, side * side);
    return {"prediction.csv"};
  }

 private:
  // A trial's frame and exploration: every method of `methods` predicting at each checkpoint,
  // and the outside method's files when `outside`.
  std::pair<Frame, Outcome> explore(std::size_t i, std::vector<std::string> methods, bool keep_maps,
                                    bool outside) const {
    const auto [s, r, g] = grid().split<3>(i);
    const int res = static_cast<int>(o_.resolutions[r]);
    FusedMap m = sense_and_fuse(o_, seed_, s, res, o_.fusion.recognition[g] == "with");
    Frame f{o_, seed_, s, res, m.truth, {}, {}, {}, std::move(methods), {}, keep_maps};
    for (std::size_t c = 0; c < m.known.size(); ++c)
      f.unseen.push_back(!m.known[c]), f.all.push_back(c);
    f.x_all = cell_centres(m, f.all);
    if (outside)
      f.outside = [this, i](int step) {
        return external_->predictions /
               harness::unit_id(unit_key(i * checkpoints() + step_index(step)));
      };
    Outcome ex = explore_heights(f, std::move(m));
    return {std::move(f), std::move(ex)};
  }

  // The checkpoints of a trial: steps 0, every, ..., the first multiple of `every` at or past
  // the budget (fewer when the exploration stops early).
  std::size_t checkpoints() const {
    const int every = o_.exploration.every;
    return static_cast<std::size_t>((o_.exploration.budget + every - 1) / every) + 1;
  }
  int step_of(std::size_t k) const { return static_cast<int>(k) * o_.exploration.every; }
  std::size_t step_index(int step) const {
    return static_cast<std::size_t>(step / o_.exploration.every);
  }
  std::vector<std::pair<std::string, Cell>> unit_key(std::size_t u) const {
    auto key = trial_unit_key(u / checkpoints());
    key.emplace_back("step", static_cast<std::int64_t>(step_of(u % checkpoints())));
    return key;
  }

  // `tabletop export` walks the units in order: each trial's path is explored once, predicting
  // only what the planner needs (the confidence-subset GP's variance), and its maps kept.
  struct Explored {
    std::size_t trial = SIZE_MAX;
    Frame f;
    Outcome ex;
  };
  const Explored& explored(std::size_t i) const {
    const std::lock_guard<std::mutex> lock(cache_mutex_);
    if (!cache_ || cache_->trial != i) {
      std::vector<std::string> planner;
      for (const auto& m : o_.gp.methods)
        if (m == "sod_confidence") planner.push_back(m);
      auto [f, ex] = explore(i, planner, true, false);
      cache_ = std::make_unique<Explored>(Explored{i, std::move(f), std::move(ex)});
    }
    return *cache_;
  }

  // Method k's outcome over the exploration: its first checkpoint that was not ok, else ok.
  static std::string method_outcome(const Outcome& ex, std::size_t k) {
    for (const auto& cp : ex.checkpoints)
      if (cp.scores[k].status != "ok") return cp.scores[k].status;
    return "ok";
  }

  Row result_row(const Frame& f, const Outcome& ex, std::size_t k, const std::string& name) const {
    const Checkpoint& first = ex.checkpoints.front();
    const Checkpoint& last = ex.checkpoints.back();
    Row row = this->row();
    row["method"] = name;
    row["n_cells"] = static_cast<std::int64_t>(f.truth.size());
    row["n_seen"] = static_cast<std::int64_t>(ex.seen);
    row["n_known_final"] = static_cast<std::int64_t>(last.known);
    row["steps"] = static_cast<std::int64_t>(last.step);
    row["stop"] = ex.stop;
    row["path_length"] = static_cast<std::int64_t>(last.path_length);
    row["plans"] = static_cast<std::int64_t>(last.plans);
    row["smse_all_camera"] = number_cell(first.scores[k].smse_all);
    row["smse_all_final"] = number_cell(last.scores[k].smse_all);
    row["msll_all_camera"] = number_cell(first.scores[k].msll_all);
    row["msll_all_final"] = number_cell(last.scores[k].msll_all);
    row["smse_unseen_camera"] = number_cell(first.scores[k].smse_unseen);
    row["smse_unseen_final"] = number_cell(last.scores[k].smse_unseen);
    row["msll_unseen_camera"] = number_cell(first.scores[k].msll_unseen);
    row["msll_unseen_final"] = number_cell(last.scores[k].msll_unseen);
    return row;
  }

  Options o_;
  std::uint64_t seed_;
  std::optional<harness::ExternalMethod> external_;
  mutable std::mutex cache_mutex_;
  mutable std::unique_ptr<Explored> cache_;
};

}  // namespace

std::unique_ptr<harness::StudyPlan> make_exploration_plan(const Options& o,
                                                          const harness::RunEnv& env) {
  return std::make_unique<ExplorationPlan>(o, env);
}

}  // namespace tabletop::studies::height_maps
