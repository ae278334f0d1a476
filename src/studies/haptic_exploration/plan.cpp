// Study 2's trials (thesis ch. 4.1.2-4.1.6): every (scene, strategy, scene model) explores study
// 1's scene of the same index from its camera map with the tactile finger for `budget` steps.
#include "haptic_exploration/plan.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "haptic_exploration/agent.hpp"
#include "haptic_exploration/episode.hpp"
#include "haptic_exploration/methods.hpp"
#include "tabletop/harness/external_files.hpp"
#include "tabletop/harness/stage_clock.hpp"
#include "tabletop/harness/typed_study.hpp"

namespace tabletop::studies::haptic_exploration {
namespace {

using harness::TrialOutput;
using Json = nlohmann::json;

// The scene models: the occupancy grid alone, and the GP map with each kernel.
std::vector<std::vector<Cell>> model_keys(const Options& o) {
  std::vector<std::vector<Cell>> keys;
  for (const auto& m : o.models) {
    if (m == "og") keys.push_back({std::string("og"), std::string()});
    if (m == "gp")
      for (const auto& k : o.gp.kernels) keys.push_back({std::string("gp"), k});
  }
  return keys;
}

std::string method_label(const std::string& strategy, const std::string& model,
                         const std::string& kernel) {
  return strategy + "/" + model + (kernel.empty() ? "" : "/" + kernel);
}

// The area under the AUC-over-steps curve (trapezoids over the checkpoints), over [0, last
// step]: the mean AUC during the exploration.
double area(const std::vector<Checkpoint>& cps, double Checkpoint::*metric) {
  double sum = 0;
  for (std::size_t k = 1; k < cps.size(); ++k)
    sum += 0.5 * (cps[k].*metric + cps[k - 1].*metric) * (cps[k].step - cps[k - 1].step);
  return cps.size() > 1 ? sum / (cps.back().step - cps.front().step) : NAN;
}

Json frames_json(const EpisodeSetup& s, const Episode& ep) {
  const auto& camera = s.scene.camera;
  Json truth = Json::array(), unknown = Json::array(), frames = Json::array();
  for (std::size_t c = 0; c < camera.size(); ++c)
    truth.push_back(static_cast<int>(s.scene.scene.occupied[c])),
        unknown.push_back(camera.observed(c) ? 0 : 1);
  for (const auto& f : ep.frames) {
    Json p = Json::array();
    for (double v : f.p) p.push_back(std::round(v * 1000) / 1000);
    frames.push_back({{"step", f.step}, {"p", p}, {"visited", f.visited}, {"plan", f.plan}});
  }
  return {{"cols", camera.cols},
          {"rows", camera.rows},
          {"truth", truth},
          {"camera_unknown", unknown},
          {"frames", frames}};
}

// The strategy column's values: the config's strategies, then an outside agent (`tabletop score
// --agent`), compared with them like one more strategy.
std::vector<std::string> strategy_values(const Options& o, const harness::RunEnv& env) {
  std::vector<std::string> v = o.strategies;
  harness::refuse_builtin_name(env.external, strategy_names(), "a strategy of haptic-exploration");
  if (env.external) v.push_back(env.external->name);
  return v;
}

// The scene dimension: study 1's scene indices, or the recorded files' names.
TrialGrid scene_grid(const Options& o, const std::vector<grid_scenes::RecordedGridScene>& rec) {
  if (o.source == Source::kSynthetic)
    return TrialGrid().add_count("scene", static_cast<std::size_t>(o.scenes));
  std::vector<Cell> names;
  for (const auto& r : rec) names.emplace_back(r.name);
  return TrialGrid().add("scene", std::move(names));
}

class ExplorationPlan final : public harness::GridPlan {
 public:
  ExplorationPlan(const Options& o, const harness::RunEnv& env,
                  std::vector<grid_scenes::RecordedGridScene> recorded)
      : GridPlan(scene_grid(o, recorded)
                     .add("strategy", strategy_values(o, env))
                     .add_compound({"model", "kernel"}, model_keys(o)),
                 {.results = {"method",
                              "n_cells",
                              "n_unknown_camera",
                              "steps",
                              "stop",
                              "path_length",
                              "replans",
                              "contacts",
                              "false_alarms",
                              "plans",
                              "auc_all_camera",
                              "auc_unknown_camera",
                              "auc_all_final",
                              "auc_unknown_final",
                              "variance_final",
                              "auc_area_all",
                              "auc_area_unknown",
                              "gp_points",
                              "newton_per_update",
                              "gp_fit_status",
                              "gp_unconverged_updates",
                              "gp_not_pd_updates",
                              "log_ell",
                              "log_ell1",
                              "log_ell2",
                              "log_sf"},
                  .curves = {"step", "auc_all", "auc_unknown", "variance_sum",
                             "latent_variance_sum", "path_length", "replans", "contacts", "plans"},
                  .timings = {"stage", "seconds"}}),
        o_(o),
        seed_(env.seed),
        external_(env.external),
        recorded_(std::move(recorded)) {}

