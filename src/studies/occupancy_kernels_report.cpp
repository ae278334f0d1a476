// Aggregation of the occupancy-kernels study: every table and figure here is derived from
// trials.csv, curves.csv and timings.csv alone (so `tabletop report` can redo it).
#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "occupancy_kernels_internal.hpp"
#include "table_query.hpp"
#include "tabletop/core/stats.hpp"

namespace tabletop::studies::occupancy {
namespace {

using Json = nlohmann::ordered_json;
const auto& distinct = detail::distinct_values;

bool ok_row(const Table& t, std::size_t r) { return t.text(r, "status") == "ok"; }

// Metric per scene for the ok trials of (kernel, n_free); missing values NaN.
std::map<std::string, double> by_scene(const Table& t, const std::string& kernel,
                                       const std::string& n_free, const std::string& metric) {
  std::map<std::string, double> out;
  for (std::size_t r = 0; r < t.size(); ++r) {
    if (t.text(r, "kernel") != kernel || t.text(r, "n_free") != n_free) continue;
    const auto v = ok_row(t, r) ? t.number(r, metric) : std::nullopt;
    out[t.text(r, "scene")] = v ? *v : NAN;
  }
  return out;
}

std::vector<double> values(const std::map<std::string, double>& m) {
  std::vector<double> v;
  for (const auto& [k, x] : m) v.push_back(x);
  return v;
}

// Pairs the two per-scene maps on their common scenes.
void paired(const std::map<std::string, double>& a, const std::map<std::string, double>& b,
            std::vector<double>& va, std::vector<double>& vb) {
  for (const auto& [scene, x] : a)
    if (auto it = b.find(scene); it != b.end()) va.push_back(x), vb.push_back(it->second);
}

std::string mean_pm_std(const Summary& s) {
  if (s.n == 0) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f ± %.3f", s.mean, std::isnan(s.stddev) ? 0.0 : s.stddev);
  return buf;
}

void add_summary(Table& t, std::vector<Cell> key, const Summary& s) {
  key.push_back(static_cast<std::int64_t>(s.n));
  for (double v : {s.mean, s.stddev, s.ci95_low, s.ci95_high, s.median})
    key.push_back(number_cell(v));
  t.add_row(std::move(key));
}

std::vector<std::string> summary_columns(std::vector<std::string> key) {
  for (const char* c : {"n", "mean", "std", "ci95_low", "ci95_high", "median"}) key.push_back(c);
  return key;
}

// Holm's step-down adjustment of a family of p-values.
std::vector<double> holm(const std::vector<double>& p) {
  std::vector<std::size_t> order(p.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return p[a] < p[b]; });
  std::vector<double> adj(p.size());
  double running = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    running = std::max(running, std::min(1.0, (p.size() - k) * p[order[k]]));
    adj[order[k]] = running;
  }
  return adj;
}

Json figure(const std::string& kind) { return Json{{"kind", kind}}; }

}  // namespace

