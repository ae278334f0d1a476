#include "height_maps/aggregate.hpp"
#include "height_maps/labels.hpp"

#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>

#include "tabletop/core/stats.hpp"
#include "tabletop/core/table_ops.hpp"
#include "tabletop/harness/figure_specs.hpp"
#include "tabletop/harness/stage_clock.hpp"

namespace tabletop::studies::height_maps {
namespace {

using Json = nlohmann::ordered_json;
using harness::Aggregation;

Column mean_std(const std::string& name, const std::string& metric) {
  return {name, [metric](const Table& t, const std::vector<std::size_t>& rows) {
            return mean_pm_std(summarize(values(t, metric, rows)), 4);
          }};
}

void add_figures(const Options& o, const Table& t, Aggregation& agg) {
  const auto resolutions = distinct_values(t, "resolution");
  const auto recogs = distinct_values(t, "recognition");
  for (const auto& [name, metric, label] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"smse_all", "smse_pred_truth_all", "SMSE, prediction vs truth, all cells"},
           {"smse_observed", "smse_pred_truth_observed",
            "SMSE, prediction vs truth, observed cells"},
           {"smse_pred_obs", "smse_pred_obs", "SMSE, prediction vs observation, observed cells"},
           {"msll_all", "msll_all", "MSLL, all cells"}}) {
    for (const auto& res : resolutions) {
      Json f{{"kind", "box"},
             {"table", "trials.csv"},
             {"value", metric},
             {"group", "method"},
             {"hue", "recognition"},
             {"filter", {{"resolution", res}}},
             {"title", label + ", " + res + " x " + res},
             {"ylabel", harness::label(labels(), metric)}};
      agg.labels[name + "_" + res] = label + ", " + res + " x " + res;
      agg.figures.push_back({name + "_" + res,
                             "Per-scene " + label + " per method at " + res + " x " + res +
                                 " (boxes with and without recognition).",
                             f.dump()});
    }
  }
  if (resolutions.empty()) return;
  Json ex{{"kind", "height_example"},
          {"table", "example/example_map.csv"},
          {"title", "Scene " + std::to_string(o.example_scene) + ", " + resolutions.front() +
                        " x " + resolutions.front() + ", recognition " +
                        (recogs.empty() ? std::string("?") : recogs.back())}};
  agg.figures.push_back({"example",
                         "Ground truth, the fused height map, its variance (unknown cells "
                         "blank), and each predictor's map.",
                         ex.dump()});
}

Aggregation synthetic(const Options& o, const harness::TrialTables& tt) {
  const Table& t = tt.trials;
  Aggregation agg;
  agg.headline = "method_table";
  for (const auto& res : distinct_values(t, "resolution"))
    for (const auto& rec : distinct_values(t, "recognition"))
      for (const auto& [name, what] :
           {std::pair<std::string, std::string>{"smse_all", "SMSE"}, {"msll_all", "MSLL"}})
        agg.labels[name + "_" + res + "_" + rec] =
            what + ", " + res + " x " + res + ", " + rec + " recognition";
  agg.tables.push_back(
      {"summary",
       "Every metric per resolution, recognition and method across scenes (mean, sample std, 95% "
       "interval, median). SMSE is the mean squared error over the variance of the "
       "targets (thesis eq. 4.39); MSLL the mean standardised log loss (R&W eq. 2.34, against a "
       "Gaussian of the observed heights' mean and variance); coverage the fraction of cells "
       "predicted",
       summarise_long(t, {"resolution", "recognition", "method"},
                      {"smse_pred_truth_all", "smse_pred_truth_observed", "smse_pred_obs",
                       "smse_obs_truth", "msll_all", "msll_observed", "coverage"})});
  agg.tables.push_back(
      {"method_table",
       "Prediction of every cell against the ground truth: mean ± std across "
       "scenes of SMSE and MSLL per method, resolution and recognition (lower "
       "is better)",
       pivot(t, {"method"}, {"resolution", "recognition"},
             {mean_std("smse_all", "smse_pred_truth_all"), mean_std("msll_all", "msll_all")})});
  agg.tables.push_back({"timing",
                        "Wall time per prediction of the whole map (including the method's fit) "
                        "[s], one BLAS thread",
                        summarise(tt.timings, {"resolution", "recognition", "method"},
                                  {stat("n", "predict_s", Stat::kN),
                                   stat("predict_s_mean", "predict_s", Stat::kMean),
                                   stat("predict_s_median", "predict_s", Stat::kMedian)},
                                  Where::all(), {.keep_empty = true}),
                        false});
  add_figures(o, t, agg);
  agg.notes_markdown =
      "Synthetic table tops with boxes and cylinders seen by a stereo head from beside the "
      "table; heights from OctoMap voxel votes fused per cell by Kalman filters, with and "
      "without the recognition virtual sensor (each fixated object's pose by RANSAC with its "
      "known shape, its footprint's cells at its known height). `smse_obs_truth` is the noise "
      "floor of the observations; `smse_pred_obs` and `smse_pred_truth_observed` are on the "
      "observed cells, `smse_pred_truth_all` and `msll_all` on every cell.";
  return agg;
}