  bool interactive() const override { return true; }
  void serve_agent(const std::string& method, std::istream& in, std::ostream& out) const override {
    harness::require_method(method, strategy_names(), "a strategy of haptic-exploration");
    serve_builtin(o_.roadmap, strategies().at(method), in, out);
  }

  TrialOutput run_trial(std::size_t i) const override {
    const auto [scene, strategy, model] = grid().split<3>(i);
    const auto key = grid().key(i);
    const bool outside = strategy == o_.strategies.size();  // the agent scored from its answers
    const std::string& strategy_name = outside ? external_->name : o_.strategies[strategy];
    const std::string model_name = std::get<std::string>(key[2]);
    const std::string kernel = std::get<std::string>(key[3]);
    const grid_scenes::GridScene gs =
        recorded_.empty() ? grid_scenes::synthetic_scene(o_.scene, o_.camera, seed_,
                                                         "occupancy-kernels/scene", scene)
                          : recorded_[scene].scene;
    const EpisodeSetup setup{
        o_,
        gs,
        outside ? nullptr : &strategies().at(strategy_name),
        model_name == "gp",
        kernel,
        seed_,
        scene,
        !outside && static_cast<int>(scene) == o_.eval.example_scene,
        outside ? &*external_ : nullptr,
        harness::unit_id({{"scene", key[0]}, {"model", model_name}, {"kernel", kernel}})};
    const auto t0 = harness::Clock::now();
    const Episode ep = explore_scene(setup);
    const double total_s = harness::seconds_since(t0);
    TrialOutput out;
    out.rows.push_back(result_row(method_label(strategy_name, model_name, kernel), gs, ep).cells());
    for (const auto& cp : ep.checkpoints) out.curves.push_back(checkpoint_row(cp).cells());
    for (const auto& [stage, seconds] :
         std::vector<std::pair<std::string, double>>{{"fit", ep.fit_s},
                                                     {"update", ep.update_s},
                                                     {"predict", ep.predict_s},
                                                     {"plan", ep.plan_s},
                                                     {"total", total_s}}) {
      Row t = timing_row();
      t["stage"] = stage;
      t["seconds"] = seconds;
      out.timing_rows.push_back(t.cells());
    }
    if (setup.example) {
      const std::string stem =
          "example/" + strategy_name + "_" + model_name + (kernel.empty() ? "" : "_" + kernel);
      out.artifacts[stem + "_frames.json"] = frames_json(setup, ep).dump() + "\n";
      out.artifacts[stem + "_plan.json"] = ep.first_plan_json + "\n";
    }
    return out;
  }