Aggregation aggregate(const Params& p, const TrialTables& tt) {
  const Table& trials = tt.trials;
  const bool recorded = p.get_string("source") == "recorded";
  const std::vector<std::string> metrics =
      recorded ? std::vector<std::string>{"auc_heldout"}
               : std::vector<std::string>{"auc_all", "auc_unobserved"};
  const std::string main_metric = recorded ? "auc_heldout" : "auc_unobserved";
  const std::vector<std::string> camera_metrics =
      recorded ? std::vector<std::string>{"baseline_auc_heldout"}
               : std::vector<std::string>{"camera_auc_all", "camera_auc_unobserved"};
  const auto kernels = distinct(trials, "kernel");
  const auto frees = distinct(trials, "n_free");
  Aggregation agg;

  // AUC per method, sample count and subset, with the camera-only grid as a method.
  Table auc_table(summary_columns({"method", "n_free", "subset"}));
  for (std::size_t m = 0; m < metrics.size(); ++m) {
    const std::string subset = metrics[m].substr(4);  // "all", "unobserved", "heldout"
    for (const auto& f : frees) {
      for (const auto& k : kernels)
        add_summary(auc_table, {k, f, subset},
                    summarize(values(by_scene(trials, k, f, metrics[m]))));
      if (!kernels.empty())
        add_summary(auc_table, {"camera", f, subset},
                    summarize(values(by_scene(trials, kernels.front(), f, camera_metrics[m]))));
    }
  }
  agg.tables.push_back(
      {"auc",
       "AUC of the predicted p(occ) against the ground truth per method, free-sample count and "
       "cell subset, across scenes (mean, sample std, 95% Student-t interval)",
       auc_table});

  // Thesis layout: kernels x free-sample counts, mean ± std of the main metric.
  std::vector<std::string> cols{"kernel"};
  for (const auto& f : frees) cols.push_back("free_" + f);
  Table layout(cols);
  for (const auto& k : kernels) {
    std::vector<Cell> row{k};
    for (const auto& f : frees)
      row.emplace_back(mean_pm_std(summarize(values(by_scene(trials, k, f, main_metric)))));
    layout.add_row(row);
  }
  agg.tables.push_back(
      {"kernel_table",
       "Mean ± std across scenes of " + main_metric +
           " (rows: kernels; columns: numbers of free training samples), the thesis's table layout",
       layout});

  // Camera-only grid against the GP-predicted grid, paired by scene.
  Table cam(std::vector<std::string>{"kernel", "n_free", "subset", "n_pairs", "camera_mean",
                                     "gp_mean", "mean_difference", "difference_ci95_low",
                                     "difference_ci95_high", "gp_wins", "wilcoxon_p"});
  for (std::size_t m = 0; m < metrics.size(); ++m)
    for (const auto& f : frees)
      for (const auto& k : kernels) {
        std::vector<double> g, c;
        paired(by_scene(trials, k, f, metrics[m]), by_scene(trials, k, f, camera_metrics[m]), g, c);
        std::vector<double> d;
        for (std::size_t i = 0; i < g.size(); ++i) d.push_back(g[i] - c[i]);
        const Summary sd = summarize(d), sg = summarize(g), sc = summarize(c);
        const PairedTest w = wilcoxon_signed_rank(g, c);
        cam.add_row({k, f, metrics[m].substr(4), static_cast<std::int64_t>(sd.n),
                     number_cell(sc.mean), number_cell(sg.mean), number_cell(sd.mean),
                     number_cell(sd.ci95_low), number_cell(sd.ci95_high),
                     static_cast<std::int64_t>(w.wins_a), number_cell(w.p_value)});
      }
  agg.tables.push_back({"camera_vs_gp",
                        "GP prediction against the camera-only grid (unobserved cells at 0.5), "
                        "paired by scene: mean AUC difference with its 95% interval, scenes where "
                        "the GP wins, exact Wilcoxon signed-rank p",
                        cam});

  // Paired comparisons between kernels on the main metric.
  Table pairs(std::vector<std::string>{"n_free", "kernel_a", "kernel_b", "n_pairs",
                                       "median_difference", "a_wins", "wilcoxon_p", "p_holm"});
  for (const auto& f : frees) {
    std::vector<std::vector<Cell>> rows;
    std::vector<double> ps;
    for (std::size_t a = 0; a < kernels.size(); ++a)
      for (std::size_t b = a + 1; b < kernels.size(); ++b) {
        std::vector<double> va, vb;
        paired(by_scene(trials, kernels[a], f, main_metric),
               by_scene(trials, kernels[b], f, main_metric), va, vb);
        const PairedTest w = wilcoxon_signed_rank(va, vb);
        rows.push_back({f, kernels[a], kernels[b], static_cast<std::int64_t>(w.n + w.n_zero),
                        number_cell(w.median_difference), static_cast<std::int64_t>(w.wins_a),
                        number_cell(w.p_value)});
        ps.push_back(w.p_value);
      }
    const auto adj = holm(ps);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      rows[i].push_back(number_cell(adj[i]));
      pairs.add_row(rows[i]);
    }
  }
  agg.tables.push_back({"paired_kernels",
                        "Kernel A against kernel B on " + main_metric +
                            ", paired by scene: exact Wilcoxon signed-rank p, and Holm-adjusted "
                            "within each free-sample count",
                        pairs});

  // Learned hyperparameters and how the optimiser ended.
  Table hyp(summary_columns({"kernel", "n_free", "parameter"}));
  Table opt(std::vector<std::string>{"kernel", "n_free", "trials", "ok", "convergence",
                                     "no_convergence", "failure", "laplace_not_converged"});
  for (const auto& k : kernels)
    for (const auto& f : frees) {
      for (const auto& h : hyperparameter_columns()) {
        const auto v = values(by_scene(trials, k, f, h));
        const Summary s = summarize(v);
        if (s.n > 0) add_summary(hyp, {k, f, h}, s);
      }
      std::int64_t n = 0, ok = 0, conv = 0, noconv = 0, fail = 0, lap = 0;
      for (std::size_t r = 0; r < trials.size(); ++r) {
        if (trials.text(r, "kernel") != k || trials.text(r, "n_free") != f) continue;
        ++n;
        if (!ok_row(trials, r)) continue;
        ++ok;
        const std::string st = trials.text(r, "optimizer_status");
        conv += st == "CONVERGENCE";
        noconv += st == "NO_CONVERGENCE";
        fail += st == "FAILURE";
        lap += trials.text(r, "laplace_converged") == "0";
      }
      opt.add_row({k, f, n, ok, conv, noconv, fail, lap});
    }
  agg.tables.push_back(
      {"hyperparameters", "Learned log hyperparameters across scenes (inputs in cells)", hyp});
  agg.tables.push_back(
      {"optimizer",
       "Termination of the hyperparameter optimiser (Ceres L-BFGS) per kernel and sample count; "
       "laplace_not_converged counts final Newton fits that hit their iteration limit",
       opt});

  // Vertically averaged ROC curves.
  const Table& curves = tt.curves;
  Table roc(std::vector<std::string>{"method", "n_free", "subset", "fpr", "tpr", "n"});
  if (curves.size() > 0) {
    std::map<std::tuple<std::string, std::string, std::string, std::string>,
             std::pair<double, std::int64_t>>
        acc;
    std::vector<std::tuple<std::string, std::string, std::string, std::string>> order;
    std::set<std::string> ok_trials;
    for (std::size_t r = 0; r < trials.size(); ++r)
      if (ok_row(trials, r)) ok_trials.insert(trials.text(r, "trial"));
    for (std::size_t r = 0; r < curves.size(); ++r) {
      if (!ok_trials.count(curves.text(r, "trial"))) continue;
      const auto tpr = curves.number(r, "tpr");
      if (!tpr) continue;
      auto key = std::make_tuple(curves.text(r, "method"), curves.text(r, "n_free"),
                                 curves.text(r, "subset"), curves.text(r, "fpr"));
      auto [it, inserted] = acc.try_emplace(key, 0.0, 0);
      if (inserted) order.push_back(key);
      it->second.first += *tpr;
      it->second.second += 1;
    }
    for (const auto& key : order) {
      const auto& [sum, n] = acc[key];
      roc.add_row({std::get<0>(key), std::get<1>(key), std::get<2>(key),
                   std::stod(std::get<3>(key)), sum / n, n});
    }
  }
  agg.tables.push_back(
      {"roc_mean", "ROC curves averaged vertically across scenes (TPR at fixed FPR, Fawcett 2006)",
       roc});

  // Timing (wall clock: not deterministic, excluded from `compare`).
  Table timing(std::vector<std::string>{"kernel", "n_free", "n", "fit_s_mean", "fit_s_std",
                                        "fit_s_median", "predict_s_mean", "predict_s_median"});
  const Table& tm = tt.timings;
  for (const auto& k : kernels)
    for (const auto& f : frees) {
      std::vector<double> fit, pred;
      for (std::size_t r = 0; r < tm.size(); ++r) {
        if (tm.text(r, "kernel") != k || tm.text(r, "n_free") != f) continue;
        if (auto v = tm.number(r, "fit_s")) fit.push_back(*v);
        if (auto v = tm.number(r, "predict_s")) pred.push_back(*v);
      }
      const Summary sf = summarize(fit), sp = summarize(pred);
      timing.add_row({k, f, static_cast<std::int64_t>(sf.n), number_cell(sf.mean),
                      number_cell(sf.stddev), number_cell(sf.median), number_cell(sp.mean),
                      number_cell(sp.median)});
    }
  agg.tables.push_back({"timing",
                        "Wall time per trial of the hyperparameter fit and of the prediction of "
                        "every query cell [s], one BLAS thread per trial",
                        timing, false});

  // Figures (specs for scripts/plot.py).
  const std::string ex_free = std::to_string(example_free_samples(p));
  const std::string ex_kernel = example_kernel(p);
  const std::string subset_facet = "subset";
  Json roc_k = figure("roc");
  roc_k["table"] = "tables/roc_mean.csv";
  roc_k["series"] = "method";
  roc_k["filter"] = {{"n_free", ex_free}};
  roc_k["facet"] = subset_facet;
  roc_k["title"] = "ROC of every kernel and the camera-only grid, " + ex_free + " free samples";
  agg.figures.push_back({"roc_kernels",
                         "Mean ROC curves of all kernels and of the camera-only grid at " +
                             ex_free + " free samples.",
                         roc_k.dump()});
  Json roc_s = figure("roc");
  roc_s["table"] = "tables/roc_mean.csv";
  roc_s["series"] = "n_free";
  roc_s["filter"] = {{"method", ex_kernel}};
  roc_s["facet"] = subset_facet;
  roc_s["label_format"] = "{n_free:.0f} free";
  roc_s["title"] = "ROC of " + ex_kernel + " across free-sample counts";
  agg.figures.push_back(
      {"roc_samples",
       "Mean ROC curves of " + ex_kernel + " for each number of free training samples.",
       roc_s.dump()});
  Json box = figure("box");
  box["table"] = "trials.csv";
  box["value"] = main_metric;
  box["group"] = "kernel";
  box["hue"] = "n_free";
  box["title"] = main_metric + " per kernel and free-sample count";
  box["ylabel"] = "AUC";
  agg.figures.push_back({"auc_box",
                         "Distribution across scenes of " + main_metric +
                             " per kernel (boxes per free-sample count).",
                         box.dump()});
  Json bars = figure("bar_ci");
  bars["table"] = "tables/auc.csv";
  bars["group"] = "method";
  bars["hue"] = "n_free";
  bars["filter"] = {{"subset", recorded ? "heldout" : "all"}};
  bars["title"] = recorded ? "Held-out AUC: GP against the camera-only grid"
                           : "AUC over all cells: GP against the camera-only grid";
  bars["ylabel"] = "AUC (mean, 95% CI)";
  agg.figures.push_back({"camera_vs_gp",
                         "Mean AUC with 95% intervals of every kernel and of the camera-only grid.",
                         bars.dump()});
  if (!recorded) {
    Json ex = figure("occupancy_example");
    ex["table"] = "example/example_grid.csv";
    ex["row"] = static_cast<std::int64_t>(p.get_int("scene.rows") / 2);
    ex["title"] = "Scene " + std::to_string(p.get_int("eval.example_scene")) + ", " + ex_kernel +
                  ", " + ex_free + " free samples";
    agg.figures.push_back(
        {"example",
         "Ground truth, the grid after the camera with the training cells, the GP-predicted "
         "p(occ), and one row with the latent mean ± 2 std and the training cells on it.",
         ex.dump()});
  }

  std::ostringstream notes;
  if (recorded) {
    notes << "Recorded clouds: the table plane is fitted by RANSAC, points above it are projected "
             "into the grid, and cells hidden behind objects from the sensor are the real "
             "occlusions. There is no ground truth behind the occluders, so what is measured here "
             "is the AUC on held-out observed cells ("
          << p.get_int("recorded.folds")
          << "-fold over the observed cells), not on the occluded cells; `mean_p_occluded` in "
             "trials.csv is the mean predicted p(occ) of the occluded cells. The camera-only "
             "baseline gives a held-out cell p = 0.5, hence AUC 0.5.";
  } else {
    notes << "Synthetic scenes: " << p.get_int("scenes") << " scenes of " << p.get_int("scene.cols")
          << " x " << p.get_int("scene.rows") << " cells with " << p.get_int("scene.objects")
          << " objects, " << p.get_int("camera.observations")
          << " camera observations from the left. `auc_all` is over every cell, "
             "`auc_unobserved` over the cells the camera gave no evidence for (the camera-only "
             "grid has p = 0.5 there, so its AUC on them is 0.5 by construction).";
  }
  agg.notes_markdown = notes.str();
  return agg;
}

}  // namespace tabletop::studies::occupancy
