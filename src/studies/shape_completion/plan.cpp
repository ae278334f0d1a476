// Study 5's trials (thesis ch. 6, sec. 7.3.1). Each trial is one object in one orientation: a
// partial stereo view, the symmetry search (shift only, and shift and orientation), Poisson
// meshes at each depth without and with the plausibility as confidence, the Delaunay baseline,
// and for every mesh its deviation from the true surface (MeshDev), face count and centroid
// error.
#include "shape_completion/plan.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>

#include "shape_completion/methods.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/harness/stage_clock.hpp"
#include "tabletop/harness/typed_study.hpp"
#include "tabletop/io/mesh_io.hpp"
#include "tabletop/shape/mesh_deviation.hpp"
#include "tabletop/shape/surface.hpp"
#include "tabletop/synth/object_view.hpp"

namespace tabletop::studies::shape_completion {
namespace {

using harness::TrialOutput;
using Json = nlohmann::ordered_json;
constexpr double kPi = 3.14159265358979323846;

// Vertices and faces of a mesh as JSON for the example figure.
Json mesh_json(const TriangleMesh& m) {
  Json v = Json::array(), f = Json::array();
  for (const auto& p : m.vertices) v.push_back({p.x(), p.y(), p.z()});
  for (const auto& t : m.faces) f.push_back({t[0], t[1], t[2]});
  return Json{{"vertices", v}, {"faces", f}};
}

// The truth a trial scores every mesh against: uniform samples of the true surface (shared by
// every mesh: paired comparisons), its surface centroid and its bounding-box diagonal.
struct Truth {
  std::vector<Eigen::Vector3d> samples;
  Eigen::Vector3d centroid;
  double diagonal = 0;
  std::int64_t view_outliers = 0;  // pixels of the view with a stereo mismatch
};

std::vector<Cell> object_names(const std::vector<objects::Object>& objs) {
  std::vector<Cell> v;
  for (const auto& o : objs) v.emplace_back(o.name);
  return v;
}

class ShapePlan final : public harness::GridPlan {
 public:
  ShapePlan(const Options& o, const harness::RunEnv& env, std::vector<objects::Object> objs)
      : GridPlan(TrialGrid()
                     .add("object", object_names(objs))
                     .add("orientation_deg", o.orientations_deg),
                 {.inner_keys = {"search", "method"},
                  .results = {"mesh_status",        "points",
                              "outliers",           "outliers_removed",
                              "mirrored",           "faces",
                              "vertices",           "dev_min_m",
                              "dev_q1_m",           "dev_median_m",
                              "dev_q3_m",           "dev_max_m",
                              "dev_mean_m",         "dev_median_norm",
                              "plausibility",       "mean_plausibility_mirrored",
                              "alpha_deg",          "shift_m",
                              "centroid_error_pct", "bbox_diagonal_m"},
                  .timings = {"stage", "seconds"}},
                 // PCL's Poisson keeps its octree allocators in static members: one
                 // reconstruction per process.
                 false),
        o_(o),
        seed_(env.seed),
        objects_(std::move(objs)),
        meshers_(meshers(o)) {}

