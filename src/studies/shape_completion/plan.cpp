// Study 5's trials (thesis ch. 6, sec. 7.3.1). Each trial is one object in one orientation (or,
// with source recorded, one labelled object of a YCB-Video frame): a partial view, the symmetry
// searches, Poisson meshes at each depth without and with the plausibility as confidence, the
// Delaunay baseline, and for every mesh its deviation from the true surface (MeshDev), face
// count and centroid error.
#include "shape_completion/plan.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "objects/object_views.hpp"
#include "objects/real_views.hpp"
#include "shape_completion/methods.hpp"
#include "tabletop/core/error.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/harness/external_files.hpp"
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

// The position of `name` in `names`, else Params::fail on `key` listing them.
std::size_t position_of(const Params& p, const std::string& key, const std::string& name,
                        const std::vector<std::string>& names, const std::string& what) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return i;
  std::string listed;
  for (const auto& n : names) listed += (listed.empty() ? "" : ", ") + n;
  p.fail(key, "'" + name + "' is not in " + what + " (" + listed + ")");
}

// The recorded view of the example figure: eval.example_object's first view (or its view in
// eval.example_frame); the first view when both are empty.
std::size_t recorded_example(const EvalOptions& e, const objects::RealViews& v, const Params& p) {
  std::vector<std::string> models, frames;
  for (const auto& [frame, object] : v.views) {
    const std::string& m = v.frames[frame].objects[object].model;
    if (std::find(models.begin(), models.end(), m) == models.end()) models.push_back(m);
  }
  if (!e.example_object.empty())
    position_of(p, "eval.example_object", e.example_object, models, "the recorded views' models");
  for (std::size_t i = 0; i < v.views.size(); ++i) {
    const auto& f = v.frames[v.views[i].first];
    const std::string& m = f.objects[v.views[i].second].model;
    if (!e.example_object.empty() && m != e.example_object) continue;
    if (e.example_frame.empty() || f.id == e.example_frame) return i;
    frames.push_back(f.id);
  }
  p.fail("eval.example_frame",
         "'" + e.example_frame + "' is not a frame of the views" +
             (e.example_object.empty() ? std::string() : " of " + e.example_object) + " (" +
             std::to_string(frames.size()) + " frames, e.g. " +
             (frames.empty() ? std::string("none") : frames.front()) + ")");
}

// Vertices and faces of a mesh as JSON for the example figure.
Json mesh_json(const TriangleMesh& m) {
  Json v = Json::array(), f = Json::array();
  for (const auto& p : m.vertices) v.push_back({p.x(), p.y(), p.z()});
  for (const auto& t : m.faces) f.push_back({t[0], t[1], t[2]});
  return Json{{"vertices", v}, {"faces", f}};
}

// The truth a trial scores every mesh against: uniform samples of the true surface (shared by
// every mesh: paired comparisons), its surface centroid and its bounding-box diagonal (in the
// object's own frame).
struct Truth {
  std::vector<Eigen::Vector3d> samples;
  Eigen::Vector3d centroid;
  double diagonal = 0;
  Cell view_outliers;  // pixels of the view with a stereo mismatch (synthetic views only)
};

// One view as every search and mesher sees it, whatever its source.
struct ViewInput {
  std::string status = "ok", error;  // a view that cannot be scored (recorded: no table)
  std::string object, view_label;    // the mesh artifacts' names
  std::string key_name;              // the view's grid column: orientation_deg | frame
  Json key_value;
  std::vector<Eigen::Vector3d> cloud;  // seen points, table frame
  shape::ViewGeometry geom;
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();  // camera centre, table frame
  Truth truth;
};

// The surface samples' centroid, and the diagonal of the model's bounding box in its own frame
// (the object's size: the same in every view, however the object is turned).
void describe_samples(Truth& t, const std::vector<Eigen::Vector3d>& model_frame) {
  t.centroid = Eigen::Vector3d::Zero();
  for (const auto& q : t.samples) t.centroid += q;
  t.centroid /= static_cast<double>(std::max<std::size_t>(1, t.samples.size()));
  t.diagonal = bounding_box(model_frame).diagonal().norm();
}

std::vector<Cell> object_names(const std::vector<objects::Object>& objs) {
  std::vector<Cell> v;
  for (const auto& o : objs) v.emplace_back(o.name);
  return v;
}

