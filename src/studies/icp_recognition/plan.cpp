// Study 6's trials (thesis sec. 7.2.4): does registering known models to a symmetry-completed
// cloud make ICP pose estimation and recognition more robust? Each trial is one view: study 5's
// partial stereo view (or a real YCB-Video view) and its symmetry completion give the targets,
// and every model of the database is registered to each target from each initial pose (plain
// ICP, or weighted ICP for the weighted target). The true model is also registered from a sweep
// of initial rotations and shifts (the convergence basin).
#include "icp_recognition/plan.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "icp_recognition/methods.hpp"
#include "recorded/recorded_scenes.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/harness/stage_clock.hpp"
#include "tabletop/harness/typed_study.hpp"
#include "tabletop/io/ycb_video.hpp"
#include "tabletop/segment/support_plane.hpp"
#include "tabletop/shape/mesh_deviation.hpp"
#include "tabletop/synth/object_view.hpp"

namespace tabletop::studies::icp_recognition {
namespace {

namespace fs = std::filesystem;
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
  Eigen::AlignedBox3d box;
  for (const auto& q : m.points) box.extend(q);
  m.diagonal_m = box.diagonal().norm();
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
};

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
        seed_(env.seed) {}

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
    const std::vector<std::size_t> original =
        subset(c.original.size(), "icp-recognition/subset-original", i);
    const std::vector<std::size_t> completed =
        subset(c.points.size(), "icp-recognition/subset-completed", i);
    // The model indices (built per trial: nothing mutable is shared between threads).
    std::map<std::size_t, registration::ModelIndex> index;
    for (std::size_t k = 0; k < models_.size(); ++k)
      if (o_.recognition || k == pv.true_model)
        index.emplace(k, registration::ModelIndex(models_[k].points));
    clock.lap("models", {std::int64_t{0}, std::int64_t{0}});
    const std::vector<Start> starts = initial_poses(i, pv, index);
    for (const auto& name : o_.targets) {
      const Target target = targets().at(name)({c, original, completed});
      std::int64_t queries = 0;
      for (const Start& s : starts) {
        Row r = register_one(name, target, s, pv, index.at(s.model));
        queries += std::get<std::int64_t>(r["queries"]);
        out.rows.push_back(r.cells());
      }
      clock.lap("icp_" + name, {static_cast<std::int64_t>(starts.size()), queries});
    }
    return out;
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
    const Model& m = models_[s.model];
    const Eigen::Isometry3d initial =
        turn_about(
            pv.centre, s.yaw_deg * kPi / 180,
            s.shift_m * Eigen::Vector2d(std::cos(s.direction_rad), std::sin(s.direction_rad))) *
        pv.base[s.model];
    const registration::IcpResult res =
        registration::icp(index, target.points, target.weights, initial, o_.icp);
    const bool is_true = s.model == pv.true_model;
    Row r = row();
    r["target"] = target_name;
    r["init"] = s.init;
    r["model"] = m.name;
    r["init_kind"] = s.kind;
    r["init_yaw_deg"] = number_cell(s.yaw_deg);
    r["init_shift_m"] = number_cell(s.shift_m);
    r["true_model"] = static_cast<std::int64_t>(is_true);
    r["points"] = static_cast<std::int64_t>(target.points.size());
    r["mse_m2"] = number_cell(res.mse);
    r["iterations"] = static_cast<std::int64_t>(res.iterations);
    r["converged"] = static_cast<std::int64_t>(res.converged);
    r["queries"] = static_cast<std::int64_t>(res.queries);
    r["diameter_m"] = number_cell(m.diagonal_m);
    if (is_true) {
      const registration::PoseError e = registration::pose_error(index, res.pose, pv.truth);
      r["rot_err_deg"] = number_cell(e.rotation_rad * 180 / kPi);
      r["trans_err_m"] = number_cell(e.translation_m);
      r["add_m"] = number_cell(e.add_m);
      r["adds_m"] = number_cell(e.adds_m);
      r["pose_ok"] = static_cast<std::int64_t>(e.adds_m < o_.success_adds * m.diagonal_m);
    }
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
    pv.completion = complete(view.cloud, objects::view_geometry(view),
                             view.camera.table_from_camera.translation());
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
struct Frames {
  std::vector<Model> models;
  std::vector<io::YcbVideoFrame> frames;
  std::vector<std::pair<std::size_t, std::size_t>> views;  // (frame, object)
};

Frames read_frames(const Options& o, const Params& p, const harness::RunEnv& env) {
  const fs::path dir = recorded::resolve_dir(o.recorded.dir, "recorded.dir", env, p);
  if (!fs::is_directory(dir / "frames") || !fs::is_directory(dir / "models"))
    p.fail("recorded.dir", "'" + dir.string() + "' has no frames/ and models/ folders");
  Frames f;
  const auto names = io::ycb_video_model_names(dir / "models");
  for (const auto& n : names)
    f.models.push_back(make_model(n, io::read_xyz_points(dir / "models" / n / "points.xyz")));
  const auto max_views = static_cast<std::size_t>(o.recorded.max_views);
  for (const auto& id : io::ycb_video_frame_ids(dir / "frames")) {
    f.frames.push_back(io::read_ycb_video_frame(dir / "frames", id, names));
    for (std::size_t k = 0; k < f.frames.back().objects.size(); ++k)
      if (max_views == 0 || f.views.size() < max_views)
        f.views.emplace_back(f.frames.size() - 1, k);
  }
  return f;
}

TrialGrid view_grid(const Frames& f) {
  std::vector<std::vector<Cell>> keys;
  for (const auto& [frame, object] : f.views)
    keys.push_back({f.frames[frame].objects[object].model, f.frames[frame].id});
  return TrialGrid().add_compound({"object", "frame"}, std::move(keys));
}

// The YCB-Video frames: every labelled object of every frame is a view; the models are
// YCB-Video's point samples.
class RecordedPlan final : public IcpPlan {
 public:
  RecordedPlan(const Options& o, const harness::RunEnv& env, Frames f)
      : IcpPlan(o, env, view_grid(f)), frames_(std::move(f.frames)), views_(std::move(f.views)) {
    models_ = std::move(f.models);
  }

