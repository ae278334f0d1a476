#include "haptic_exploration/episode.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "haptic_exploration/agent.hpp"
#include "tabletop/core/error.hpp"
#include "tabletop/core/stats.hpp"
#include "tabletop/explore/haptic_sensor.hpp"
#include "tabletop/explore/incremental_gpc.hpp"
#include "tabletop/gp/classifier.hpp"

namespace tabletop::studies::haptic_exploration {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// The scene model: the occupancy grid (camera and touch evidence), and on it, for the GP model,
// the GP map of the camera's training cells and every measured cell. Planning reads the grid's
// evidence (what is known occupied, what is still unknown) and the model's variance.
class MapModel {
 public:
  MapModel(const EpisodeSetup& s, Episode& ep) : og_(s.scene.camera) {
    const int cols = og_.cols;
    cells_.resize(static_cast<Eigen::Index>(og_.size()), 2);
    for (std::size_t c = 0; c < og_.size(); ++c)
      cells_.row(static_cast<Eigen::Index>(c)) << static_cast<double>(c % cols),
          static_cast<double>(c / cols);
    if (s.gp_model) fit_gp(s, ep);
  }

  // The touched cell's evidence; the GP model also takes it as a training point.
  void measure(std::size_t cell, const explore::HapticMeasurement& m, double log_odds,
               Episode& ep) {
    og_.log_odds[cell] += log_odds;
    fresh_ = false;
    if (!gp_) return;
    const auto t0 = Clock::now();
    const explore::GpUpdate u = gp_->add(cells_.row(static_cast<Eigen::Index>(cell)),
                                         Eigen::VectorXd::Constant(1, m.contact ? 1.0 : -1.0));
    ep.update_s += since(t0);
    ++ep.gp_updates;
    ep.newton_iterations += u.newton_iterations;
    ep.unconverged_updates += !u.converged;
    ep.not_pd_updates += !u.positive_definite;
    ep.gp_points = static_cast<int>(u.points);
  }

  // p(occ) of every cell, and the variance the roadmap samples by (p (1 - p) of the grid; the
  // GP's latent variance), predicted at most once per measurement.
  const std::vector<double>& probability(Episode& ep) { return refresh(ep), p_; }
  const std::vector<double>& planning_variance(Episode& ep) { return refresh(ep), var_; }
  double latent_variance_sum(Episode& ep) {
    refresh(ep);
    if (!gp_) return NAN;
    double sum = 0;
    for (double v : var_) sum += v;
    return sum;
  }

  explore::CoverageGrid coverage() const {
    explore::CoverageGrid g;
    g.cols = og_.cols, g.rows = og_.rows;
    g.traversable.resize(og_.size());
    g.unknown.resize(og_.size());
    for (std::size_t c = 0; c < og_.size(); ++c) {
      g.traversable[c] = !(og_.observed(c) && og_.probability(c) > 0.5);
      g.unknown[c] = !og_.observed(c);
    }
    return g;
  }

 private:
  // Hyperparameters learned once on the camera's training cells (drawn as study 1 draws them,
  // from this study's own stream), then kept.
  void fit_gp(const EpisodeSetup& s, Episode& ep) {
    const auto t0 = Clock::now();
    std::vector<Eigen::Vector2d> coords;
    std::vector<double> prob;
    for (std::size_t c = 0; c < og_.size(); ++c)
      if (og_.observed(c))
        coords.emplace_back(cells_(static_cast<Eigen::Index>(c), 0),
                            cells_(static_cast<Eigen::Index>(c), 1)),
            prob.push_back(og_.probability(c));
    const GpOptions& o = s.options.gp;
    Rng rng = Rng::derive(s.seed, "haptic-exploration/sample", s.scene_index);
    const grid_scenes::TrainingSet train = grid_scenes::draw_training(
        coords, prob, static_cast<std::size_t>(o.max_occupied_samples),
        static_cast<std::size_t>(o.free_samples), o.sampling == "confidence", rng);
    const gp::Likelihood lik = gp::parse_likelihood(o.likelihood);
    gp::GpClassifier gpc(gp::make_kernel(s.kernel, 2, o.init), lik);
    ep.fit_status = gpc.fit(train.x, train.y, o.fit).status;
    const Eigen::VectorXd theta = gpc.kernel().params();
    ep.log_hyperparameters.assign(theta.data(), theta.data() + theta.size());
    ep.hyperparameter_names = gpc.kernel().param_names();
    gp_ = std::make_unique<explore::IncrementalGpc>(gpc.kernel().clone(), lik);
    gp_->add(train.x, train.y, /*warm=*/false);
    ep.gp_points = static_cast<int>(gp_->size());
    ep.fit_s = since(t0);
  }