class ShapePlan : public harness::GridPlan {
 public:
  /// The trial whose completion is drawn as the example figure.
  void set_example(std::size_t trial) { example_ = trial; }
  ShapePlan(const Options& o, const harness::RunEnv& env, TrialGrid grid)
      : GridPlan(std::move(grid),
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
        meshers_(meshers(o)),
        external_(env.external) {
    std::vector<std::string> names;
    for (const Mesher& m : meshers_) names.push_back(m.name);
    names.push_back("cloud");
    harness::refuse_builtin_name(external_, names, "a method of shape-completion");
  }

  TrialOutput run_trial(std::size_t i) const override {
    TrialOutput out;
    harness::StageClock clock(out);
    const ViewInput view = prepare(i, clock);
    if (view.status != "ok") {
      out.status = view.status;
      out.error = view.error;
      return out;
    }
    const Truth& truth = view.truth;
    const bool example = is_example(i);
    Json example_meshes = Json::object();
    std::ostringstream example_points;
    auto keep = [&](const std::string& search, const std::string& method, const TriangleMesh& m) {
      if (o_.write_meshes && !m.faces.empty())
        out.artifacts["meshes/" + view.object + "/" + view.view_label + "_" + search + "_" +
                      method + ".ply"] = io::ply_bytes(m);
    };

    out.rows.push_back(cloud_row(view.cloud, truth).cells());
    // The seen points after the outlier removal every method starts from.
    const std::vector<Eigen::Vector3d> original = seen_points(view);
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
    if (external_) {  // the outside method: search "none", like the seen points' meshes
      const TriangleMesh mesh = outside_mesh(external_->predictions / trial_unit(i));
      clock.lap(external_->name);
      Row r = score("none", external_->name, &mesh, nullptr, truth, view.cloud.size(), 0);
      r["outliers_removed"] = Cell{};  // what it removed is its own affair
      out.rows.push_back(r.cells());
      clock.lap("deviation");
    }

    const int min_depth = o_.mesh.poisson_depths.empty()
                              ? 0
                              : static_cast<int>(*std::min_element(o_.mesh.poisson_depths.begin(),
                                                                   o_.mesh.poisson_depths.end()));
    for (const auto& search : o_.searches) {
      const shape::Completion c = complete(view, search);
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
      Json ex{{"object", view.object}};
      ex[view.key_name] = view.key_value;
      ex["search"] = o_.searches.back();
      ex["meshes"] = example_meshes;
      out.artifacts["example/meshes.json"] = ex.dump() + "\n";
    }
    return out;
  }

  // ---- outside methods: a unit is a view (every method meshes the same partial view)
  std::vector<harness::ExportUnit> export_units() const override { return trial_units(); }
  harness::UnitFiles export_files(std::size_t i) const override {
    const ViewInput view = prepared(i);
    if (view.status != "ok")
      return {{"status.json", Json{{"status", view.status}, {"error", view.error}}.dump() + "\n"}};
    return objects::view_files(view.cloud, view.geom, view.eye, o_.completion.normal_k);
  }
  /// `delaunay`, or SEARCH/METHOD for a mesh of a completed cloud (shift/poisson5).
  harness::UnitFiles method_predictions(std::size_t i, const std::string& method) const override {
    std::vector<std::string> names;
    for (const Mesher& m : meshers_)
      if (!m.completed) names.push_back(m.name);
    for (const auto& search : o_.searches)
      for (const Mesher& m : meshers_)
        if (m.completed) names.push_back(search + "/" + m.name);
    harness::require_method(method, names, "a mesh of shape-completion");
    const ViewInput view = prepared(i);
    if (view.status != "ok") return {};  // no view, no mesh (the unit has status.json)
    const std::vector<Eigen::Vector3d> original = seen_points(view);
    Rng mesh_rng = Rng::derive(seed_, "shape-completion/delaunay", i);
    const std::size_t slash = method.find('/');
    const std::string name = slash == std::string::npos ? method : method.substr(slash + 1);
    const Mesher& m = *std::find_if(meshers_.begin(), meshers_.end(),
                                    [&](const Mesher& x) { return x.name == name; });
    shape::Completion c;
    if (m.completed) {
      c = complete(view, method.substr(0, slash));
      if (c.status != "ok")
        throw DataError("--predictions-of " + method + ": the symmetry search of " + trial_unit(i) +
                        " returned " + c.status + " (no mesh)");
    }
    TriangleMesh mesh = m.mesh({original, m.completed ? &c : nullptr, mesh_rng});
    if (mesh.faces.empty())
      throw DataError("--predictions-of " + method + ": an empty mesh of " + trial_unit(i));
    io::PlyContent content;
    content.vertices = std::move(mesh.vertices);
    content.faces = std::move(mesh.faces);
    return {{"mesh.ply", io::exact_ply_bytes(content)}};
  }
  std::vector<std::string> check_predictions(std::size_t i,
                                             const std::filesystem::path& dir) const override {
    // A view that cannot be scored (status.json) expects no mesh.
    if (!std::filesystem::exists(dir / "mesh.ply") && prepared(i).status != "ok") return {};
    (void)outside_mesh(dir);
    return {"mesh.ply"};
  }

 protected:
  virtual ViewInput prepare(std::size_t i, harness::StageClock& clock) const = 0;
  bool is_example(std::size_t i) const { return i == example_; }

  Options o_;
  std::uint64_t seed_;
  std::size_t example_ = 0;

 private:
  // Trial i's view without timing it (export).
  ViewInput prepared(std::size_t i) const {
    TrialOutput scratch;
    harness::StageClock clock(scratch);
    return prepare(i, clock);
  }

  // The seen points after the outlier removal every method starts from.
  std::vector<Eigen::Vector3d> seen_points(const ViewInput& view) const {
    std::vector<Eigen::Vector3d> original;
    for (auto k :
         shape::remove_outliers(view.cloud, o_.completion.outlier_k, o_.completion.outlier_std))
      original.push_back(view.cloud[k]);
    return original;
  }

  // The symmetry completion of a view by `search` (the run's and the exports' one code).
  shape::Completion complete(const ViewInput& view, const std::string& search) const {
    shape::CompletionParams cp = o_.completion;
    cp.symmetry.shift_only = search == "shift" || search == "shift_footprint";
    cp.symmetry.within_footprint = cp.symmetry.within_footprint || search_within_footprint(search);
    return shape::complete_by_symmetry(view.cloud, view.geom, view.eye, cp);
  }

  // An outside method's mesh of a unit: dir/mesh.ply, read exactly (DataError naming the file
  // when it does not load or has no triangle).
  static TriangleMesh outside_mesh(const std::filesystem::path& dir) {
    const std::filesystem::path file = dir / "mesh.ply";
    io::PlyContent c = io::read_ply(file);
    if (c.faces.empty())
      throw DataError(file.string() + ": no triangles (" + std::to_string(c.vertices.size()) +
                      " vertices); a mesh is expected");
    TriangleMesh m;
    m.vertices = std::move(c.vertices);
    m.faces = std::move(c.faces);
    return m;
  }

  // The partial cloud's own centroid: what a grasp planner without completion would use.
  Row cloud_row(const std::vector<Eigen::Vector3d>& cloud, const Truth& truth) const {
    Row r = row();
    r["search"] = std::string("none");
    r["method"] = std::string("cloud");
    r["mesh_status"] = std::string(cloud.empty() ? "empty_cloud" : "ok");
    r["points"] = static_cast<std::int64_t>(cloud.size());
    r["outliers"] = truth.view_outliers;
    if (!cloud.empty()) {
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (const auto& q : cloud) c += q;
      c /= static_cast<double>(cloud.size());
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

  std::vector<Mesher> meshers_;
  std::optional<harness::ExternalMethod> external_;
};

// The thesis's protocol: every object in every orientation, seen by the synthetic stereo
// camera, scored against uniform samples of its mesh.
class SyntheticPlan final : public ShapePlan {
 public:
  SyntheticPlan(const Options& o, const harness::RunEnv& env, std::vector<objects::Object> objs)
      : ShapePlan(o, env,
                  TrialGrid()
                      .add("object", object_names(objs))
                      .add("orientation_deg", o.orientations_deg)),
        objects_(std::move(objs)) {}

 protected:
  ViewInput prepare(std::size_t i, harness::StageClock& clock) const override {
    const auto [object, orientation] = grid().split<2>(i);
    const objects::Object& obj = objects_[object];
    const double yaw_deg = o_.orientations_deg[orientation];
    const TriangleMesh truth_mesh =
        transformed(obj.mesh, synth::table_pose(obj.mesh, yaw_deg * kPi / 180));
    Rng view_rng = Rng::derive(seed_, "shape-completion/view", i);
    const synth::ObjectView view = synth::render_object_view(truth_mesh, o_.view, view_rng);
    clock.lap("render");
    ViewInput in;
    in.object = obj.name;
    in.view_label = number_label(yaw_deg);
    in.key_name = "orientation_deg";
    in.key_value = yaw_deg;
    in.cloud = view.cloud;
    in.geom = objects::view_geometry(view);
    in.eye = view.camera.table_from_camera.translation();
    Rng eval_rng = Rng::derive(seed_, "shape-completion/eval", i);
    in.truth.samples =
        shape::sample_surface(truth_mesh, static_cast<std::size_t>(o_.eval.samples), eval_rng);
    in.truth.centroid = surface_centroid(truth_mesh);
    // The object's own box, not the table-aligned box of the turned mesh (which grows by up to
    // 31% for the tea box at 45 degrees): the normaliser is the object's size.
    in.truth.diagonal = bounding_box(obj.mesh).diagonal().norm();
    std::int64_t outliers = 0;
    for (auto q : view.is_outlier) outliers += q;
    in.truth.view_outliers = outliers;
    clock.lap("truth_samples");
    return in;
  }

 private:
  std::vector<objects::Object> objects_;
};

// The YCB-Video frames: every labelled object is a real view (the frame's depth and labels),
// scored against YCB-Video's model points at the annotated pose.
class RecordedPlan final : public ShapePlan {
 public:
  RecordedPlan(const Options& o, const harness::RunEnv& env, objects::RealViews v)
      : ShapePlan(o, env, objects::real_view_grid(v)), views_(std::move(v)) {}

 protected:
  ViewInput prepare(std::size_t i, harness::StageClock& clock) const override {
    const std::uint64_t plane_seed =
        Rng::derive(seed_, "shape-completion/table", views_.views[i].first).next_u64();
    objects::RealView rv =
        objects::prepare_real_view(views_, i, o_.recorded.table_inlier_m, plane_seed);
    clock.lap("segment");
    ViewInput in;
    in.status = rv.status;
    in.error = rv.error;
    in.object = views_.model_names[rv.model];
    in.view_label = views_.frames[views_.views[i].first].id;
    in.key_name = "frame";
    in.key_value = in.view_label;
    if (rv.status != "ok") return in;
    in.cloud = std::move(rv.cloud);
    in.geom = std::move(rv.geom);
    in.eye = rv.table_from_camera.translation();
    for (const auto& q : views_.model_points[rv.model]) in.truth.samples.push_back(rv.truth * q);
    describe_samples(in.truth, views_.model_points[rv.model]);
    return in;
  }

 private:
  objects::RealViews views_;
};

}  // namespace

std::unique_ptr<harness::StudyPlan> make_plan(const Options& o, const Params& p,
                                              const harness::RunEnv& env) {
  if (o.source == Source::kRecorded) {
    objects::RealViews v = objects::read_real_views(o.recorded, env, p);
    const std::size_t example = recorded_example(o.eval, v, p);
    auto plan = std::make_unique<RecordedPlan>(o, env, std::move(v));
    plan->set_example(example);
    return plan;
  }
  std::vector<objects::Object> objs = objects::load(o.objects, env, p);
  std::size_t object = 0;
  if (!o.eval.example_object.empty()) {
    std::vector<std::string> names;
    for (const auto& obj : objs) names.push_back(obj.name);
    object = position_of(p, "eval.example_object", o.eval.example_object, names, "objects");
  }
  std::size_t orientation = 0;
  if (p.was_set("eval.example_orientation_deg")) {
    std::vector<std::string> shown;
    for (double d : o.orientations_deg) shown.push_back(number_label(d));
    orientation =
        position_of(p, "eval.example_orientation_deg", number_label(o.eval.example_orientation_deg),
                    shown, "orientations_deg");
  }
  auto plan = std::make_unique<SyntheticPlan>(o, env, std::move(objs));
  plan->set_example(object * o.orientations_deg.size() + orientation);  // grid: object-major
  return plan;
}

}  // namespace tabletop::studies::shape_completion