 protected:
  PreparedView prepare(std::size_t i, StageClock& clock) const override {
    PreparedView pv;
    const io::YcbVideoFrame& f = frames_[views_[i].first];
    const io::YcbVideoObject& obj = f.objects[views_[i].second];
    for (std::size_t k = 0; k < models_.size(); ++k)
      if (models_[k].name == obj.model) pv.true_model = k;
    auto back_project = [&](int u, int v) {
      const double z = f.depth_m[static_cast<std::size_t>(v) * f.width + u];
      return Eigen::Vector3d((u - f.cx) * z / f.fx, (v - f.cy) * z / f.fy, z);
    };
    // The table: the dominant plane of the frame (every other pixel).
    std::vector<Eigen::Vector3f> scene;
    for (int v = 0; v < f.height; v += 2)
      for (int u = 0; u < f.width; u += 2)
        if (std::isfinite(f.depth_m[static_cast<std::size_t>(v) * f.width + u]))
          scene.push_back(back_project(u, v).cast<float>());
    segment::PlaneFitParams pp;
    pp.inlier_distance_m = o_.recorded.table_inlier_m;
    pp.seed = Rng::derive(seed_, "icp-recognition/table", views_[i].first).next_u64();
    const segment::PlaneFit plane = segment::fit_support_plane(scene, Eigen::Vector3f::Zero(), pp);
    std::vector<Eigen::Vector3d> cam_cloud;
    std::vector<std::uint8_t> mask(f.label.size(), 0);
    for (int v = 0; v < f.height; ++v)
      for (int u = 0; u < f.width; ++u) {
        const std::size_t k = static_cast<std::size_t>(v) * f.width + u;
        if (f.label[k] != obj.class_index) continue;
        mask[k] = 1;
        if (std::isfinite(f.depth_m[k])) cam_cloud.push_back(back_project(u, v));
      }
    clock.lap("segment", {std::int64_t{0}, std::int64_t{0}});
    if (!plane.ok) {
      pv.status = "no_table";
      pv.error = "no table plane in frame " + f.id + ": " + plane.message;
      return pv;
    }
    if (cam_cloud.size() < 50) {
      pv.status = "too_few_points";
      pv.error = std::to_string(cam_cloud.size()) + " object points with a depth";
      return pv;
    }
    const Eigen::Isometry3d table_from_camera = table_frame(plane, cam_cloud);
    std::vector<Eigen::Vector3d> cloud;
    for (const auto& q : cam_cloud) cloud.push_back(table_from_camera * q);
    shape::ViewGeometry geom;
    geom.width = f.width, geom.height = f.height;
    geom.fx = f.fx, geom.fy = f.fy, geom.cx = f.cx, geom.cy = f.cy;
    geom.camera_from_table = table_from_camera.inverse();
    geom.depth_m = f.depth_m;
    geom.mask = mask;
    pv.completion = complete(cloud, geom, table_from_camera.translation());
    clock.lap("completion", {std::int64_t{0}, std::int64_t{0}});
    if (pv.completion.status != "ok") {
      pv.status = pv.completion.status;
      pv.error = "the symmetry search returned " + pv.completion.status;
    }
    pv.truth = table_from_camera * obj.camera_from_object;
    pv.centre = pv.truth.translation().head<2>();
    pv.base.assign(models_.size(), pv.truth);  // every model starts at the true object's pose
    return pv;
  }

 private:
  // Table frame: the plane's, its origin the object's centroid dropped onto the plane.
  static Eigen::Isometry3d table_frame(const segment::PlaneFit& plane,
                                       const std::vector<Eigen::Vector3d>& cam_cloud) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const auto& q : cam_cloud) centroid += q;
    centroid /= static_cast<double>(cam_cloud.size());
    return recorded::table_from_camera(plane, centroid);
  }

  std::vector<io::YcbVideoFrame> frames_;
  std::vector<std::pair<std::size_t, std::size_t>> views_;
};

}  // namespace

std::string condition_label(double yaw_deg) {
  if (yaw_deg == 0) return "gt";
  return (yaw_deg > 0 ? "+" : "") + number_label(yaw_deg);
}

std::unique_ptr<harness::StudyPlan> make_plan(const Options& o, const Params& p,
                                              const harness::RunEnv& env) {
  if (o.source == Source::kRecorded)
    return std::make_unique<RecordedPlan>(o, env, read_frames(o, p, env));
  return std::make_unique<SyntheticPlan>(o, env, objects::load(o.objects, env, p));
}

}  // namespace tabletop::studies::icp_recognition
