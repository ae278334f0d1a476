// Study 6's trials (thesis sec. 7.2.4): does registering known models to a symmetry-completed
// cloud make ICP pose estimation and recognition more robust? Each trial is one view: study 5's
// partial stereo view (or a real YCB-Video view) and its symmetry completion give the targets,
// and every model of the database is registered to each target from each initial pose (plain
// ICP, or weighted ICP for the weighted target). The true model is also registered from a sweep
// of initial rotations and shifts (the convergence basin).
#include "icp_recognition/plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>

#include "icp_recognition/methods.hpp"
#include "objects/object_views.hpp"
#include "objects/real_views.hpp"
#include "tabletop/core/error.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/harness/external_files.hpp"
#include "tabletop/harness/stage_clock.hpp"
#include "tabletop/harness/typed_study.hpp"
#include "tabletop/io/mesh_io.hpp"
#include "tabletop/shape/mesh_deviation.hpp"
#include "tabletop/synth/object_view.hpp"

namespace tabletop::studies::icp_recognition {
namespace {

using harness::StageClock;
using harness::TrialOutput;
constexpr double kPi = 3.14159265358979323846;

// The turn about the vertical through `centre` (table x, y) by yaw, then a horizontal shift.
Eigen::Isometry3d turn_about(const Eigen::Vector2d& centre, double yaw_rad,
                             const Eigen::Vector2d& shift) {
  const Eigen::Vector3d c(centre.x(), centre.y(), 0);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = c - t.linear() * c + Eigen::Vector3d(shift.x(), shift.y(), 0);
  return t;
}

struct Model {
  std::string name;
  std::vector<Eigen::Vector3d> points;  // object frame
  double diagonal_m = 0;
};

Model make_model(std::string name, std::vector<Eigen::Vector3d> points) {
  Model m{std::move(name), std::move(points), 0};
  m.diagonal_m = bounding_box(m.points).diagonal().norm();
  return m;
}

// One view, completed, with what the registrations need: the true model and pose, and each
// model's pose before the conditions' turns (synthetic views: the model's own table pose at the
// view's orientation; recorded ones: the true object's pose).
struct PreparedView {
  std::string status = "ok", error;
  shape::Completion completion;
  std::size_t true_model = 0;
  Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();  // true model -> table
  std::vector<Eigen::Isometry3d> base;                      // per model
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();         // vertical axis of the turns
  // The view as it was seen (what `tabletop export` gives an outside method).
  std::vector<Eigen::Vector3d> cloud;
  shape::ViewGeometry geom;
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();
};

// An outside method's poses file's columns: its fitness and the 3 x 4 pose [R | t].
const std::vector<std::string>& pose_columns() {
  static const std::vector<std::string> kColumns{"fitness", "m00", "m01", "m02", "m03",
                                                 "m10",     "m11", "m12", "m13", "m20",
                                                 "m21",     "m22", "m23"};
  return kColumns;
}

// One initial pose of one model.
struct Start {
  std::size_t model;
  std::string init, kind;  // the condition's label or the sweep pose; "condition" | "sweep"
  double yaw_deg, shift_m, direction_rad;
};

// The registrations of every view, whatever its source.
class IcpPlan : public harness::GridPlan {
 public:
  IcpPlan(const Options& o, const harness::RunEnv& env, TrialGrid grid)
      : GridPlan(std::move(grid),
                 {.inner_keys = {"target", "init", "model"},
                  .results = {"init_kind", "init_yaw_deg", "init_shift_m", "true_model", "points",
                              "mse_m2", "iterations", "converged", "queries", "rot_err_deg",
                              "trans_err_m", "add_m", "adds_m", "diameter_m", "pose_ok"},
                  .timings = {"stage", "seconds", "registrations", "queries"}}),
        o_(o),
        seed_(env.seed),
        external_(env.external) {
    harness::refuse_builtin_name(external_, target_names(), "a target of icp-recognition");
  }