 private:
  Row result_row(const std::string& method, const grid_scenes::GridScene& gs,
                 const Episode& ep) const {
    const Checkpoint& first = ep.checkpoints.front();
    const Checkpoint& last = ep.checkpoints.back();
    Row r = row();
    r["method"] = method;
    r["n_cells"] = static_cast<std::int64_t>(gs.camera.size());
    std::int64_t unknown = 0;
    for (std::size_t c = 0; c < gs.camera.size(); ++c) unknown += !gs.camera.observed(c);
    r["n_unknown_camera"] = unknown;
    r["steps"] = static_cast<std::int64_t>(ep.steps);
    r["stop"] = ep.stop;
    r["path_length"] = static_cast<std::int64_t>(last.path_length);
    r["replans"] = static_cast<std::int64_t>(last.replans);
    r["contacts"] = static_cast<std::int64_t>(last.contacts);
    r["false_alarms"] = static_cast<std::int64_t>(ep.false_alarms);
    r["plans"] = static_cast<std::int64_t>(last.plans);
    r["auc_all_camera"] = number_cell(first.auc_all);
    r["auc_unknown_camera"] = number_cell(first.auc_unknown);
    r["auc_all_final"] = number_cell(last.auc_all);
    r["auc_unknown_final"] = number_cell(last.auc_unknown);
    r["variance_final"] = number_cell(last.variance_sum);
    r["auc_area_all"] = number_cell(area(ep.checkpoints, &Checkpoint::auc_all));
    r["auc_area_unknown"] = number_cell(area(ep.checkpoints, &Checkpoint::auc_unknown));
    if (ep.gp_updates > 0) {
      r["gp_points"] = static_cast<std::int64_t>(ep.gp_points);
      r["newton_per_update"] =
          number_cell(static_cast<double>(ep.newton_iterations) / ep.gp_updates);
    }
    if (!ep.fit_status.empty()) {
      r["gp_fit_status"] = ep.fit_status;
      r["gp_unconverged_updates"] = static_cast<std::int64_t>(ep.unconverged_updates);
      r["gp_not_pd_updates"] = static_cast<std::int64_t>(ep.not_pd_updates);
    }
    for (std::size_t k = 0; k < ep.hyperparameter_names.size(); ++k)
      r[ep.hyperparameter_names[k]] = number_cell(ep.log_hyperparameters[k]);
    return r;
  }

  Row checkpoint_row(const Checkpoint& cp) const {
    Row c = curve_row();
    c["step"] = static_cast<std::int64_t>(cp.step);
    c["auc_all"] = number_cell(cp.auc_all);
    c["auc_unknown"] = number_cell(cp.auc_unknown);
    c["variance_sum"] = number_cell(cp.variance_sum);
    c["latent_variance_sum"] = number_cell(cp.latent_variance_sum);
    c["path_length"] = static_cast<std::int64_t>(cp.path_length);
    c["replans"] = static_cast<std::int64_t>(cp.replans);
    c["contacts"] = static_cast<std::int64_t>(cp.contacts);
    c["plans"] = static_cast<std::int64_t>(cp.plans);
    return c;
  }

  Options o_;
  std::uint64_t seed_;
  std::optional<harness::ExternalMethod> external_;       // `score --agent`: one more strategy
  std::vector<grid_scenes::RecordedGridScene> recorded_;  // empty: synthetic scenes
};

// The recorded table tops of the folder, each with its camera map and object footprints.
std::vector<grid_scenes::RecordedGridScene> load_recorded(const Options& o, const Params& p,
                                                          const harness::RunEnv& env) {
  std::vector<grid_scenes::RecordedGridScene> scenes;
  if (o.source != Source::kRecorded) return scenes;
  for (const auto& file : recorded::files(o.recorded.folder, env, p))
    scenes.push_back(grid_scenes::load_recorded_grid_scene(
        file, o.recorded.grid, o.recorded.plane_inlier_distance_m, o.recorded.p_point_occupied,
        o.recorded.p_point_free, env.seed));
  if (scenes.empty()) p.fail("recorded.dir", "'" + o.recorded.folder.dir + "' holds no PCD file");
  check_index(p, "eval.example_scene", o.eval.example_scene,
              static_cast<std::int64_t>(scenes.size()), "a scene",
              std::to_string(scenes.size()) + " recorded scenes");
  return scenes;
}

}  // namespace

std::unique_ptr<harness::StudyPlan> make_plan(const Options& o, const Params& p,
                                              const harness::RunEnv& env) {
  return std::make_unique<ExplorationPlan>(o, env, load_recorded(o, p, env));
}

}  // namespace tabletop::studies::haptic_exploration
