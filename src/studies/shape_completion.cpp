// Study 5 (thesis ch. 6, sec. 7.3.1): symmetry-based completion of unknown objects. Each trial is
// one object in one orientation: a partial stereo view, the symmetry search (shift only, and
// shift and orientation), Poisson meshes at each depth without and with the plausibility as
// confidence, the Delaunay baseline, and for every mesh its deviation from the true surface
// (MeshDev), face count and centroid error.
#include "tabletop/studies/shape_completion.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "objects/object_views.hpp"
#include "study_util.hpp"
#include "table_query.hpp"
#include "tabletop/core/bayes_linear.hpp"
#include "tabletop/core/error.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/core/stats.hpp"
#include "tabletop/io/mesh_io.hpp"
#include "tabletop/shape/completion.hpp"
#include "tabletop/shape/mesh_deviation.hpp"
#include "tabletop/shape/surface.hpp"
#include "tabletop/synth/household_meshes.hpp"
#include "tabletop/synth/object_view.hpp"

namespace tabletop::studies {
namespace {

namespace fs = std::filesystem;
using detail::distinct_values;
using detail::load_objects;
using detail::metric_values;
using detail::Object;
using Json = nlohmann::ordered_json;
using detail::Clock;
using detail::seconds_since;
constexpr double kPi = 3.14159265358979323846;

ParamSchema shape_schema() {
  ParamSchema s;
  detail::add_objects_key(s);
  s.add_double_list("orientations_deg", {0, 45, 90, 135, 180, 225, 270, 315}, -360, 360,
                    "Turns of each object about the vertical; 0 puts its longest footprint axis "
                    "parallel to the image plane.");
  detail::add_view_keys(s);
  s.add_choice_list("symmetry.searches", {"shift", "shift_orientation"},
                    {"shift", "shift_orientation"},
                    "Searches compared: the shift only (alpha = 0), and shift and orientation.");
  detail::add_completion_keys(s, "mesh.");
  s.add_int_list("mesh.poisson_depths", {5, 7}, 1, 10, "Octree depths of the Poisson meshes.");
  s.add_choice_list("mesh.plausibility", {"without", "with"}, {"without", "with"},
                    "Poisson without, and with the plausibility as per-point confidence.");
  s.add_double("mesh.poisson_samples_per_node", 1.0, 1.0, 50.0,
               "Poisson: minimum samples per octree node (PCL's default 1).");
  s.add_int("delaunay.samples", 500, 3, 1000000, "Original points sampled for the baseline.");
  s.add_choice("delaunay.back", "contour_cap", {"contour_cap", "table"},
               "Baseline's back side: the contour triangulated again through its points (the "
               "thesis), or the seen surface extruded down to the table (a stronger prior).");
  s.add_double("delaunay.edge_factor", 3.0, 0.1, 100.0,
               "Baseline: triangles with an edge over this times the median edge are dropped.");
  s.add_int("eval.samples", 20000, 100, 10000000,
            "Uniform samples of the true surface per mesh (MeshDev).");
  s.add_int("eval.example_object", 0, 0, 100000, "Index in `objects` of the example figure.");
  s.add_int("eval.example_orientation", 0, 0, 100000,
            "Index in `orientations_deg` of the example figure.");
  s.add_bool("output.write_meshes", false,
             "Write every reconstructed mesh as meshes/<object>/<orientation>_<search>_<method>"
             ".ply (binary PLY, table frame, metres; open in MeshLab).");
  return s;
}

std::string method_name(int depth, bool plaus) {
  return "poisson" + std::to_string(depth) + (plaus ? "_plaus" : "");
}

// Vertices and faces of a mesh as JSON for the example figure.
Json mesh_json(const TriangleMesh& m) {
  Json v = Json::array(), f = Json::array();
  for (const auto& p : m.vertices) v.push_back({p.x(), p.y(), p.z()});
  for (const auto& t : m.faces) f.push_back({t[0], t[1], t[2]});
  return Json{{"vertices", v}, {"faces", f}};
}

class ShapePlan final : public StudyPlan {
 public:
  ShapePlan(const Params& p, const RunEnv& env, std::vector<Object> objects)
      : p_(p),
        seed_(env.seed),
        objects_(std::move(objects)),
        orient_(p.get_double_list("orientations_deg")),
        searches_(p.get_string_list("symmetry.searches")),
        depths_(p.get_int_list("mesh.poisson_depths")),
        plaus_(p.get_string_list("mesh.plausibility")) {}