  void refresh(Episode& ep) {
    if (fresh_) return;
    const auto t0 = Clock::now();
    p_.resize(og_.size());
    var_.resize(og_.size());
    if (gp_) {
      const gp::LaplacePrediction pr = gp_->predict(cells_);
      for (std::size_t c = 0; c < og_.size(); ++c)
        p_[c] = pr.probability(static_cast<Eigen::Index>(c)),
        var_[c] = pr.variance(static_cast<Eigen::Index>(c));
    } else {
      for (std::size_t c = 0; c < og_.size(); ++c)
        p_[c] = og_.probability(c), var_[c] = p_[c] * (1 - p_[c]);
    }
    ep.predict_s += since(t0);
    fresh_ = true;
  }

  maps::OccupancyGrid og_;
  Eigen::MatrixXd cells_;  // every cell's centre [cells]
  std::unique_ptr<explore::IncrementalGpc> gp_;
  std::vector<double> p_, var_;
  bool fresh_ = false;
};

nlohmann::json stc_json(const explore::StcPlan& p) {
  nlohmann::json edges = nlohmann::json::array();
  for (const auto& [a, b] : p.tree_edges) edges.push_back({a, b});
  return {{"kind", "stc"},
          {"coarse_cols", p.coarse_cols},
          {"coarse_rows", p.coarse_rows},
          {"tree_edges", edges},
          {"entry", p.entry},
          {"path", p.path}};
}

nlohmann::json prm_json(const explore::RoadmapPlan& p) {
  nlohmann::json edges = nlohmann::json::array(), utility = nlohmann::json::array();
  for (const auto& e : p.edges) edges.push_back({e.a, e.b});
  for (double u : p.utility)
    utility.push_back(std::isfinite(u) ? nlohmann::json(u) : nlohmann::json());
  return {{"kind", "prm"},      {"nodes", p.nodes}, {"edges", edges},
          {"utility", utility}, {"route", p.route}, {"path", p.path}};
}

// The strategy's next plan from `arm`: the cells to measure in order (empty: nothing left, and
// why), from the built-in strategy or by asking the outside agent.
AgentPlan next_plan(const EpisodeSetup& s, MapModel& model, std::size_t arm, Rng& rng, Episode& ep,
                    const Checkpoint& now, harness::AgentProcess* agent, nlohmann::json* record) {
  const auto t0 = Clock::now();
  const explore::CoverageGrid g = model.coverage();
  AgentPlan plan;
  if (agent) {
    const PlanState state{
        now.plans, ep.steps, arm, &g, &model.probability(ep), &model.planning_variance(ep)};
    plan = ask_plan(*agent, state);
  } else if (s.strategy->coverage) {
    const explore::StcPlan stc = explore::plan_stc(g, arm);
    plan.path = stc.path;
    plan.stop = "unreachable";
    if (record) *record = stc_json(stc);
  } else {
    const std::vector<double>& variance = model.planning_variance(ep);
    explore::RoadmapParams rp = s.options.roadmap;
    rp.utility = s.strategy->utility;
    const explore::RoadmapPlan prm = explore::plan_roadmap(g, variance, arm, rp, rng);
    plan.path = prm.path;
    plan.stop = "no_reachable_goal";
    if (record) *record = prm_json(prm);
  }
  ep.plan_s += since(t0);
  return plan;
}

}  // namespace

std::uint64_t planner_seed(std::uint64_t seed, std::size_t scene) {
  return Rng::derive(seed, "haptic-exploration/roadmaps", scene).next_u64();
}

std::size_t start_cell(const maps::OccupancyGrid& camera, const Eigen::Vector2d& anchor) {
  // The observed free cell nearest the anchor (ties: the lower index); none: the cell nearest it.
  const auto clamped = [](double x, int n) {
    return static_cast<std::size_t>(std::clamp(static_cast<int>(std::lround(x)), 0, n - 1));
  };
  std::size_t best =
      clamped(anchor.y(), camera.rows) * camera.cols + clamped(anchor.x(), camera.cols);
  double best_d = INFINITY;
  for (std::size_t c = 0; c < camera.size(); ++c) {
    if (!camera.observed(c) || camera.probability(c) >= 0.5) continue;
    const double d = std::hypot(static_cast<double>(c % camera.cols) - anchor.x(),
                                static_cast<double>(c / camera.cols) - anchor.y());
    if (d < best_d) best_d = d, best = c;
  }
  return best;
}

