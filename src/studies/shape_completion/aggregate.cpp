#include "shape_completion/aggregate.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "shape_completion/methods.hpp"
#include "tabletop/core/bayes_linear.hpp"
#include "tabletop/core/stats.hpp"
#include "tabletop/core/table_ops.hpp"
#include "tabletop/harness/stage_clock.hpp"

namespace tabletop::studies::shape_completion {
namespace {

using harness::Aggregation;
using Json = nlohmann::ordered_json;

const Where kMeshOk{.equal = {{"mesh_status", "ok"}}, .ok_only = false};

// A statistic over the group's rows with a usable mesh, in mm when `mm`.
Column mesh_stat(std::string name, std::string metric, Stat s, bool mm = false) {
  return stat(std::move(name), std::move(metric), s, mm ? 1000.0 : 1.0, kMeshOk);
}

Table summary_table(const Table& t) {
  Column empty{"empty", [](const Table& t, const std::vector<std::size_t>& rows) {
                 std::int64_t n = 0;
                 for (auto r : rows)
                   n += !(kMeshOk.matches(t, r) && t.number(r, "centroid_error_pct"));
                 return Cell{n};
               }};
  return summarise(
      t, {"search", "method"},
      {count("meshes"), empty, mesh_stat("median_dev_mm_mean", "dev_median_m", Stat::kMean, true),
       mesh_stat("ci95_low", "dev_median_m", Stat::kCi95Low, true),
       mesh_stat("ci95_high", "dev_median_m", Stat::kCi95High, true),
       mesh_stat("median_dev_mm_median", "dev_median_m", Stat::kMedian, true),
       mesh_stat("mean_dev_mm_mean", "dev_mean_m", Stat::kMean, true),
       mesh_stat("q3_dev_mm_mean", "dev_q3_m", Stat::kMean, true),
       mesh_stat("max_dev_mm_mean", "dev_max_m", Stat::kMean, true),
       mesh_stat("faces_mean", "faces", Stat::kMean),
       mesh_stat("centroid_error_pct_mean", "centroid_error_pct", Stat::kMean),
       mesh_stat("centroid_ci95_low", "centroid_error_pct", Stat::kCi95Low),
       mesh_stat("centroid_ci95_high", "centroid_error_pct", Stat::kCi95High)},
      {.present = {"bbox_diagonal_m"}});
}

// The searches that have a panel: every one but "none" (Delaunay and the cloud appear in each).
std::vector<std::string> panels_of(const Table& t) {
  std::vector<std::string> out;
  for (const auto& s : distinct_values(t, "search"))
    if (s != "none") out.push_back(s);
  return out;
}

// The view's column beside the object: the orientation (synthetic) or the frame (recorded).
std::string view_column(const Table& t) {
  return t.has_column("orientation_deg") ? "orientation_deg" : "frame";
}

// A panel's title: the search in words.
std::string search_label(const std::string& search) {
  std::string label =
      search.rfind("shift_orientation", 0) == 0 ? "shift and orientation" : "shift only";
  if (search_within_footprint(search)) label += ", within the footprint";
  return label;
}

Cell scaled(const Table& t, std::size_t r, const std::string& col, double f) {
  const auto v = t.number(r, col);
  return v ? number_cell(*v * f) : Cell{};
}

// The box plots' data: every mesh, with the search-independent methods in each search's panel.
Table panels_table(const Table& t) {
  const std::string view = view_column(t);
  Table out(std::vector<std::string>{"panel", "object", view, "method", "dev_median_mm",
                                     "centroid_error_pct", "faces"});
  for (const auto& panel : panels_of(t))
    for (auto r : rows_where(t, {})) {
      const std::string s = t.text(r, "search");
      if (s != panel && s != "none") continue;
      out.add_row({panel, t.text(r, "object"), t.text(r, view), t.text(r, "method"),
                   scaled(t, r, "dev_median_m", 1000), scaled(t, r, "centroid_error_pct", 1),
                   scaled(t, r, "faces", 1)});
    }
  return out;
}

// Per object: the mean over its orientations of the median deviation [mm].
Table per_object_table(const Table& t) {
  Table out(
      std::vector<std::string>{"panel", "object", "method", "n", "mean", "ci95_low", "ci95_high"});
  for (const auto& panel : panels_of(t))
    for (const auto& o : distinct_values(t, "object"))
      for (const auto& m : distinct_values(t, "method")) {
        if (m == "cloud") continue;
        const std::string s = m == "delaunay" ? "none" : panel;
        std::vector<double> v =
            values(t, "dev_median_m",
                   {.equal = {{"search", s}, {"method", m}, {"object", o}, {"mesh_status", "ok"}}});
        for (auto& x : v) x *= 1000;
        const Summary sm = summarize(v);
        if (sm.n == 0) continue;
        out.add_row({panel, o, m, static_cast<std::int64_t>(sm.n), number_cell(sm.mean),
                     number_cell(sm.ci95_low), number_cell(sm.ci95_high)});
      }
  return out;
}

// Plausibility of the best hypothesis against the normalised median deviation of its Poisson
// mesh at the largest depth without confidence: the Bayesian linear fit, its curve and points.
struct PlausibilityFit {
  std::string method;
  Table fit{std::vector<std::string>{"search", "method", "n", "slope", "slope_std", "intercept",
                                     "noise_std", "status"}};
  Table curve{std::vector<std::string>{"search", "x", "mean", "low", "high"}};
  Table scatter;
};

PlausibilityFit plausibility_fit(const Options& o, const Table& t) {
  PlausibilityFit pf;
  const std::string view = view_column(t);
  pf.scatter =
      Table(std::vector<std::string>{"search", "object", view, "plausibility", "dev_median_norm"});
  const auto& depths = o.mesh.poisson_depths;
  pf.method =
      poisson_name(static_cast<int>(*std::max_element(depths.begin(), depths.end())), false);
  for (const auto& s : panels_of(t)) {
    std::vector<double> x, y;
    for (auto r :
         rows_where(t, {.equal = {{"search", s}, {"method", pf.method}, {"mesh_status", "ok"}},
                       .present = {"plausibility", "dev_median_norm"}})) {
      x.push_back(*t.number(r, "plausibility"));
      y.push_back(*t.number(r, "dev_median_norm"));
      pf.scatter.add_row(
          {s, t.text(r, "object"), t.text(r, view), number_cell(x.back()), number_cell(y.back())});
    }
    try {
      const BayesLinearFit f = bayes_linear_fit(x, y);
      pf.fit.add_row({s, pf.method, static_cast<std::int64_t>(x.size()), number_cell(f.slope),
                      number_cell(f.slope_std), number_cell(f.intercept),
                      number_cell(1 / std::sqrt(f.alpha)),
                      std::string(f.converged ? "ok" : "not_converged")});
      const double lo = *std::min_element(x.begin(), x.end());
      const double hi = *std::max_element(x.begin(), x.end());
      for (int k = 0; k <= 40; ++k) {
        const double xv = lo + (hi - lo) * k / 40.0;
        pf.curve.add_row({s, number_cell(xv), number_cell(f.mean(xv)),
                          number_cell(f.mean(xv) - 2 * f.std(xv)),
                          number_cell(f.mean(xv) + 2 * f.std(xv))});
      }
    } catch (const std::invalid_argument&) {
      pf.fit.add_row({s, pf.method, static_cast<std::int64_t>(x.size()), Cell{}, Cell{}, Cell{},
                      Cell{}, std::string("too_few_points")});
    }
  }
  return pf;
}

void add_figures(const Table& t, const std::string& fit_method, Aggregation& agg) {
  const std::string view = view_column(t);
  const std::string per_view = view == "frame" ? "per frame" : "per orientation";
  for (const auto& panel : panels_of(t)) {
    const std::string label = search_label(panel);
    // A box plot per view (orientation or frame) of one column of the panels table, methods
    // side by side.
    auto orientation_box = [&](const std::string& name, const std::string& value,
                               const std::string& title, const std::string& ylabel,
                               const std::string& caption) {
      const Json f{{"kind", "box"},
                   {"table", "tables/panels.csv"},
                   {"value", value},
                   {"group", view},
                   {"hue", "method"},
                   {"filter", {{"panel", panel}}},
                   {"title", title + ", " + label},
                   {"ylabel", ylabel}};
      agg.figures.push_back({name + "_" + panel, caption + " (" + label + ").", f.dump()});
    };
    orientation_box("deviation", "dev_median_mm", "Median mesh deviation " + per_view,
                    "median deviation [mm]",
                    "Per-mesh median deviation of the true surface from each mesh, over all "
                    "objects, " +
                        per_view + "; symmetry search");
    Json bars{{"kind", "bar_ci"},
              {"table", "tables/per_object.csv"},
              {"group", "object"},
              {"hue", "method"},
              {"filter", {{"panel", panel}}},
              {"title", "Median deviation per object, " + label},
              {"ylabel", "median deviation [mm]"}};
    agg.figures.push_back({"objects_" + panel,
                           "Mean over orientations of each object's median deviation, 95% "
                           "intervals (" +
                               label + ").",
                           bars.dump()});
    orientation_box("centroid", "centroid_error_pct", "Centroid error " + per_view,
                    "centroid error [% of bbox diagonal]",
                    "Distance of each mesh's surface centroid (and the partial cloud's mean) "
                    "from the true surface centroid, " +
                        per_view);
  }
  Json fj{{"kind", "bar_ci"}, {"table", "tables/faces.csv"}, {"group", "method"},
          {"hue", "search"},  {"title", "Faces per mesh"},   {"ylabel", "faces"}};
  agg.figures.push_back(
      {"faces", "Mean face count per method and search, 95% intervals.", fj.dump()});
  Json sc{{"kind", "scatter"},
          {"table", "tables/plausibility_scatter.csv"},
          {"x", "plausibility"},
          {"y", "dev_median_norm"},
          {"series", "search"},
          {"fit", "tables/plausibility_curve.csv"},
          {"title", "Plausibility against deviation (" + fit_method + ")"},
          {"xlabel", "plausibility score of the best hypothesis (eq. 6.5)"},
          {"ylabel", "median deviation / bbox diagonal"}};
  agg.figures.push_back({"plausibility",
                         "Each view's best-hypothesis plausibility against its mesh's normalised "
                         "median deviation, with the Bayesian linear fit's mean and +-2 std band.",
                         sc.dump()});
  Json ex{{"kind", "completion_example"},
          {"points", "example/points.csv"},
          {"meshes", "example/meshes.json"},
          {"title", "Completion example"}};
  agg.figures.push_back({"example",
                         "One completion: the original points, the mirrored points (grey by "
                         "plausibility, dark = plausible), and the Delaunay and Poisson meshes "
                         "(without and with plausibility).",
                         ex.dump()});
}

}  // namespace

Aggregation aggregate(const Options& o, const harness::TrialTables& tt) {
  const Table& t = tt.trials;
  Aggregation agg;
  agg.headline = "summary";
  for (auto d : o.mesh.poisson_depths) {
    const int depth = static_cast<int>(d);
    const std::string base = "Poisson (depth " + std::to_string(depth) + ")";
    agg.labels[poisson_name(depth, false)] = base;
    agg.labels[poisson_name(depth, true)] = base + ", plausibility-weighted";
  }
  agg.tables.push_back(
      {"summary",
       "Per search and method over every view: the mean (95% interval) and median of "
       "the per-mesh median deviation of the true surface from the mesh [mm], the means of the "
       "per-mesh mean, third quartile and maximum, the mean face count, and the mean centroid "
       "error [% of the bounding-box diagonal]; `cloud` is the partial cloud's own centroid; "
       "`empty` counts views without a usable mesh",
       summary_table(t)});
  agg.tables.push_back({"panels",
                        "Every mesh's median deviation [mm], centroid error [%] and faces, with "
                        "the search-independent methods (delaunay, cloud) repeated in each "
                        "search's panel (the box plots' data)",
                        panels_table(t)});
  agg.tables.push_back({"per_object",
                        "Per object: the mean over its orientations of the median deviation "
                        "[mm] with a 95% interval",
                        per_object_table(t)});
  agg.tables.push_back({"faces", "Faces per mesh: mean with a 95% interval",
                        summarise(t, {"search", "method"},
                                  {stat("n", "faces", Stat::kN), stat("mean", "faces", Stat::kMean),
                                   stat("ci95_low", "faces", Stat::kCi95Low),
                                   stat("ci95_high", "faces", Stat::kCi95High)},
                                  {.equal = {{"mesh_status", "ok"}},
                                   .present = {"faces"},
                                   .test = [](const Table& t, std::size_t r) {
                                     return t.text(r, "method") != "cloud";
                                   }})});
  const PlausibilityFit pf = plausibility_fit(o, t);
  agg.tables.push_back(
      {"plausibility_fit",
       "Bayesian linear fit (evidence approximation) of the median deviation / bounding-box "
       "diagonal against the best hypothesis's plausibility score, " +
           pf.method +
           " meshes: slope with its posterior std, intercept, noise std. A negative slope "
           "whose interval excludes 0 means low plausibility flags bad completions",
       pf.fit});
  agg.tables.push_back({"plausibility_scatter",
                        "The scatter's points: plausibility score and normalised median "
                        "deviation per view",
                        pf.scatter});
  agg.tables.push_back({"plausibility_curve",
                        "The fit's posterior mean and +-2 predictive std over the data's range",
                        pf.curve});
  agg.tables.push_back({"timing",
                        "Wall time per stage and view [s] (deviation: per mesh, 'eval.samples' "
                        "exact distances)",
                        harness::stage_timing_table(tt.timings), false});
  add_figures(t, pf.method, agg);
  agg.notes_markdown =
      "Each object stands (or lies) on the table in every orientation; a stereo camera "
      "looks down at it (ray-cast depth, Gaussian disparity noise, a few mismatches); the "
      "segmentation mask is known. The symmetry plane is searched over shifts (and "
      "orientations), the cloud mirrored, and meshed by Poisson reconstruction; the baseline "
      "is the Delaunay triangulation of the table projection of the seen points, closed by "
      "its contour triangulated again as the back side (or, with `delaunay.back: table`, "
      "extruded down to the table). "
      "Deviation is the exact distance of uniform samples of the true surface to each mesh "
      "(MeshDev), so a mesh that misses part of the object is penalised there.";
  if (o.source == Source::kRecorded)
    agg.notes_markdown +=
        "\n\nThis run's views are real: every labelled object of the YCB-Video frames, seen by "
        "the frame's RGB-D camera (its depth where the label image shows the object), on the "
        "table plane RANSAC finds in the frame. The truth is YCB-Video's model point sample "
        "(2,621 points) at the annotated pose; its mean stands for the surface centroid and its "
        "bounding box gives the diagonal. `outliers` is empty: a real view's mismatches are not "
        "known.";
  return agg;
}

}  // namespace tabletop::studies::shape_completion
