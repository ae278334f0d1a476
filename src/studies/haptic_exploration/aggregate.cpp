#include "haptic_exploration/aggregate.hpp"
#include "haptic_exploration/labels.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "tabletop/core/stats.hpp"
#include "tabletop/core/table_ops.hpp"
#include "tabletop/harness/figure_specs.hpp"
#include "tabletop/harness/stage_clock.hpp"

namespace tabletop::studies::haptic_exploration {
namespace {

using harness::Aggregation;
using Json = nlohmann::ordered_json;

// The scene model as one label: "og", "gp SE", "gp SEARD".
std::string panel(const Cell& model, const Cell& kernel) {
  const std::string k = format_cell(kernel);
  return format_cell(model) + (k.empty() ? "" : " " + k);
}

// Per panel, strategy and step: mean, std and interval across scenes of every curve metric
// (`steps` empty: every step).
Table over_steps(const Table& curves, const std::vector<std::string>& metrics,
                 const std::vector<std::int64_t>& steps) {
  Table out(summary_columns({"panel", "strategy", "step", "metric"}));
  for (const auto& g : group_by(curves, {"model", "kernel", "strategy", "step"})) {
    const auto step = static_cast<std::int64_t>(std::stoll(format_cell(g.key[3])));
    if (!steps.empty() && std::find(steps.begin(), steps.end(), step) == steps.end()) continue;
    for (const auto& m : metrics) {
      const Summary s = summarize(values(curves, m, g.rows));
      if (s.n == 0) continue;
      std::vector<Cell> row{panel(g.key[0], g.key[1]), g.key[2], step, m};
      for (auto& c : summary_cells(s)) row.push_back(c);
      out.add_row(std::move(row));
    }
  }
  return out;
}

// PRM-U3 against STC, PRM-U1 and PRM-U2 on the same scenes at each report step: mean
// difference of the AUC, scenes where U3 wins, exact Wilcoxon p, Holm over the three.
Table paired_table(const Table& curves, const std::vector<std::int64_t>& steps) {
  Table out(std::vector<std::string>{"panel", "step", "metric", "baseline", "n_pairs",
                                     "mean_difference", "u3_wins", "wilcoxon_p", "p_holm"});
  const auto models = group_by(curves, {"model", "kernel"});
  std::vector<std::string> bases{"stc", "prm_u1", "prm_u2"};
  for (const auto& g : group_by(curves, {"strategy"})) {  // and an outside agent
    const std::string name = format_cell(g.key[0]);
    const auto& builtin = strategy_names();
    if (std::find(builtin.begin(), builtin.end(), name) == builtin.end()) bases.push_back(name);
  }
  for (const auto& mk : models)
    for (auto step : steps)
      for (const char* metric : {"auc_unknown", "auc_all"}) {
        std::vector<std::vector<Cell>> rows;
        std::vector<double> ps;
        auto at = [&](const char* strategy) {
          return Where{.equal = {{"model", format_cell(mk.key[0])},
                                 {"kernel", format_cell(mk.key[1])},
                                 {"strategy", strategy},
                                 {"step", std::to_string(step)}}};
        };
        for (const std::string& base : bases) {
          std::vector<double> a, b, d;
          paired_values(curves, "scene", at("prm_u3"), metric, at(base.c_str()), metric, a, b);
          if (a.empty()) continue;
          for (std::size_t k = 0; k < a.size(); ++k) d.push_back(a[k] - b[k]);
          const PairedTest w = wilcoxon_signed_rank(a, b);
          rows.push_back({panel(mk.key[0], mk.key[1]), step, std::string(metric), base,
                          static_cast<std::int64_t>(a.size()), number_cell(summarize(d).mean),
                          static_cast<std::int64_t>(w.wins_a), number_cell(w.p_value)});
          ps.push_back(w.p_value);
        }
        const auto adj = holm_adjust(ps);
        for (std::size_t k = 0; k < rows.size(); ++k) {
          rows[k].push_back(number_cell(adj[k]));
          out.add_row(rows[k]);
        }
      }
  return out;
}

Table exploration_table(const Table& t) {
  return summarise(
      t, {"model", "kernel", "strategy"},
      {count("trials"), stat("steps_mean", "steps", Stat::kMean),
       stat("path_length_mean", "path_length", Stat::kMean),
       stat("replans_mean", "replans", Stat::kMean), stat("contacts_mean", "contacts", Stat::kMean),
       stat("false_alarms_mean", "false_alarms", Stat::kMean),
       stat("plans_mean", "plans", Stat::kMean),
       count("stopped_early",
             {.test = [](const Table& t, std::size_t r) { return t.text(r, "stop") != "budget"; }}),
       stat("newton_per_update_mean", "newton_per_update", Stat::kMean)});
}

std::string curves(const std::string& metric, const std::string& title, const std::string& ylabel,
                   std::vector<std::string> strategies = {}) {
  harness::CurvesFigure f{.table = "tables/over_steps.csv",
                          .series = "strategy",
                          .facet = "panel",
                          .metric = metric,
                          .title = title,
                          .xlabel = "measurement steps",
                          .ylabel = ylabel};
  if (!strategies.empty()) f.filter.emplace_back("strategy", std::move(strategies));
  return harness::curves_figure(f);
}

void add_figures(const Options& o, const Table& t, Aggregation& agg) {
  agg.figures.push_back({"auc_unknown_over_steps",
                         "AUC of the map on the cells the camera did not see, over the "
                         "measurement steps, per strategy (mean and 95% interval across scenes); "
                         "one panel per scene model.",
                         curves("auc_unknown", "AUC on the cells unseen by the camera", "AUC")});
  agg.figures.push_back({"auc_all_over_steps",
                         "AUC of the map on every cell over the measurement steps.",
                         curves("auc_all", "AUC on every cell", "AUC")});
  agg.figures.push_back({"stc_vs_prm_u3",
                         "Spanning-tree coverage against the roadmap with the discounted utility.",
                         curves("auc_unknown", "STC against PRM-U3 (cells unseen by the camera)",
                                "AUC", {"stc", "prm_u3"})});
  agg.figures.push_back(
      {"variance_over_steps", "Uncertainty left in the map: the sum over cells of p (1 - p).",
       curves("variance_sum", "Uncertainty left in the map", "sum of p (1 - p) over cells")});
  if (o.eval.frames == 0) return;
  // The example scene by its index (synthetic) or its file's name (recorded).
  std::string scene = std::to_string(o.eval.example_scene);
  if (o.source == Source::kRecorded) {
    const auto names = distinct_values(t, "scene");
    const auto k = static_cast<std::size_t>(o.eval.example_scene);
    if (k < names.size()) scene = names[k];
  }
  // The example scene's plans and frames: coverage on the grid, the roadmap on the GP map.
  const std::string gp = o.gp.kernels.empty() ? "" : "gp_" + o.gp.kernels.front();
  for (const auto& [strategy, model] :
       std::vector<std::pair<std::string, std::string>>{{"stc", "og"}, {"prm_u3", gp}}) {
    const bool run =
        std::find(o.strategies.begin(), o.strategies.end(), strategy) != o.strategies.end() &&
        !model.empty() &&
        std::find(o.models.begin(), o.models.end(), model.substr(0, 2)) != o.models.end();
    if (!run) continue;
    const std::string stem = "example/" + strategy + "_" + model;
    Json plan{{"kind", "exploration_plan"},
              {"plan", stem + "_plan.json"},
              {"frames", stem + "_frames.json"},
              {"title", "First plan of " + harness::label(labels(), strategy) + " (" +
                            harness::label(labels(), model) + "), scene " + scene}};
    agg.figures.push_back({"plan_" + strategy + "_" + model,
                           "The first plan over the camera's map: the spanning tree and its "
                           "circumnavigation, or the roadmap, the utilities and the chosen path.",
                           plan.dump()});
    Json frames{{"kind", "exploration_frames"},
                {"frames", stem + "_frames.json"},
                {"gif", true},
                {"title", harness::label(labels(), strategy) + " (" +
                              harness::label(labels(), model) + "), scene " + scene}};
    agg.figures.push_back({"frames_" + strategy + "_" + model,
                           "The map being explored: p(occ) at evenly spaced steps, the cells "
                           "touched so far and the plan ahead (also as an animated GIF).",
                           frames.dump()});
  }
}

}  // namespace

Aggregation aggregate(const Options& o, const harness::TrialTables& tt) {
  const Table& t = tt.trials;
  Aggregation agg;
  agg.headline = "auc_area";
  const std::vector<std::string> metrics{"auc_unknown", "auc_all", "variance_sum",
                                         "latent_variance_sum", "path_length"};
  agg.tables.push_back(
      {"at_steps",
       "The map at the report steps, per scene model (panel) and strategy: AUC "
       "on the cells unseen by the camera and on every cell, and the sum of p "
       "(1 - p) over cells (mean, std, 95% interval across scenes)",
       over_steps(tt.curves, {"auc_unknown", "auc_all", "variance_sum"}, o.eval.report_steps)});
  agg.tables.push_back({"paired",
                        "PRM-U3 against STC, PRM-U1 and PRM-U2 (and an outside agent) on the "
                        "same scenes at the report steps: mean AUC difference (U3 minus the "
                        "other), scenes where U3 is higher, exact Wilcoxon signed-rank p, "
                        "Holm-adjusted over the comparisons of a panel",
                        paired_table(tt.curves, o.eval.report_steps)});
  agg.tables.push_back(
      {"auc_area",
       "Area under the AUC-over-steps curve, as the mean AUC during the exploration, per scene "
       "model and strategy across scenes",
       summarise_long(t, {"model", "kernel", "strategy"}, {"auc_area_unknown", "auc_area_all"})});
  agg.tables.push_back({"exploration",
                        "Per scene model and strategy: trials, steps taken (fewer than the budget "
                        "when nothing was left to explore or reachable), cells travelled, "
                        "replans after a contact, contacts, false alarms, plans, trials stopped "
                        "early, Newton iterations per GP update",
                        exploration_table(t)});
  // The one-off hyperparameters are the same for every strategy of a scene: one strategy's.
  const auto strategies = distinct_values(t, "strategy");
  agg.tables.push_back(
      {"hyperparameters", "The log hyperparameters learned once on the camera's cells",
       summarise_long(
           t, {"model", "kernel"}, {"log_ell", "log_ell1", "log_ell2", "log_sf"},
           {.equal = {{"model", "gp"}, {"strategy", strategies.empty() ? "" : strategies.front()}}},
           "parameter")});
  agg.tables.push_back({"over_steps",
                        "Every curve metric per scene model, strategy and step (the figures' "
                        "data)",
                        over_steps(tt.curves, metrics, {})});
  agg.tables.push_back({"timing",
                        "Wall time per trial and stage [s]: the one-off GP fit, the GP updates, "
                        "the map predictions, the planning, and the whole trial",
                        harness::stage_timing_table(tt.timings), false});
  add_figures(o, t, agg);
  const std::string scenes =
      o.source == Source::kSynthetic
          ? "Study 1's synthetic scenes and camera map (scene s is study 1's scene s of the same "
            "seed), then "
          : "Recorded table tops (" + o.recorded.folder.dir +
                "): each cloud's table plane, its points' evidence on a grid of " +
                format_value(o.recorded.grid.cell_size_m) +
                " m cells as the camera map, and as the truth the footprints of the labelled "
                "objects (the convex hull of each object's points on the table). **The touch is "
                "simulated**: the finger's contacts come from those footprints and its tactile "
                "readings from the simulated sensor; nothing here was touched by a real hand. "
                "Then ";
  agg.notes_markdown =
      scenes + std::to_string(o.budget) +
      " haptic measurements: the finger moves one cell per step along the strategy's plan and "
      "reads its two tactile matrices (simulated); a contact stops the motion and the plan is "
      "made again. The occupancy grid takes every reading's evidence (eq. 4.2-4.6); the GP map "
      "adds every touched cell as a training point (label from the contact test) to a Laplace "
      "classifier whose hyperparameters were learned once on the camera's cells. AUC is against "
      "the ground truth, on every cell and on the cells the camera left unknown.";
  return agg;
}

}  // namespace tabletop::studies::haptic_exploration