  TrialOutput run_trial(std::size_t i) const override {
    TrialOutput out;
    StageClock clock(out);
    const PreparedView pv = prepare(i, clock);
    if (pv.status != "ok") {
      out.status = pv.status;
      out.error = pv.error;
      return out;
    }
    if (o_.write_clouds) write_cloud(i, pv, out);
    const shape::Completion& c = pv.completion;
    // The model indices (built per trial: nothing mutable is shared between threads).
    std::map<std::size_t, registration::ModelIndex> index;
    for (std::size_t k = 0; k < models_.size(); ++k)
      if (o_.recognition || k == pv.true_model)
        index.emplace(k, registration::ModelIndex(models_[k].points));
    clock.lap("models", {std::int64_t{0}, std::int64_t{0}});
    const std::vector<Start> starts = initial_poses(i, pv, index);
    for (const auto& name : o_.targets) {
      const Target target = target_of(name, c, i);
      std::int64_t queries = 0;
      for (const Start& s : starts) {
        Row r = register_one(name, target, s, pv, index.at(s.model));
        queries += std::get<std::int64_t>(r["queries"]);
        out.rows.push_back(r.cells());
      }
      clock.lap("icp_" + name, {static_cast<std::int64_t>(starts.size()), queries});
    }
    if (external_) {  // one more target: its poses and fitness from files, every condition
      const std::vector<Start> outside = outside_starts(pv);
      const auto poses = read_poses(external_->predictions / trial_unit(i), outside.size());
      for (std::size_t k = 0; k < outside.size(); ++k)
        out.rows.push_back(outside_row(outside[k], poses[k], pv, index).cells());
      clock.lap(external_->name, {std::int64_t{0}, std::int64_t{0}});
    }
    return out;
  }

  // ---- outside methods: a unit is a view; the model database is shared by every unit
  std::vector<harness::ExportUnit> export_units() const override { return trial_units(); }
  harness::UnitFiles shared_files() const override {
    harness::UnitFiles files;
    for (const Model& m : models_) files["models/" + m.name + ".ply"] = model_ply(m);
    return files;
  }
  harness::UnitFiles export_files(std::size_t i) const override {
    const PreparedView pv = prepared(i);
    if (pv.status != "ok") return {{"status.json", "{\"status\": \"" + pv.status + "\"}\n"}};
    harness::UnitFiles files =
        objects::view_files(pv.cloud, pv.geom, pv.eye, o_.completion.normal_k);
    std::string csv = "model,init";
    for (std::size_t c = 1; c < pose_columns().size(); ++c)
      csv.append(",").append(pose_columns()[c]);
    csv += '\n';
    for (const Start& s : outside_starts(pv)) {
      csv.append(models_[s.model].name).append(",").append(s.init);
      append_pose(csv, initial_pose(s, pv));
    }
    files["starts.csv"] = csv;
    return files;
  }
  /// A built-in target's registrations from every condition's start, as poses.csv.
  harness::UnitFiles method_predictions(std::size_t i, const std::string& method) const override {
    harness::require_method(method, o_.targets, "a target of icp-recognition");
    const PreparedView pv = prepared(i);
    if (pv.status != "ok") return {};  // no view, no poses (the unit has status.json)
    const shape::Completion& c = pv.completion;
    const Target target = target_of(method, c, i);
    std::string csv = pose_columns().front();
    for (std::size_t k = 1; k < pose_columns().size(); ++k)
      csv.append(",").append(pose_columns()[k]);
    csv += '\n';
    std::map<std::size_t, registration::ModelIndex> index;
    for (const Start& s : outside_starts(pv)) {
      auto it = index.find(s.model);
      if (it == index.end())
        it = index.emplace(s.model, registration::ModelIndex(models_[s.model].points)).first;
      const registration::IcpResult res =
          registration::icp(it->second, target.points, target.weights, initial_pose(s, pv), o_.icp);
      csv += exact(res.mse);
      append_pose(csv, res.pose);
    }
    return {{"poses.csv", csv}};
  }
  std::vector<std::string> check_predictions(std::size_t i,
                                             const std::filesystem::path& dir) const override {
    // A view that cannot be scored (status.json) expects no poses.
    if (!std::filesystem::exists(dir / "poses.csv") && prepared(i).status != "ok") return {};
    const std::size_t conditions = o_.init_yaw_deg.size() * models_.size();
    (void)read_poses(dir, conditions);
    return {"poses.csv"};
  }

 protected:
  virtual PreparedView prepare(std::size_t i, StageClock& clock) const = 0;

  shape::Completion complete(const std::vector<Eigen::Vector3d>& cloud,
                             const shape::ViewGeometry& geom, const Eigen::Vector3d& eye) const {
    shape::CompletionParams cp = o_.completion;
    cp.symmetry.shift_only = o_.search == "shift";
    return shape::complete_by_symmetry(cloud, geom, eye, cp);
  }

  Options o_;
  std::uint64_t seed_;
  std::vector<Model> models_;

 private:
  // Trial i's view without timing it (export).
  PreparedView prepared(std::size_t i) const {
    TrialOutput scratch;
    StageClock clock(scratch);
    return prepare(i, clock);
  }