  TrialOutput run_trial(std::size_t i) const override {
    const auto [object, orientation] = grid().split<2>(i);
    const objects::Object& obj = objects_[object];
    const double yaw_deg = o_.orientations_deg[orientation];
    TrialOutput out;
    harness::StageClock clock(out);
    const TriangleMesh truth_mesh =
        transformed(obj.mesh, synth::table_pose(obj.mesh, yaw_deg * kPi / 180));
    Rng view_rng = Rng::derive(seed_, "shape-completion/view", i);
    const synth::ObjectView view = synth::render_object_view(truth_mesh, o_.view, view_rng);
    clock.lap("render");
    Truth truth;
    Rng eval_rng = Rng::derive(seed_, "shape-completion/eval", i);
    truth.samples =
        shape::sample_surface(truth_mesh, static_cast<std::size_t>(o_.eval.samples), eval_rng);
    truth.centroid = surface_centroid(truth_mesh);
    truth.diagonal = bounding_box(truth_mesh).diagonal().norm();
    for (auto q : view.is_outlier) truth.view_outliers += q;
    clock.lap("truth_samples");

    const bool example = static_cast<int>(object) == o_.eval.example_object &&
                         static_cast<int>(orientation) == o_.eval.example_orientation;
    Json example_meshes = Json::object();
    std::ostringstream example_points;
    auto keep = [&](const std::string& search, const std::string& method, const TriangleMesh& m) {
      if (o_.write_meshes && !m.faces.empty())
        out.artifacts["meshes/" + obj.name + "/" + number_label(yaw_deg) + "_" + search + "_" +
                      method + ".ply"] = io::ply_bytes(m);
    };

    out.rows.push_back(cloud_row(view, truth).cells());
    // The seen points after the outlier removal every method starts from.
    const std::vector<std::size_t> kept =
        shape::remove_outliers(view.cloud, o_.completion.outlier_k, o_.completion.outlier_std);
    std::vector<Eigen::Vector3d> original;
    for (auto k : kept) original.push_back(view.cloud[k]);
    clock.lap("outliers");
    Rng mesh_rng = Rng::derive(seed_, "shape-completion/delaunay", i);
    for (const Mesher& m : meshers_) {
      if (m.completed) continue;
      const TriangleMesh mesh = m.mesh({original, nullptr, mesh_rng});
      clock.lap(m.name);
      out.rows.push_back(score("none", m.name, &mesh, nullptr, truth, original.size(),
                               view.cloud.size() - original.size())
                             .cells());
      clock.lap("deviation");
      keep("none", m.name, mesh);
      if (example) example_meshes[m.name] = mesh_json(mesh);
    }

    const shape::ViewGeometry geom = objects::view_geometry(view);
    const Eigen::Vector3d eye = view.camera.table_from_camera.translation();
    const int min_depth = o_.mesh.poisson_depths.empty()
                              ? 0
                              : static_cast<int>(*std::min_element(o_.mesh.poisson_depths.begin(),
                                                                   o_.mesh.poisson_depths.end()));
    for (const auto& search : o_.searches) {
      shape::CompletionParams cp = o_.completion;
      cp.symmetry.shift_only = search == "shift";
      const shape::Completion c = shape::complete_by_symmetry(view.cloud, geom, eye, cp);
      clock.lap("symmetry_" + search);
      const bool shown = example && search == o_.searches.back();
      if (shown && c.status == "ok") example_points << points_csv(c);
      for (const Mesher& m : meshers_) {
        if (!m.completed) continue;
        if (c.status != "ok") {  // no mirrored cloud to mesh: the search's outcome
          Row r = score(search, m.name, nullptr, &c, truth, c.original.size(), c.outliers_removed);
          r["mesh_status"] = c.status;
          out.rows.push_back(r.cells());
          continue;
        }
        const TriangleMesh mesh = m.mesh({original, &c, mesh_rng});
        clock.lap("poisson_" + m.name);
        out.rows.push_back(
            score(search, m.name, &mesh, &c, truth, c.points.size(), c.outliers_removed).cells());
        clock.lap("deviation");
        keep(search, m.name, mesh);
        if (shown && m.depth == min_depth) example_meshes[m.name] = mesh_json(mesh);
      }
    }
    if (example) {
      out.artifacts["example/points.csv"] = example_points.str();
      Json ex{{"object", obj.name},
              {"orientation_deg", yaw_deg},
              {"search", o_.searches.back()},
              {"meshes", example_meshes}};
      out.artifacts["example/meshes.json"] = ex.dump() + "\n";
    }
    return out;
  }

