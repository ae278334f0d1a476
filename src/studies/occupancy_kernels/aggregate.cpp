// Study 1's tables and figures, from trials.csv, curves.csv and timings.csv alone.
#include "occupancy_kernels/aggregate.hpp"
#include "occupancy_kernels/labels.hpp"

#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "occupancy_kernels/plan.hpp"
#include "tabletop/core/stats.hpp"
#include "tabletop/core/table_ops.hpp"

namespace tabletop::studies::occupancy_kernels {
namespace {

using Json = nlohmann::ordered_json;

// A cell subset the AUC is computed over: the GP's metric and the camera-only grid's.
struct Subset {
  std::string name, gp_metric, camera_metric;
};

std::vector<Subset> subsets(const Options& o) {
  if (o.source == Source::kRecorded)
    return {{"shadow", "auc_shadow", "baseline_auc_shadow"},
            {"heldout", "auc_heldout", "baseline_auc_heldout"}};
  return {{"all", "auc_all", "camera_auc_all"},
          {"unobserved", "auc_unobserved", "camera_auc_unobserved"}};
}

// The metric the thesis's table, the box plot and the kernel comparisons are on.
std::string main_metric(const Options& o) {
  return o.source == Source::kRecorded ? "auc_shadow" : "auc_unobserved";
}

Where at(const std::string& kernel, const std::string& n_free) {
  return {.equal = {{"kernel", kernel}, {"n_free", n_free}}};
}

void add_summary(Table& t, std::vector<Cell> key, const std::vector<double>& v) {
  for (auto& c : summary_cells(summarize(v))) key.push_back(std::move(c));
  t.add_row(std::move(key));
}

// AUC per method, sample count and subset, with the camera-only grid as a method.
Table auc_table(const Table& t, const std::vector<Subset>& subs) {
  Table out(summary_columns({"method", "n_free", "subset"}));
  const auto kernels = distinct_values(t, "kernel");
  for (const auto& s : subs)
    for (const auto& f : distinct_values(t, "n_free")) {
      for (const auto& k : kernels)
        add_summary(out, {k, f, s.name}, values(t, s.gp_metric, at(k, f)));
      if (!kernels.empty())
        add_summary(out, {std::string("camera"), f, s.name},
                    values(t, s.camera_metric, at(kernels.front(), f)));
    }
  return out;
}

// The GP against the camera-only grid, paired by scene.
Table camera_vs_gp(const Table& t, const std::vector<Subset>& subs) {
  Table out(std::vector<std::string>{"kernel", "n_free", "subset", "n_pairs", "camera_mean",
                                     "gp_mean", "mean_difference", "difference_ci95_low",
                                     "difference_ci95_high", "gp_wins", "wilcoxon_p"});
  for (const auto& s : subs)
    for (const auto& f : distinct_values(t, "n_free"))
      for (const auto& k : distinct_values(t, "kernel")) {
        std::vector<double> g, c, d;
        paired_values(t, "scene", at(k, f), s.gp_metric, at(k, f), s.camera_metric, g, c);
        for (std::size_t i = 0; i < g.size(); ++i) d.push_back(g[i] - c[i]);
        const Summary sd = summarize(d);
        const PairedTest w = wilcoxon_signed_rank(g, c);
        out.add_row({k, f, s.name, static_cast<std::int64_t>(sd.n), number_cell(summarize(c).mean),
                     number_cell(summarize(g).mean), number_cell(sd.mean), number_cell(sd.ci95_low),
                     number_cell(sd.ci95_high), static_cast<std::int64_t>(w.wins_a),
                     number_cell(w.p_value)});
      }
  return out;
}

// Kernel A against kernel B on the main metric, paired by scene; Holm within each sample count.
Table paired_kernels(const Table& t, const std::string& metric) {
  Table out(std::vector<std::string>{"n_free", "kernel_a", "kernel_b", "n_pairs",
                                     "median_difference", "a_wins", "wilcoxon_p", "p_holm"});
  const auto kernels = distinct_values(t, "kernel");
  for (const auto& f : distinct_values(t, "n_free")) {
    std::vector<std::vector<Cell>> rows;
    std::vector<double> ps;
    for (std::size_t a = 0; a < kernels.size(); ++a)
      for (std::size_t b = a + 1; b < kernels.size(); ++b) {
        std::vector<double> va, vb;
        paired_values(t, "scene", at(kernels[a], f), metric, at(kernels[b], f), metric, va, vb);
        const PairedTest w = wilcoxon_signed_rank(va, vb);
        rows.push_back({f, kernels[a], kernels[b], static_cast<std::int64_t>(w.n + w.n_zero),
                        number_cell(w.median_difference), static_cast<std::int64_t>(w.wins_a),
                        number_cell(w.p_value)});
        ps.push_back(w.p_value);
      }
    const auto adj = holm_adjust(ps);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      rows[i].push_back(number_cell(adj[i]));
      out.add_row(rows[i]);
    }
  }
  return out;
}

// How the optimiser ended, per kernel and sample count (every trial counted).
Table optimizer_table(const Table& t) {
  auto status = [](const char* s) { return Where{.equal = {{"optimizer_status", s}}}; };
  return summarise(
      t, {"kernel", "n_free"},
      {count("trials"), count("ok", Where{}), count("convergence", status("CONVERGENCE")),
       count("no_convergence", status("NO_CONVERGENCE")), count("failure", status("FAILURE")),
       count("laplace_not_converged", {.equal = {{"laplace_converged", "0"}}})},
      Where::all(), {.keep_empty = true});
}

// Vertically averaged ROC curves over the ok trials (Fawcett 2006).
Table roc_mean(const harness::TrialTables& tt) {
  std::set<std::string> ok_trials;
  for (auto r : rows_where(tt.trials, {})) ok_trials.insert(tt.trials.text(r, "trial"));
  Where ok{.present = {"tpr"}};
  ok.test = [ok_trials](const Table& c, std::size_t r) {
    return ok_trials.count(c.text(r, "trial")) > 0;
  };
  return summarise(tt.curves, {"method", "n_free", "subset", "fpr"},
                   {stat("tpr", "tpr", Stat::kMean), stat("n", "tpr", Stat::kN)}, ok,
                   {.order = GroupOrder::kFirstAppearance});
}

Table timing_table(const Table& timings) {
  return summarise(
      timings, {"kernel", "n_free"},
      {stat("n", "fit_s", Stat::kN), stat("fit_s_mean", "fit_s", Stat::kMean),
       stat("fit_s_std", "fit_s", Stat::kStd), stat("fit_s_median", "fit_s", Stat::kMedian),
       stat("predict_s_mean", "predict_s", Stat::kMean),
       stat("predict_s_median", "predict_s", Stat::kMedian)},
      Where::all(), {.keep_empty = true});
}

void add_figures(const Options& o, const Table& t, harness::Aggregation& agg) {
  const bool recorded = o.source == Source::kRecorded;
  const std::string ex_free = std::to_string(example_free_samples(o));
  const std::string ex_kernel = example_kernel(o);
  const std::string metric = main_metric(o);
  Json roc_k{
      {"kind", "roc"},
      {"table", "tables/roc_mean.csv"},
      {"series", "method"},
      {"filter", {{"n_free", ex_free}}},
      {"facet", "subset"},
      {"title", "ROC of every kernel and the camera-only grid, " + ex_free + " free samples"}};
  agg.figures.push_back({"roc_kernels",
                         "Mean ROC curves of all kernels and of the camera-only grid at " +
                             ex_free + " free samples.",
                         roc_k.dump()});
  Json roc_s{
      {"kind", "roc"},
      {"table", "tables/roc_mean.csv"},
      {"series", "n_free"},
      {"filter", {{"method", ex_kernel}}},
      {"facet", "subset"},
      {"label_format", "{n_free:.0f} free"},
      {"title", "ROC of " + harness::label(labels(), ex_kernel) + " across free-sample counts"}};
  agg.figures.push_back({"roc_samples",
                         "Mean ROC curves of " + harness::label(labels(), ex_kernel) +
                             " for each number of free training samples.",
                         roc_s.dump()});
  Json box{{"kind", "box"},
           {"table", "trials.csv"},
           {"value", metric},
           {"group", "kernel"},
           {"hue", "n_free"},
           {"title", harness::label(labels(), metric) + " per kernel and free-sample count"},
           {"ylabel", "AUC"}};
  agg.figures.push_back(
      {"auc_box",
       "Distribution across scenes of " + metric + " per kernel (boxes per free-sample count).",
       box.dump()});
  Json bars{{"kind", "bar_ci"},
            {"table", "tables/auc.csv"},
            {"group", "method"},
            {"hue", "n_free"},
            {"filter", {{"subset", recorded ? "shadow" : "all"}}},
            {"title", recorded ? "AUC in a virtual camera's shadows: GP against the camera grid"
                               : "AUC over all cells: GP against the camera-only grid"},
            {"ylabel", "AUC (mean, 95% CI)"}};
  agg.figures.push_back({"camera_vs_gp",
                         "Mean AUC with 95% intervals of every kernel and of the camera-only grid.",
                         bars.dump()});
  if (recorded) {
    Json map{{"kind", "occupancy_map"},
             {"table", "example/recorded_map.csv"},
             {"title",
              (!o.eval.example_cloud.empty()         ? o.eval.example_cloud
               : distinct_values(t, "scene").empty() ? std::string("?")
                                                     : distinct_values(t, "scene").front()) +
                  ", " + harness::label(labels(), ex_kernel) + ", " + ex_free + " free samples"}};
    agg.figures.push_back(
        {"map",
         "The recorded scene as the sensor gave it (observed free and occupied cells, cells "
         "occluded behind the objects, cells never seen) and the GP's p(occ) of every cell, "
         "trained on samples of all observed cells.",
         map.dump()});
    return;
  }
  Json ex{{"kind", "occupancy_example"},
          {"table", "example/example_grid.csv"},
          {"row", static_cast<std::int64_t>(o.scene.rows / 2)},
          {"title", "Scene " + std::to_string(o.eval.example_scene) + ", " + ex_kernel + ", " +
                        ex_free + " free samples"}};
  agg.figures.push_back(
      {"example",
       "Ground truth, the grid after the camera with the training cells, the GP-predicted "
       "p(occ), and one row with the latent mean ± 2 std and the training cells on it.",
       ex.dump()});
}

std::string notes(const Options& o) {
  std::ostringstream n;
  if (o.source == Source::kRecorded) {
    n << "Recorded clouds: the table plane is fitted by RANSAC, points above it are projected "
         "into the grid, and cells hidden behind objects from the sensor are the real "
         "occlusions. There is no ground truth behind the occluders. The headline metric "
         "(subset `shadow`, `auc_shadow`) is occlusion-shaped: "
      << o.recorded.shadow.azimuths_deg.size()
      << " virtual cameras on the far side of the table (the real sensor mirrored through the "
         "map's centre and turned by the `recorded.shadow.azimuths_deg`), each hiding the "
         "observed cells in its shadows behind the real objects, which are predicted from the "
         "other observed cells and scored against their observation, pooled over the views. "
         "Subset `heldout` is random "
      << o.recorded.folds
      << "-fold over the observed cells: every held-out cell has observed neighbours, so it "
         "measures interpolation, not the prediction of what a camera could not see. "
         "`mean_p_occluded` in trials.csv is the mean predicted p(occ) of the real occluded "
         "cells. The camera-only baseline gives a held-out cell p = 0.5, hence AUC 0.5.";
  } else {
    n << "Synthetic scenes: " << o.scenes << " scenes of " << o.scene.cols << " x " << o.scene.rows
      << " cells with " << o.scene.objects << " objects, " << o.camera.observations
      << " camera observations from the left. `auc_all` is over every cell, "
         "`auc_unobserved` over the cells the camera gave no evidence for (the camera-only "
         "grid has p = 0.5 there, so its AUC on them is 0.5 by construction).";
  }
  return n.str();
}

}  // namespace