  std::size_t num_trials() const override { return objects_.size() * orient_.size(); }
  std::vector<std::string> key_columns() const override { return {"object", "orientation_deg"}; }
  std::vector<Cell> trial_key(std::size_t i) const override {
    return {objects_[i / orient_.size()].name, number_cell(orient_[i % orient_.size()])};
  }
  std::vector<std::string> inner_key_columns() const override { return {"search", "method"}; }
  std::vector<std::string> result_columns() const override {
    return {"mesh_status", "points",          "outliers",           "outliers_removed",
            "mirrored",    "faces",           "vertices",           "dev_min_m",
            "dev_q1_m",    "dev_median_m",    "dev_q3_m",           "dev_max_m",
            "dev_mean_m",  "dev_median_norm", "plausibility",       "mean_plausibility_mirrored",
            "alpha_deg",   "shift_m",         "centroid_error_pct", "bbox_diagonal_m"};
  }
  std::vector<std::string> timing_columns() const override { return {"stage", "seconds"}; }
  // PCL's Poisson keeps its octree allocators in static members: one reconstruction per process.
  bool thread_safe() const override { return false; }

  TrialOutput run_trial(std::size_t i) const override {
    const Object& obj = objects_[i / orient_.size()];
    const std::size_t oi = i % orient_.size();
    const double yaw = orient_[oi] * kPi / 180;
    TrialOutput out;
    auto t = Clock::now();
    auto lap = [&](const std::string& stage) {
      out.timing_rows.push_back({stage, seconds_since(t)});
      t = Clock::now();
    };
    const TriangleMesh truth = transformed(obj.mesh, synth::table_pose(obj.mesh, yaw));
    const synth::ObjectViewParams vp = detail::view_params(p_);
    Rng view_rng = Rng::derive(seed_, "shape-completion/view", i);
    const synth::ObjectView view = synth::render_object_view(truth, vp, view_rng);
    lap("render");

    const shape::ViewGeometry geom = detail::view_geometry(view);
    const Eigen::Vector3d eye = view.camera.table_from_camera.translation();
    std::int64_t n_outliers = 0;
    for (auto o : view.is_outlier) n_outliers += o;

    // The truth's samples, shared by every mesh of the trial (paired comparisons).
    Rng eval_rng = Rng::derive(seed_, "shape-completion/eval", i);
    const auto samples = shape::sample_surface(
        truth, static_cast<std::size_t>(p_.get_int("eval.samples")), eval_rng);
    const Eigen::Vector3d true_centroid = surface_centroid(truth);
    const double diagonal = bounding_box(truth).diagonal().norm();
    lap("truth_samples");

    const bool example =
        i / orient_.size() == static_cast<std::size_t>(p_.get_int("eval.example_object")) &&
        oi == static_cast<std::size_t>(p_.get_int("eval.example_orientation"));
    const bool write = p_.get_bool("output.write_meshes");
    Json example_meshes = Json::object();
    std::ostringstream example_points;

    auto row = [&](const std::string& search, const std::string& method, const TriangleMesh* mesh,
                   const shape::Completion* c, std::size_t points, std::size_t removed) {
      std::vector<Cell> r{search, method};
      std::string status = "ok";
      shape::DeviationStats st;
      double centroid_err = NAN;
      if (mesh) {
        const bool usable = !mesh->faces.empty() && surface_area(*mesh) > 0;
        if (!usable) {
          status = "empty_reconstruction";
        } else {
          st = shape::summarize_distances(shape::distances_to_mesh(samples, *mesh));
          centroid_err = 100 * (surface_centroid(*mesh) - true_centroid).norm() / diagonal;
        }
      }
      const bool has_dev = mesh && status == "ok";
      auto dev = [&](double v) { return has_dev ? number_cell(v) : Cell{}; };
      r.emplace_back(status);
      r.emplace_back(static_cast<std::int64_t>(points));
      r.emplace_back(n_outliers);
      r.emplace_back(static_cast<std::int64_t>(removed));
      r.emplace_back(c ? Cell{static_cast<std::int64_t>(c->search.mirrored.size())} : Cell{});
      r.emplace_back(mesh ? Cell{static_cast<std::int64_t>(mesh->faces.size())} : Cell{});
      r.emplace_back(mesh ? Cell{static_cast<std::int64_t>(mesh->vertices.size())} : Cell{});
      for (double v : {st.min, st.q1, st.median, st.q3, st.max, st.mean}) r.push_back(dev(v));
      r.push_back(dev(st.median / diagonal));
      if (c && c->status == "ok") {
        const auto& h = c->search.hypotheses[c->search.best];
        double mean_m = 0;
        for (double v : c->search.plausibility) mean_m += v;
        mean_m /= std::max<std::size_t>(1, c->search.plausibility.size());
        r.push_back(number_cell(h.score));
        r.push_back(number_cell(mean_m));
        r.push_back(number_cell(h.plane.alpha_rad * 180 / kPi));
        r.push_back(number_cell(h.plane.shift_m));
      } else {
        r.insert(r.end(), 4, Cell{});
      }
      r.push_back(mesh ? (has_dev ? number_cell(centroid_err) : Cell{}) : Cell{});
      r.push_back(number_cell(diagonal));
      return r;
    };
    auto keep_mesh = [&](const std::string& search, const std::string& method,
                         const TriangleMesh& mesh) {
      if (write && !mesh.faces.empty())
        out.artifacts["meshes/" + obj.name + "/" + detail::number_text(orient_[oi]) + "_" + search +
                      "_" + method + ".ply"] = io::ply_bytes(mesh);
    };

    // The partial cloud's own centroid: what a grasp planner without completion would use.
    {
      std::vector<Cell> r{std::string("none"), std::string("cloud")};
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (const auto& q : view.cloud) c += q;
      r.emplace_back(view.cloud.empty() ? std::string("empty_cloud") : std::string("ok"));
      r.emplace_back(static_cast<std::int64_t>(view.cloud.size()));
      r.emplace_back(n_outliers);
      r.insert(r.end(), 15, Cell{});
      r.push_back(
          view.cloud.empty()
              ? Cell{}
              : number_cell(100 *
                            (c / static_cast<double>(view.cloud.size()) - true_centroid).norm() /
                            diagonal));
      r.push_back(number_cell(diagonal));
      out.rows.push_back(r);
    }

    const shape::CompletionParams cp = detail::completion_params(p_, "mesh.");

    // Delaunay baseline on the original points (after the same outlier removal).
    const std::vector<std::size_t> kept =
        shape::remove_outliers(view.cloud, cp.outlier_k, cp.outlier_std);
    std::vector<Eigen::Vector3d> original;
    for (auto k : kept) original.push_back(view.cloud[k]);
    lap("outliers");
    {
      shape::DelaunayParams dp;
      dp.samples = static_cast<std::size_t>(p_.get_int("delaunay.samples"));
      dp.edge_factor = p_.get_double("delaunay.edge_factor");
      dp.back = p_.get_string("delaunay.back") == "table" ? shape::DelaunayBack::kTable
                                                          : shape::DelaunayBack::kContourCap;
      Rng drng = Rng::derive(seed_, "shape-completion/delaunay", i);
      const TriangleMesh mesh = shape::delaunay_mesh(original, dp, drng);
      lap("delaunay");
      out.rows.push_back(row("none", "delaunay", &mesh, nullptr, original.size(),
                             view.cloud.size() - original.size()));
      lap("deviation");
      keep_mesh("none", "delaunay", mesh);
      if (example) example_meshes["delaunay"] = mesh_json(mesh);
    }

    for (const auto& search : searches_) {
      shape::CompletionParams sp = cp;
      sp.symmetry.shift_only = search == "shift";
      const shape::Completion c = shape::complete_by_symmetry(view.cloud, geom, eye, sp);
      lap("symmetry_" + search);
      if (c.status != "ok") {
        for (auto d : depths_)
          for (const auto& pl : plaus_) {
            std::vector<Cell> r = row(search, method_name(static_cast<int>(d), pl == "with"),
                                      nullptr, &c, c.original.size(), c.outliers_removed);
            r[2] = c.status;
            out.rows.push_back(r);
          }
        continue;
      }
      if (example && search == searches_.back()) {
        example_points << "x,y,z,kind,plausibility\n";
        for (std::size_t k = 0; k < c.points.size(); ++k)
          example_points << c.points[k].x() << "," << c.points[k].y() << "," << c.points[k].z()
                         << "," << (k < c.original.size() ? "original" : "mirrored") << ","
                         << c.plausibility[k] << "\n";
      }
      for (auto d : depths_) {
        shape::PoissonParams pp;
        pp.depth = static_cast<int>(d);
        pp.samples_per_node = static_cast<float>(p_.get_double("mesh.poisson_samples_per_node"));
        for (const auto& pl : plaus_) {
          const bool with = pl == "with";
          const TriangleMesh mesh = shape::poisson_mesh(
              c.points, c.normals, with ? c.plausibility : std::vector<double>{}, pp);
          const std::string method = method_name(static_cast<int>(d), with);
          lap("poisson_" + method);
          out.rows.push_back(row(search, method, &mesh, &c, c.points.size(), c.outliers_removed));
          lap("deviation");
          keep_mesh(search, method, mesh);
          if (example && search == searches_.back() &&
              d == *std::min_element(depths_.begin(), depths_.end()))
            example_meshes[method] = mesh_json(mesh);
        }
      }
    }
    if (example) {
      out.artifacts["example/points.csv"] = example_points.str();
      Json ex{{"object", obj.name},
              {"orientation_deg", orient_[oi]},
              {"search", searches_.back()},
              {"meshes", example_meshes}};
      out.artifacts["example/meshes.json"] = ex.dump() + "\n";
    }
    return out;
  }