 private:
  // The partial cloud's own centroid: what a grasp planner without completion would use.
  Row cloud_row(const synth::ObjectView& view, const Truth& truth) const {
    Row r = row();
    r["search"] = std::string("none");
    r["method"] = std::string("cloud");
    r["mesh_status"] = std::string(view.cloud.empty() ? "empty_cloud" : "ok");
    r["points"] = static_cast<std::int64_t>(view.cloud.size());
    r["outliers"] = truth.view_outliers;
    if (!view.cloud.empty()) {
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (const auto& q : view.cloud) c += q;
      c /= static_cast<double>(view.cloud.size());
      r["centroid_error_pct"] = number_cell(100 * (c - truth.centroid).norm() / truth.diagonal);
    }
    r["bbox_diagonal_m"] = number_cell(truth.diagonal);
    return r;
  }

  // One mesh's row: its deviation from the truth's samples, faces, centroid error, and the
  // completion's best hypothesis.
  Row score(const std::string& search, const std::string& method, const TriangleMesh* mesh,
            const shape::Completion* c, const Truth& truth, std::size_t points,
            std::size_t removed) const {
    Row r = row();
    r["search"] = search;
    r["method"] = method;
    r["points"] = static_cast<std::int64_t>(points);
    r["outliers"] = truth.view_outliers;
    r["outliers_removed"] = static_cast<std::int64_t>(removed);
    r["bbox_diagonal_m"] = number_cell(truth.diagonal);
    std::string status = "ok";
    if (c) r["mirrored"] = static_cast<std::int64_t>(c->search.mirrored.size());
    if (mesh) {
      r["faces"] = static_cast<std::int64_t>(mesh->faces.size());
      r["vertices"] = static_cast<std::int64_t>(mesh->vertices.size());
      if (mesh->faces.empty() || !(surface_area(*mesh) > 0)) {
        status = "empty_reconstruction";
      } else {
        const shape::DeviationStats st =
            shape::summarize_distances(shape::distances_to_mesh(truth.samples, *mesh));
        r["dev_min_m"] = number_cell(st.min);
        r["dev_q1_m"] = number_cell(st.q1);
        r["dev_median_m"] = number_cell(st.median);
        r["dev_q3_m"] = number_cell(st.q3);
        r["dev_max_m"] = number_cell(st.max);
        r["dev_mean_m"] = number_cell(st.mean);
        r["dev_median_norm"] = number_cell(st.median / truth.diagonal);
        r["centroid_error_pct"] =
            number_cell(100 * (surface_centroid(*mesh) - truth.centroid).norm() / truth.diagonal);
      }
    }
    r["mesh_status"] = status;
    if (c && c->status == "ok") {
      const auto& h = c->search.hypotheses[c->search.best];
      double mean_m = 0;
      for (double v : c->search.plausibility) mean_m += v;
      mean_m /= static_cast<double>(std::max<std::size_t>(1, c->search.plausibility.size()));
      r["plausibility"] = number_cell(h.score);
      r["mean_plausibility_mirrored"] = number_cell(mean_m);
      r["alpha_deg"] = number_cell(h.plane.alpha_rad * 180 / kPi);
      r["shift_m"] = number_cell(h.plane.shift_m);
    }
    return r;
  }

  // The completed cloud of the example: original and mirrored points with their plausibility.
  static std::string points_csv(const shape::Completion& c) {
    std::ostringstream csv;
    csv << "x,y,z,kind,plausibility\n";
    for (std::size_t k = 0; k < c.points.size(); ++k)
      csv << c.points[k].x() << "," << c.points[k].y() << "," << c.points[k].z() << ","
          << (k < c.original.size() ? "original" : "mirrored") << "," << c.plausibility[k] << "\n";
    return csv.str();
  }

  Options o_;
  std::uint64_t seed_;
  std::vector<objects::Object> objects_;
  std::vector<Mesher> meshers_;
};

}  // namespace

std::unique_ptr<harness::StudyPlan> make_plan(const Options& o, const Params& p,
                                              const harness::RunEnv& env) {
  return std::make_unique<ShapePlan>(o, env, objects::load(o.objects, env, p));
}

}  // namespace tabletop::studies::shape_completion
