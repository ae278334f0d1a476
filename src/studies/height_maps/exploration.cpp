#include "height_maps/exploration.hpp"

#include <algorithm>
#include <cmath>

#include "height_maps/fused_map.hpp"
#include "height_maps/methods.hpp"
#include "height_maps/plan.hpp"
#include "tabletop/core/regression_metrics.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/explore/coverage.hpp"
#include "tabletop/explore/roadmap.hpp"
#include "tabletop/explore/variance_field.hpp"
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

// What stays fixed over a trial: the truth, the cells the camera left unknown, every cell.
struct Frame {
  const Options& o;
  std::uint64_t seed;
  std::size_t scene;
  int resolution;
  std::vector<double> truth;
  std::vector<std::uint8_t> unseen;  // unknown after the camera (and recognition)
  std::vector<std::size_t> all;
  Eigen::MatrixXd x_all;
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

Round predict_round(const Frame& f, const FusedMap& m, int step) {
  const Options& o = f.o;
  const std::vector<std::size_t> observed = known_cells(m);
  const Eigen::MatrixXd x_obs = cell_centres(m, observed);
  Eigen::VectorXd y_obs(static_cast<Eigen::Index>(observed.size()));
  for (std::size_t k = 0; k < observed.size(); ++k)
    y_obs(static_cast<Eigen::Index>(k)) = m.mean[observed[k]];
  const std::uint64_t at =
      (static_cast<std::uint64_t>(f.resolution) << 32) | static_cast<std::uint64_t>(step);
  Rng rng_c = Rng::derive(f.seed, "height-maps/explore-confidence", f.scene, at);
  Rng rng_u = Rng::derive(f.seed, "height-maps/explore-uniform", f.scene, at);
  Round r;
  r.confidence = std::make_unique<SubsetFit>(o, m, draw_subset(o, m, observed, true, rng_c));
  r.uniform = std::make_unique<SubsetFit>(o, m, draw_subset(o, m, observed, false, rng_u));
  Problem problem{o, m, observed, x_obs, y_obs, f.all, f.x_all, *r.confidence, *r.uniform};
  for (const auto& method : o.gp.methods) {
    const MethodOutcome mo = run_method(method, problem);
    r.scores.push_back(score(f, m, observed, mo));
    if (method == "sod_confidence" && mo.prediction.status == "ok")
      r.confidence_variance = Eigen::Map<const Eigen::VectorXd>(
          mo.prediction.variance.data(), static_cast<Eigen::Index>(mo.prediction.variance.size()));
  }
  r.confidence->gp();  // fitted now, on this map, if no method asked for it
  return r;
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
        seed_(env.seed) {}

  // As a prediction trial's (every method re-predicts every cell).
  std::optional<harness::MemoryEstimate> memory_estimate() const override {
    return synthetic_trial_memory(o_);
  }

  TrialOutput run_trial(std::size_t i) const override {
    const auto t0 = Clock::now();
    const auto [s, r, g] = grid().split<3>(i);
    const int res = static_cast<int>(o_.resolutions[r]);
    FusedMap m = sense_and_fuse(o_, seed_, s, res, o_.fusion.recognition[g] == "with");
    Frame f{o_, seed_, s, res, m.truth, {}, {}, {}};
    for (std::size_t c = 0; c < m.known.size(); ++c)
      f.unseen.push_back(!m.known[c]), f.all.push_back(c);
    f.x_all = cell_centres(m, f.all);
    const Outcome ex = explore_heights(f, std::move(m));
    TrialOutput out;
    for (std::size_t k = 0; k < o_.gp.methods.size(); ++k) {
      out.rows.push_back(result_row(f, ex, k).cells());
      out.row_status.push_back(row_status(method_outcome(ex, k)));
    }
    std::vector<double> predict_s(o_.gp.methods.size(), 0.0);
    for (const auto& cp : ex.checkpoints)
      for (std::size_t k = 0; k < cp.scores.size(); ++k) {
        const Score& sc = cp.scores[k];
        predict_s[k] += sc.seconds;
        Row c = curve_row();
        c["method"] = o_.gp.methods[k];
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
    for (std::size_t k = 0; k < predict_s.size(); ++k)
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

 private:
  // Method k's outcome over the exploration: its first checkpoint that was not ok, else ok.
  static std::string method_outcome(const Outcome& ex, std::size_t k) {
    for (const auto& cp : ex.checkpoints)
      if (cp.scores[k].status != "ok") return cp.scores[k].status;
    return "ok";
  }

  Row result_row(const Frame& f, const Outcome& ex, std::size_t k) const {
    const Checkpoint& first = ex.checkpoints.front();
    const Checkpoint& last = ex.checkpoints.back();
    Row row = this->row();
    row["method"] = o_.gp.methods[k];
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
};

}  // namespace

std::unique_ptr<harness::StudyPlan> make_exploration_plan(const Options& o,
                                                          const harness::RunEnv& env) {
  return std::make_unique<ExplorationPlan>(o, env);
}

}  // namespace tabletop::studies::height_maps