  static std::string exact(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
  }
  // ",m00,...,m23" of a pose's top three rows (exact), then the line's end.
  static void append_pose(std::string& csv, const Eigen::Isometry3d& pose) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) csv.append(",").append(exact(pose.matrix()(r, c)));
    csv += '\n';
  }

  // A model of the database as a PLY point cloud in its object frame (doubles).
  static std::string model_ply(const Model& m) {
    io::PlyContent c;
    c.vertices = m.points;
    return io::exact_ply_bytes(c);
  }

  // What an outside method registers: every model from every condition's initial pose (the
  // sweep's starts are the true model's only: they would give the answer away).
  std::vector<Start> outside_starts(const PreparedView&) const {
    std::vector<Start> starts;
    for (double cond : o_.init_yaw_deg)
      for (std::size_t k = 0; k < models_.size(); ++k)
        starts.push_back({k, condition_label(cond), "condition", cond, 0, 0});
    return starts;
  }

  // A start's initial pose of its model (model -> table).
  Eigen::Isometry3d initial_pose(const Start& s, const PreparedView& pv) const {
    return turn_about(
               pv.centre, s.yaw_deg * kPi / 180,
               s.shift_m * Eigen::Vector2d(std::cos(s.direction_rad), std::sin(s.direction_rad))) *
           pv.base[s.model];
  }