Episode explore_scene(const EpisodeSetup& s) {
  const Options& o = s.options;
  Episode ep;
  MapModel model(s, ep);
  const auto& truth = s.scene.scene.occupied;
  const maps::OccupancyGrid& camera = s.scene.camera;
  std::vector<double> truth_all(truth.begin(), truth.end());
  std::vector<int> labels(truth.begin(), truth.end()), labels_unknown;
  for (std::size_t c = 0; c < truth.size(); ++c)
    if (!camera.observed(c)) labels_unknown.push_back(truth[c]);
  Rng sensor_rng = Rng::derive(s.seed, "haptic-exploration/sensor", s.scene_index);
  const explore::HapticSensor sensor(o.haptic, sensor_rng);
  // The touches' noise and the roadmaps are drawn from the scene's streams, the same for every
  // strategy and scene model: they are compared under common random numbers, an outside agent
  // too (it gets the roadmaps' seed for its own draws).
  Rng touch_rng = Rng::derive(s.seed, "haptic-exploration/touches", s.scene_index);
  const std::uint64_t plan_seed = planner_seed(s.seed, s.scene_index);
  Rng plan_rng(plan_seed);
  const int frame_every =
      o.eval.frames > 0
          ? o.eval.every * std::max(1, (o.budget / o.eval.frames + o.eval.every - 1) / o.eval.every)
          : 0;
  Checkpoint now;
  std::vector<std::size_t> visited, plan, remaining;  // remaining: the plan's cells still ahead
  auto score = [&](int step) {
    const std::vector<double>& p = model.probability(ep);
    std::vector<double> p_unknown;
    for (std::size_t c = 0; c < p.size(); ++c)
      if (!camera.observed(c)) p_unknown.push_back(p[c]);
    now.step = step;
    now.auc_all = auc(p, labels);
    now.auc_unknown = auc(p_unknown, labels_unknown);
    now.variance_sum = 0;
    for (double x : p) now.variance_sum += x * (1 - x);
    now.latent_variance_sum = model.latent_variance_sum(ep);
    ep.checkpoints.push_back(now);
    if (s.example && frame_every > 0 && step % frame_every == 0)
      ep.frames.push_back({step, p, visited, remaining});
  };
  score(0);
  std::size_t arm = start_cell(camera, s.scene.arm_anchor);
  std::optional<harness::AgentProcess> agent;
  if (s.agent) {
    agent.emplace(s.agent->agent, s.agent->agent_timeout_s);
    agent->tell(episode_message({s.trial, s.gp_model ? "gp" : "og", s.kernel, camera.cols,
                                 camera.rows, o.budget, arm, plan_seed}));
  }
  while (ep.steps < o.budget) {
    nlohmann::json first;
    AgentPlan next = next_plan(s, model, arm, plan_rng, ep, now, agent ? &*agent : nullptr,
                               s.example && now.plans == 0 ? &first : nullptr);
    plan = std::move(next.path);
    if (!first.is_null()) ep.first_plan_json = first.dump();
    ++now.plans;
    if (plan.empty()) {
      const explore::CoverageGrid g = model.coverage();
      const bool left = std::find(g.unknown.begin(), g.unknown.end(), 1) != g.unknown.end();
      ep.stop = left ? next.stop : "covered";
      break;
    }
    for (std::size_t k = 0; k < plan.size() && ep.steps < o.budget; ++k) {
      const std::size_t cell = plan[k];
      const bool touching = truth[cell] != 0;
      const explore::HapticMeasurement m = sensor.measure(sensor.read(touching, touch_rng));
      model.measure(cell, m, sensor.log_odds(m), ep);
      visited.push_back(cell);
      ++ep.steps;
      if (m.contact) {
        ++now.contacts, ++now.replans;  // the finger stops at the contact; the plan is redone
        ep.false_alarms += !touching;
      } else {
        arm = cell;
        ++now.path_length;
      }
      if (ep.steps % o.eval.every == 0) {
        remaining.assign(plan.begin() + static_cast<std::ptrdiff_t>(k) + 1, plan.end());
        score(ep.steps);
      }
      if (m.contact) break;
    }
  }
  // Stopped early: the map stays as it is for the rest of the budget.
  for (int step = (ep.steps / o.eval.every + 1) * o.eval.every; step <= o.budget;
       step += o.eval.every)
    score(step);
  if (agent) {
    try {  // a courtesy: an agent that has stopped reading by now has done no wrong
      agent->tell(nlohmann::json{{"type", "end"}, {"steps", ep.steps}}.dump());
    } catch (const DataError&) {
    }
  }
  return ep;
}

}  // namespace tabletop::studies::haptic_exploration