 private:
  Params p_;
  std::uint64_t seed_;
  std::vector<Object> objects_;
  std::vector<double> orient_;
  std::vector<std::string> searches_;
  std::vector<std::int64_t> depths_;
  std::vector<std::string> plaus_;
};

// ---- Report.
Aggregation shape_aggregate(const Params& p, const TrialTables& tt) {
  const Table& t = tt.trials;
  Aggregation agg;
  const auto searches = distinct_values(t, "search");
  const auto methods = distinct_values(t, "method");
  const auto objects = distinct_values(t, "object");
  const auto orientations = distinct_values(t, "orientation_deg");
  auto ok_rows = [&](const std::vector<std::pair<std::string, std::string>>& where,
                     const std::string& metric) {
    std::vector<std::pair<std::string, std::string>> w = where;
    w.emplace_back("mesh_status", "ok");
    return metric_values(t, metric, w);
  };
  auto mm = [](std::vector<double> v) {
    for (auto& x : v) x *= 1000;
    return v;
  };

  Table summary(std::vector<std::string>{
      "search", "method", "meshes", "empty", "median_dev_mm_mean", "ci95_low", "ci95_high",
      "median_dev_mm_median", "mean_dev_mm_mean", "q3_dev_mm_mean", "max_dev_mm_mean", "faces_mean",
      "centroid_error_pct_mean", "centroid_ci95_low", "centroid_ci95_high"});
  for (const auto& s : searches)
    for (const auto& m : methods) {
      const std::vector<std::pair<std::string, std::string>> w{{"search", s}, {"method", m}};
      const auto n_all = metric_values(t, "bbox_diagonal_m", w).size();
      if (n_all == 0) continue;
      const Summary med = summarize(mm(ok_rows(w, "dev_median_m")));
      const Summary cen = summarize(ok_rows(w, "centroid_error_pct"));
      summary.add_row(
          {s, m, static_cast<std::int64_t>(n_all), static_cast<std::int64_t>(n_all - cen.n),
           number_cell(med.mean), number_cell(med.ci95_low), number_cell(med.ci95_high),
           number_cell(med.median), number_cell(summarize(mm(ok_rows(w, "dev_mean_m"))).mean),
           number_cell(summarize(mm(ok_rows(w, "dev_q3_m"))).mean),
           number_cell(summarize(mm(ok_rows(w, "dev_max_m"))).mean),
           number_cell(summarize(ok_rows(w, "faces")).mean), number_cell(cen.mean),
           number_cell(cen.ci95_low), number_cell(cen.ci95_high)});
    }
  agg.tables.push_back(
      {"summary",
       "Per search and method over every view: the mean (95% Student-t interval) and median of "
       "the per-mesh median deviation of the true surface from the mesh [mm], the means of the "
       "per-mesh mean, third quartile and maximum, the mean face count, and the mean centroid "
       "error [% of the bounding-box diagonal]; `cloud` is the partial cloud's own centroid; "
       "`empty` counts views without a usable mesh",
       summary});

  // The box plots' table: Delaunay (and the cloud) appear in every search's panel.
  Table panels(std::vector<std::string>{"panel", "object", "orientation_deg", "method",
                                        "dev_median_mm", "centroid_error_pct", "faces"});
  std::vector<std::string> panel_names;
  for (const auto& s : searches)
    if (s != "none") panel_names.push_back(s);
  for (const auto& panel : panel_names)
    for (std::size_t r = 0; r < t.size(); ++r) {
      if (t.text(r, "status") != "ok") continue;
      const std::string s = t.text(r, "search");
      if (s != panel && s != "none") continue;
      const auto dev = t.number(r, "dev_median_m");
      const auto cen = t.number(r, "centroid_error_pct");
      const auto faces = t.number(r, "faces");
      panels.add_row({panel, t.text(r, "object"), t.text(r, "orientation_deg"), t.text(r, "method"),
                      dev ? number_cell(*dev * 1000) : Cell{}, cen ? number_cell(*cen) : Cell{},
                      faces ? number_cell(*faces) : Cell{}});
    }
  agg.tables.push_back({"panels",
                        "Every mesh's median deviation [mm], centroid error [%] and faces, with "
                        "the search-independent methods (delaunay, cloud) repeated in each "
                        "search's panel (the box plots' data)",
                        panels});

  Table per_object(
      std::vector<std::string>{"panel", "object", "method", "n", "mean", "ci95_low", "ci95_high"});
  for (const auto& panel : panel_names)
    for (const auto& o : objects)
      for (const auto& m : methods) {
        if (m == "cloud") continue;
        const std::string s = (m == "delaunay") ? "none" : panel;
        const Summary sm =
            summarize(mm(ok_rows({{"search", s}, {"method", m}, {"object", o}}, "dev_median_m")));
        if (sm.n == 0) continue;
        per_object.add_row({panel, o, m, static_cast<std::int64_t>(sm.n), number_cell(sm.mean),
                            number_cell(sm.ci95_low), number_cell(sm.ci95_high)});
      }
  agg.tables.push_back({"per_object",
                        "Per object: the mean over its orientations of the median deviation "
                        "[mm] with a 95% Student-t interval",
                        per_object});

  Table faces(std::vector<std::string>{"search", "method", "n", "mean", "ci95_low", "ci95_high"});
  for (const auto& s : searches)
    for (const auto& m : methods) {
      if (m == "cloud") continue;
      const Summary sm = summarize(ok_rows({{"search", s}, {"method", m}}, "faces"));
      if (sm.n == 0) continue;
      faces.add_row({s, m, static_cast<std::int64_t>(sm.n), number_cell(sm.mean),
                     number_cell(sm.ci95_low), number_cell(sm.ci95_high)});
    }
  agg.tables.push_back({"faces", "Faces per mesh: mean with a 95% Student-t interval", faces});

  // Plausibility of the best hypothesis against the normalised median deviation of its Poisson
  // mesh at the largest depth without confidence.
  const auto depths = p.get_int_list("mesh.poisson_depths");
  const std::string fit_method =
      method_name(static_cast<int>(*std::max_element(depths.begin(), depths.end())), false);
  Table fit(std::vector<std::string>{"search", "method", "n", "slope", "slope_std", "intercept",
                                     "noise_std", "status"});
  Table curve(std::vector<std::string>{"search", "x", "mean", "low", "high"});
  Table scatter(std::vector<std::string>{"search", "object", "orientation_deg", "plausibility",
                                         "dev_median_norm"});
  for (const auto& s : panel_names) {
    std::vector<double> x, y;
    for (std::size_t r = 0; r < t.size(); ++r) {
      if (t.text(r, "status") != "ok" || t.text(r, "search") != s ||
          t.text(r, "method") != fit_method || t.text(r, "mesh_status") != "ok")
        continue;
      const auto px = t.number(r, "plausibility"), py = t.number(r, "dev_median_norm");
      if (!px || !py) continue;
      x.push_back(*px), y.push_back(*py);
      scatter.add_row({s, t.text(r, "object"), t.text(r, "orientation_deg"), number_cell(*px),
                       number_cell(*py)});
    }
    try {
      const BayesLinearFit f = bayes_linear_fit(x, y);
      fit.add_row({s, fit_method, static_cast<std::int64_t>(x.size()), number_cell(f.slope),
                   number_cell(f.slope_std), number_cell(f.intercept),
                   number_cell(1 / std::sqrt(f.alpha)),
                   std::string(f.converged ? "ok" : "not_converged")});
      const double lo = *std::min_element(x.begin(), x.end());
      const double hi = *std::max_element(x.begin(), x.end());
      for (int k = 0; k <= 40; ++k) {
        const double xv = lo + (hi - lo) * k / 40.0;
        curve.add_row({s, number_cell(xv), number_cell(f.mean(xv)),
                       number_cell(f.mean(xv) - 2 * f.std(xv)),
                       number_cell(f.mean(xv) + 2 * f.std(xv))});
      }
    } catch (const std::invalid_argument&) {
      fit.add_row({s, fit_method, static_cast<std::int64_t>(x.size()), Cell{}, Cell{}, Cell{},
                   Cell{}, std::string("too_few_points")});
    }
  }
  agg.tables.push_back(
      {"plausibility_fit",
       "Bayesian linear fit (evidence approximation) of the median deviation / bounding-box "
       "diagonal against the best hypothesis's plausibility score, " +
           fit_method +
           " meshes: slope with its posterior std, intercept, noise std. A negative slope "
           "whose interval excludes 0 means low plausibility flags bad completions",
       fit});
  agg.tables.push_back({"plausibility_scatter",
                        "The scatter's points: plausibility score and normalised median "
                        "deviation per view",
                        scatter});
  agg.tables.push_back({"plausibility_curve",
                        "The fit's posterior mean and +-2 predictive std over the data's range",
                        curve});

  agg.tables.push_back({"timing",
                        "Wall time per stage and view [s] (deviation: per mesh, 'eval.samples' "
                        "exact distances)",
                        detail::stage_timing_table(tt.timings), false});

  for (const auto& panel : panel_names) {
    const std::string label = panel == "shift" ? "shift only" : "shift and orientation";
    // A box plot per orientation of one column of the panels table, methods side by side.
    auto orientation_box = [&](const std::string& name, const std::string& value,
                               const std::string& title, const std::string& ylabel,
                               const std::string& caption) {
      const Json f{{"kind", "box"},
                   {"table", "tables/panels.csv"},
                   {"value", value},
                   {"group", "orientation_deg"},
                   {"hue", "method"},
                   {"filter", {{"panel", panel}}},
                   {"title", title + ", " + label},
                   {"ylabel", ylabel}};
      agg.figures.push_back({name + "_" + panel, caption + " (" + label + ").", f.dump()});
    };
    orientation_box("deviation", "dev_median_mm", "Median mesh deviation per orientation",
                    "median deviation [mm]",
                    "Per-mesh median deviation of the true surface from each mesh, over all "
                    "objects, per orientation; symmetry search");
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
    orientation_box("centroid", "centroid_error_pct", "Centroid error per orientation",
                    "centroid error [% of bbox diagonal]",
                    "Distance of each mesh's surface centroid (and the partial cloud's mean) "
                    "from the true surface centroid, per orientation");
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
  return agg;
}

class ShapeCompletionStudy final : public Study {
 public:
  std::string name() const override { return "shape-completion"; }
  std::string title() const override {
    return "Symmetry-based completion of unknown objects, Poisson meshing, mesh deviation";
  }
  ParamSchema schema() const override { return shape_schema(); }
  void validate(const Params& p) const override {
    if (p.get_string_list("objects").empty()) p.fail("objects", "the list is empty");
    if (p.get_double_list("orientations_deg").empty())
      p.fail("orientations_deg", "the list is empty");
    if (p.get_int("eval.example_object") >=
        static_cast<std::int64_t>(p.get_string_list("objects").size()))
      p.fail("eval.example_object",
             std::to_string(p.get_int("eval.example_object")) + " is not an index of objects (" +
                 std::to_string(p.get_string_list("objects").size()) + " listed)");
    if (p.get_int("eval.example_orientation") >=
        static_cast<std::int64_t>(p.get_double_list("orientations_deg").size()))
      p.fail("eval.example_orientation",
             std::to_string(p.get_int("eval.example_orientation")) +
                 " is not an index of orientations_deg (" +
                 std::to_string(p.get_double_list("orientations_deg").size()) + " listed)");
  }
  std::unique_ptr<StudyPlan> plan(const Params& p, const RunEnv& env) const override {
    return std::make_unique<ShapePlan>(p, env, load_objects(p, env));
  }
  Aggregation aggregate(const Params& p, const TrialTables& t) const override {
    return shape_aggregate(p, t);
  }
};

}  // namespace

std::unique_ptr<Study> make_shape_completion_study() {
  return std::make_unique<ShapeCompletionStudy>();
}

}  // namespace tabletop::studies