  // An outside method's poses.csv of a unit: one row per starts.csv row, its fitness and a
  // rigid pose (DataError naming the file and line otherwise).
  static std::vector<std::pair<double, Eigen::Isometry3d>> read_poses(
      const std::filesystem::path& dir, std::size_t rows) {
    std::vector<harness::PredictionColumn> columns;
    for (const auto& name : pose_columns()) columns.push_back({name});
    const std::filesystem::path file = dir / "poses.csv";
    const auto values = harness::read_prediction_table(file, columns, rows, "row of starts.csv");
    std::vector<std::pair<double, Eigen::Isometry3d>> out;
    for (std::size_t r = 0; r < rows; ++r) {
      Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
      for (Eigen::Index a = 0; a < 3; ++a)
        for (Eigen::Index b = 0; b < 4; ++b)
          m(a, b) = values[static_cast<std::size_t>(1 + 4 * a + b)][r];
      const Eigen::Matrix3d rot = m.topLeftCorner<3, 3>();
      const double off =
          (rot.transpose() * rot - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
      if (off > 1e-6 || rot.determinant() < 0)
        throw DataError(file.string() + ": line " + std::to_string(r + 2) +
                        ": m00..m22 is not a rotation (|R^T R - I| = " + exact(off) + ", det " +
                        exact(rot.determinant()) + ")");
      Eigen::Isometry3d pose;
      pose.matrix() = m;
      out.emplace_back(values[0][r], pose);
    }
    return out;
  }

  // One row of the outside method: its fitness as the recognition score (mse_m2), its pose's
  // errors for the true model; no ICP counters.
  Row outside_row(const Start& s, const std::pair<double, Eigen::Isometry3d>& pose,
                  const PreparedView& pv,
                  const std::map<std::size_t, registration::ModelIndex>& index) const {
    return scored_row(external_->name, s, pv, pose.first, pose.second,
                      s.model == pv.true_model ? &index.at(pv.true_model) : nullptr);
  }

  // A registration's row: its start, final error and, for the true model (`true_index`, null
  // for another), the final pose's errors.
  Row scored_row(const std::string& target_name, const Start& s, const PreparedView& pv, double mse,
                 const Eigen::Isometry3d& pose, const registration::ModelIndex* true_index) const {
    const Model& m = models_[s.model];
    Row r = row();
    r["target"] = target_name;
    r["init"] = s.init;
    r["model"] = m.name;
    r["init_kind"] = s.kind;
    r["init_yaw_deg"] = number_cell(s.yaw_deg);
    r["init_shift_m"] = number_cell(s.shift_m);
    r["true_model"] = static_cast<std::int64_t>(s.model == pv.true_model);
    r["mse_m2"] = number_cell(mse);
    r["diameter_m"] = number_cell(m.diagonal_m);
    if (true_index) {
      const registration::PoseError e = registration::pose_error(*true_index, pose, pv.truth);
      r["rot_err_deg"] = number_cell(e.rotation_rad * 180 / kPi);
      r["trans_err_m"] = number_cell(e.translation_m);
      r["add_m"] = number_cell(e.add_m);
      r["adds_m"] = number_cell(e.adds_m);
      r["pose_ok"] = static_cast<std::int64_t>(e.adds_m < o_.success_adds * m.diagonal_m);
    }
    return r;
  }

  std::optional<harness::ExternalMethod> external_;

  // A target of trial i's completion, from the seeded subsets of its points (the same subsets
  // for every target of the trial).
  Target target_of(const std::string& name, const shape::Completion& c, std::size_t i) const {
    const std::vector<std::size_t> original =
        subset(c.original.size(), "icp-recognition/subset-original", i);
    const std::vector<std::size_t> completed =
        subset(c.points.size(), "icp-recognition/subset-completed", i);
    return targets().at(name)({c, original, completed});
  }

  // A seeded uniform subset of n indices of at most icp.data_points (sorted), or all.
  std::vector<std::size_t> subset(std::size_t n, const char* stream, std::size_t i) const {
    std::vector<std::size_t> idx(n);
    for (std::size_t k = 0; k < n; ++k) idx[k] = k;
    const auto max_points = static_cast<std::size_t>(o_.data_points);
    if (max_points == 0 || n <= max_points) return idx;
    Rng rng = Rng::derive(seed_, stream, i);
    for (std::size_t k = 0; k < max_points; ++k)  // partial Fisher-Yates
      std::swap(idx[k], idx[k + rng.uniform_index(n - k)]);
    idx.resize(max_points);
    std::sort(idx.begin(), idx.end());
    return idx;
  }

  // Every model from every condition, then the true model from every sweep pose (each in a
  // seeded random shift direction).
  std::vector<Start> initial_poses(
      std::size_t i, const PreparedView& pv,
      const std::map<std::size_t, registration::ModelIndex>& index) const {
    std::vector<Start> starts;
    for (double cond : o_.init_yaw_deg)
      for (const auto& [k, unused] : index)
        starts.push_back({k, condition_label(cond), "condition", cond, 0, 0});
    if (!o_.sweep.run) return starts;
    Rng sweep_rng = Rng::derive(seed_, "icp-recognition/sweep", i);
    std::vector<double> dir(o_.sweep.yaw_deg.size() * o_.sweep.shift_m.size());
    for (auto& d : dir) d = sweep_rng.uniform(0, 2 * kPi);
    for (std::size_t a = 0; a < o_.sweep.yaw_deg.size(); ++a)
      for (std::size_t b = 0; b < o_.sweep.shift_m.size(); ++b) {
        const double yaw = o_.sweep.yaw_deg[a], shift = o_.sweep.shift_m[b];
        starts.push_back({pv.true_model,
                          "sweep:yaw=" + number_label(yaw) + ",shift=" + number_label(shift),
                          "sweep", yaw, shift, dir[a * o_.sweep.shift_m.size() + b]});
      }
    return starts;
  }

  Row register_one(const std::string& target_name, const Target& target, const Start& s,
                   const PreparedView& pv, const registration::ModelIndex& index) const {
    const Eigen::Isometry3d initial = initial_pose(s, pv);
    const registration::IcpResult res =
        registration::icp(index, target.points, target.weights, initial, o_.icp);
    Row r = scored_row(target_name, s, pv, res.mse, res.pose,
                       s.model == pv.true_model ? &index : nullptr);
    r["points"] = static_cast<std::int64_t>(target.points.size());
    r["iterations"] = static_cast<std::int64_t>(res.iterations);
    r["converged"] = static_cast<std::int64_t>(res.converged);
    r["queries"] = static_cast<std::int64_t>(res.queries);
    return r;
  }

  // clouds/<object>_<view>.csv and its true pose (output.write_clouds).
  void write_cloud(std::size_t i, const PreparedView& pv, TrialOutput& out) const {
    const shape::Completion& c = pv.completion;
    std::ostringstream csv, pose;
    csv << "x,y,z,kind,plausibility\n";
    for (std::size_t k = 0; k < c.points.size(); ++k)
      csv << c.points[k].x() << "," << c.points[k].y() << "," << c.points[k].z() << ","
          << (k < c.original.size() ? "original" : "mirrored") << "," << c.plausibility[k] << "\n";
    pose << pv.truth.matrix() << "\n";
    const auto key = grid().key(i);
    std::string stem = "clouds/" + std::get<std::string>(key[0]) + "_";
    stem += std::holds_alternative<std::string>(key[1]) ? std::get<std::string>(key[1])
                                                        : number_label(std::get<double>(key[1]));
    out.artifacts[stem + ".csv"] = csv.str();
    out.artifacts[stem + "_truth.txt"] = pose.str();
  }
};

// ---------------------------------------------------------------- synthetic views
std::vector<Cell> object_names(const std::vector<objects::Object>& objs) {
  std::vector<Cell> v;
  for (const auto& o : objs) v.emplace_back(o.name);
  return v;
}

// Study 5's synthetic views: every object in every orientation, the models sampled on the
// objects' meshes.
class SyntheticPlan final : public IcpPlan {
 public:
  SyntheticPlan(const Options& o, const harness::RunEnv& env, std::vector<objects::Object> objs)
      : IcpPlan(o, env,
                TrialGrid()
                    .add("object", object_names(objs))
                    .add("orientation_deg", o.orientations_deg)),
        objects_(std::move(objs)) {
    for (std::size_t k = 0; k < objects_.size(); ++k) {
      Rng rng = Rng::derive(seed_, "icp-recognition/model", k);
      models_.push_back(make_model(
          objects_[k].name,
          shape::sample_surface(objects_[k].mesh, static_cast<std::size_t>(o.model_points), rng)));
    }
  }