Aggregation recorded(const Options& o, const harness::TrialTables& tt) {
  Aggregation agg;
  agg.tables.push_back(
      {"summary",
       "Recorded scenes: SMSE, MSLL and coverage of each method's prediction against the fused "
       "observation on the observed cells in a virtual camera's shadows (`_shadow`, the "
       "headline) and on random held-out observed cells (`_heldout`, k-fold: interpolation)",
       summarise_long(tt.trials, {"method"},
                      {"smse_shadow", "msll_shadow", "coverage_shadow", "smse_heldout",
                       "msll_heldout", "coverage_heldout"})});
  for (const auto& [tag, what] : std::vector<std::pair<std::string, std::string>>{
           {"shadow", "observed cells in a virtual camera's shadows"},
           {"heldout", "random held-out observed cells (k-fold)"}}) {
    Json f{{"kind", "box"},
           {"table", "trials.csv"},
           {"value", "smse_" + tag},
           {"group", "method"},
           {"title", "SMSE on " + what + " (recorded scenes)"},
           {"ylabel", "SMSE"}};
    agg.figures.push_back({"smse_" + tag, "Per-scene SMSE on " + what + " per method.", f.dump()});
  }
  std::ostringstream n;
  n << "Recorded clouds: the table plane by RANSAC, the cloud in the table frame inserted into "
       "an OctoMap from the sensor origin, voxel votes and Kalman fusion as for stereo. There is "
       "no ground truth for a real scene. The headline (`_shadow`) is occlusion-shaped: "
    << o.recorded.shadow.azimuths_deg.size()
    << " virtual cameras on the far side of the table (the real sensor mirrored through the "
       "map's centre, turned by `recorded.shadow.azimuths_deg`), each hiding the observed cells "
       "in its shadows behind the real objects (cells at least "
    << o.recorded.shadow.min_blocker_height_m
    << " m high hide), predicted from the other observed cells and scored against their fused "
       "observation, pooled over the views. `_heldout` is random "
    << o.recorded.folds
    << "-fold over the observed cells: every held-out cell has observed neighbours, so it "
       "scores interpolation, not prediction behind occluders.";
  agg.notes_markdown = n.str();
  return agg;
}

// Mode exploration: every method's map over the haptic measurements.
Aggregation exploration(const Options& o, const harness::TrialTables& tt) {
  Aggregation agg;
  agg.headline = "method_table";
  const std::vector<std::string> metrics{"smse_all", "msll_all", "smse_unseen", "msll_unseen"};
  agg.tables.push_back(
      {"over_steps",
       "Every method's map after each round of haptic measurements, per resolution, recognition "
       "and step: SMSE and MSLL against the truth on every cell and on the cells the camera left "
       "unknown (unseen), mean, std and 95% interval across scenes",
       summarise_long(tt.curves, {"resolution", "recognition", "method", "step"}, metrics)});
  agg.tables.push_back(
      {"method_table",
       "Every cell against the truth from the camera's map (step 0) and after the last "
       "measurement: mean ± std across scenes of SMSE and MSLL per method, resolution and "
       "recognition (lower is better)",
       pivot(tt.trials, {"method"}, {"resolution", "recognition"},
             {mean_std("smse_camera", "smse_all_camera"), mean_std("smse_final", "smse_all_final"),
              mean_std("msll_camera", "msll_all_camera"),
              mean_std("msll_final", "msll_all_final")})});
  agg.tables.push_back(
      {"exploration",
       "The exploration per resolution and recognition (one method's rows: the measurements "
       "are the same for every method): cells known after the camera and at the end, steps, "
       "plans, trials stopped early",
       summarise(
           tt.trials, {"resolution", "recognition"},
           {count("trials"), stat("n_seen_mean", "n_seen", Stat::kMean),
            stat("n_known_final_mean", "n_known_final", Stat::kMean),
            stat("steps_mean", "steps", Stat::kMean), stat("plans_mean", "plans", Stat::kMean),
            count("stopped_early",
                  {.test = [](const Table& t,
                              std::size_t r) { return t.text(r, "stop") != "budget"; }})},
           {.equal = {{"method", o.gp.methods.front()}}})});
  agg.tables.push_back({"timing",
                        "Wall time per trial and stage [s]: each method's predictions summed over "
                        "the rounds, the planner's variance field, the planning, the trial",
                        harness::stage_timing_table(tt.timings), false});
  for (const auto& [name, metric, label] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"smse_over_steps", "smse_all", "SMSE, every cell"},
           {"msll_over_steps", "msll_all", "MSLL, every cell"},
           {"smse_unseen_over_steps", "smse_unseen", "SMSE, cells unseen by the camera"}}) {
    const std::string f = harness::curves_figure({.table = "tables/over_steps.csv",
                                                  .series = "method",
                                                  .facet = "recognition",
                                                  .metric = metric,
                                                  .title = label + " over the haptic measurements",
                                                  .xlabel = "haptic measurements",
                                                  .ylabel = metric});
    agg.figures.push_back({name,
                           label + " of every method's map over the haptic measurements (mean "
                                   "and 95% interval across scenes), without and with recognition.",
                           f});
  }
  agg.notes_markdown =
      "Height maps over exploration time: the synthetic table top's fused map (stereo, with or "
      "without recognition), then " +
      std::to_string(o.exploration.budget) + " haptic height measurements (simulated, std " +
      format_value(o.exploration.haptic_std_m) +
      " m): the finger moves one cell per step along the roadmap's path to the goal of best "
      "discounted utility U3 (study 2's planner, `explore/`), measures the height of each cell "
      "it reaches (Kalman-fused like every other measurement) and plans again at the goal; the "
      "planner's variance is the confidence-subset GP's, conditioned exactly on each "
      "measurement. Every " +
      std::to_string(o.exploration.every) +
      " measurements every method predicts the whole map again (new training subsets, "
      "hyperparameters learned again). Unseen cells: unknown after the camera (and recognition).";
  return agg;
}

}  // namespace

Aggregation aggregate(const Options& o, const harness::TrialTables& tt) {
  if (o.source == Source::kRecorded) return recorded(o, tt);
  return o.mode == Mode::kExploration ? exploration(o, tt) : synthetic(o, tt);
}

}  // namespace tabletop::studies::height_maps