harness::Aggregation aggregate(const Options& o, const harness::TrialTables& tt) {
  const Table& t = tt.trials;
  const std::string metric = main_metric(o);
  harness::Aggregation agg;
  agg.headline = "kernel_table";
  for (auto n : o.gp.free_samples)
    agg.labels["free_" + std::to_string(n)] = std::to_string(n) + " free samples";
  agg.tables.push_back(
      {"auc",
       o.source == Source::kRecorded
           ? "AUC of the predicted p(occ) of observed cells held out (subset shadow: those in a "
             "virtual camera's shadows; heldout: random folds) against their observation, per "
             "method and free-sample count, across clouds (mean, sample std, 95% interval); "
             "there is no ground truth behind the real occluders"
           : "AUC of the predicted p(occ) against the ground truth per method, free-sample count "
             "and cell subset, across scenes (mean, sample std, 95% interval)",
       auc_table(t, subsets(o))});
  const auto mean_std = [metric](const Table& t, const std::vector<std::size_t>& rows) {
    return mean_pm_std(summarize(values(t, metric, rows)), 3);
  };
  agg.tables.push_back(
      {"kernel_table",
       "Mean ± std across scenes of " + metric +
           " (rows: kernels; columns: numbers of free training samples), the thesis's table layout",
       pivot(t, {"kernel"}, {"n_free"}, {{"free", mean_std}})});
  agg.tables.push_back({"camera_vs_gp",
                        "GP prediction against the camera-only grid (unobserved cells at 0.5), "
                        "paired by scene: mean AUC difference with its 95% interval, scenes where "
                        "the GP wins, exact Wilcoxon signed-rank p",
                        camera_vs_gp(t, subsets(o))});
  agg.tables.push_back({"paired_kernels",
                        "Kernel A against kernel B on " + metric +
                            ", paired by scene: exact Wilcoxon signed-rank p, and Holm-adjusted "
                            "within each free-sample count",
                        paired_kernels(t, metric)});
  agg.tables.push_back(
      {"hyperparameters", "Learned log hyperparameters across scenes (inputs in cells)",
       summarise_long(t, {"kernel", "n_free"}, hyperparameter_columns(), {}, "parameter")});
  agg.tables.push_back(
      {"optimizer",
       "Termination of the hyperparameter optimiser (Ceres L-BFGS) per kernel and sample count; "
       "laplace_not_converged counts final Newton fits that hit their iteration limit",
       optimizer_table(t)});
  agg.tables.push_back(
      {"roc_mean", "ROC curves averaged vertically across scenes (TPR at fixed FPR, Fawcett 2006)",
       roc_mean(tt)});
  agg.tables.push_back({"timing",
                        "Wall time per trial of the hyperparameter fit and of the prediction of "
                        "every query cell [s], one BLAS thread per trial",
                        timing_table(tt.timings), false});
  add_figures(o, t, agg);
  agg.notes_markdown = notes(o);
  return agg;
}

}  // namespace tabletop::studies::occupancy_kernels