 protected:
  PreparedView prepare(std::size_t i, StageClock& clock) const override {
    const auto [object, orientation] = grid().split<2>(i);
    PreparedView pv;
    pv.true_model = object;
    const objects::Object& obj = objects_[object];
    const double yaw = o_.orientations_deg[orientation] * kPi / 180;
    pv.truth = synth::table_pose(obj.mesh, yaw);
    const TriangleMesh truth = transformed(obj.mesh, pv.truth);
    Rng view_rng = Rng::derive(seed_, "icp-recognition/view", i);
    const synth::ObjectView view = synth::render_object_view(truth, o_.view, view_rng);
    clock.lap("render", {std::int64_t{0}, std::int64_t{0}});
    pv.cloud = view.cloud;
    pv.geom = objects::view_geometry(view);
    pv.eye = view.camera.table_from_camera.translation();
    pv.completion = complete(pv.cloud, pv.geom, pv.eye);
    clock.lap("completion", {std::int64_t{0}, std::int64_t{0}});
    if (pv.completion.status != "ok") {
      pv.status = pv.completion.status;
      pv.error = "the symmetry search returned " + pv.completion.status;
    }
    // table_pose centres each footprint on the origin: the turns are about the vertical there.
    for (const auto& other : objects_) pv.base.push_back(synth::table_pose(other.mesh, yaw));
    return pv;
  }

 private:
  std::vector<objects::Object> objects_;
};

// ---------------------------------------------------------------- recorded views
// The YCB-Video frames: every labelled object of every frame is a view; the models are
// YCB-Video's point samples.
class RecordedPlan final : public IcpPlan {
 public:
  RecordedPlan(const Options& o, const harness::RunEnv& env, objects::RealViews v)
      : IcpPlan(o, env, objects::real_view_grid(v)), views_(std::move(v)) {
    for (std::size_t k = 0; k < views_.model_names.size(); ++k)
      models_.push_back(make_model(views_.model_names[k], views_.model_points[k]));
  }

 protected:
  PreparedView prepare(std::size_t i, StageClock& clock) const override {
    PreparedView pv;
    const std::uint64_t plane_seed =
        Rng::derive(seed_, "icp-recognition/table", views_.views[i].first).next_u64();
    const objects::RealView rv =
        objects::prepare_real_view(views_, i, o_.recorded.table_inlier_m, plane_seed);
    clock.lap("segment", {std::int64_t{0}, std::int64_t{0}});
    pv.true_model = rv.model;
    if (rv.status != "ok") {
      pv.status = rv.status;
      pv.error = rv.error;
      return pv;
    }
    pv.cloud = rv.cloud;
    pv.geom = rv.geom;
    pv.eye = rv.table_from_camera.translation();
    pv.completion = complete(pv.cloud, pv.geom, pv.eye);
    clock.lap("completion", {std::int64_t{0}, std::int64_t{0}});
    if (pv.completion.status != "ok") {
      pv.status = pv.completion.status;
      pv.error = "the symmetry search returned " + pv.completion.status;
    }
    pv.truth = rv.truth;
    pv.centre = pv.truth.translation().head<2>();
    pv.base.assign(models_.size(), pv.truth);  // every model starts at the true object's pose
    return pv;
  }

 private:
  objects::RealViews views_;
};

}  // namespace

std::string condition_label(double yaw_deg) {
  if (yaw_deg == 0) return "gt";
  std::string label = yaw_deg > 0 ? "+" : "";
  return label.append(number_label(yaw_deg));
}

std::unique_ptr<harness::StudyPlan> make_plan(const Options& o, const Params& p,
                                              const harness::RunEnv& env) {
  if (o.source == Source::kRecorded)
    return std::make_unique<RecordedPlan>(o, env, objects::read_real_views(o.recorded, env, p));
  return std::make_unique<SyntheticPlan>(o, env, objects::load(o.objects, env, p));
}

}  // namespace tabletop::studies::icp_recognition
