// Study 6 (thesis sec. 7.2.4): does registering known models to a symmetry-completed cloud make
// ICP pose estimation and recognition more robust? Each trial is one object in one orientation:
// study 5's partial stereo view and its symmetry completion give three targets - the original
// (outlier-filtered) cloud, the completed cloud, and the completed cloud with every point
// weighted by its plausibility - and every model of the database is registered to each target
// from each initial pose (plain ICP for the first two, weighted ICP for the third). The true
// model is also registered from a sweep of initial rotations and shifts (the convergence basin).
#include "tabletop/studies/icp_recognition.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>
#include <variant>

#include "objects/object_views.hpp"
#include "recorded/recorded_scenes.hpp"
#include "study_util.hpp"
#include "table_query.hpp"
#include "tabletop/core/error.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/core/stats.hpp"
#include "tabletop/io/ycb_video.hpp"
#include "tabletop/registration/icp.hpp"
#include "tabletop/segment/support_plane.hpp"
#include "tabletop/shape/mesh_deviation.hpp"
#include "tabletop/synth/object_view.hpp"

namespace tabletop::studies {
namespace {

using detail::Clock;
using detail::distinct_values;
using detail::metric_values;
using detail::number_text;
using detail::Object;
using detail::seconds_since;
namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;
const std::vector<std::string> kTargets{"original", "completed", "weighted"};

// The label of an initial-pose condition: "gt" for the true pose, else the signed yaw offset.
std::string condition_label(double yaw_deg) {
  if (yaw_deg == 0) return "gt";
  return (yaw_deg > 0 ? "+" : "") + number_text(yaw_deg);
}

// A figure file stem from a condition label: "+45" -> "p45", "-2.5" -> "m2_5".
std::string file_stem(std::string name) {
  for (auto& ch : name)
    if (ch == '+')
      ch = 'p';
    else if (ch == '-')
      ch = 'm';
    else if (ch == '.')
      ch = '_';
  return name;
}

// An object and its lying variant count as one (thesis table 7.1).
std::string merged_name(const std::string& name) {
  const std::string suffix = "_lying";
  if (name.size() > suffix.size() &&
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
    return name.substr(0, name.size() - suffix.size());
  return name;
}

// The turn about the vertical through `centre` (table x, y) by yaw, then a horizontal shift.
Eigen::Isometry3d turn_about(const Eigen::Vector2d& centre, double yaw_rad,
                             const Eigen::Vector2d& shift) {
  const Eigen::Vector3d c(centre.x(), centre.y(), 0);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = c - t.linear() * c + Eigen::Vector3d(shift.x(), shift.y(), 0);
  return t;
}

const detail::AppliesWhen kSynthetic{"source", "synthetic"};

ParamSchema icp_schema() {
  ParamSchema s;
  s.add_choice("source", "synthetic", {"synthetic", "recorded"},
               "Views: study 5's synthetic views of `objects`, or the recorded YCB-Video frames "
               "(real RGB-D views with ground-truth poses; every labelled object is a view).");
  detail::add_objects_key(s, kSynthetic);
  s.add_double_list("orientations_deg", {0, 45, 90, 135, 180, 225, 270, 315}, -360, 360,
                    "Turns of each object about the vertical (study 5's views); 0 puts its "
                    "longest footprint axis parallel to the image plane.")
      .only_if("source", "synthetic");
  detail::add_view_keys(s, kSynthetic);
  s.add_int("model.points", 2000, 10, 1000000,
            "Points sampled uniformly (by area) on each model's mesh: the model database.")
      .only_if("source", "synthetic");
  s.add_string("recorded.dir", "ycb_video",
               "YCB-Video folder with frames/ and models/ (relative: to the data root).")
      .only_if("source", "recorded");
  s.add_int("recorded.max_views", 0, 0, 100000,
            "Use the first this many labelled objects of the frames (0: all).")
      .only_if("source", "recorded");
  s.add_double("recorded.table_inlier_m", 0.01, 1e-4, 0.1,
               "RANSAC inlier distance of the table plane fitted to each frame [m].")
      .only_if("source", "recorded");
  s.add_choice("symmetry.search", "shift_orientation", {"shift", "shift_orientation"},
               "The symmetry search that completes the cloud: shift only, or shift and "
               "orientation.");
  detail::add_completion_keys(s, "completion.");
  s.add_choice_list("targets", kTargets, kTargets,
                    "Registration targets: the original cloud (after outlier removal), the "
                    "completed cloud, and the completed cloud weighted by plausibility "
                    "(weighted ICP).");
  s.add_int("icp.data_points", 1000, 0, 10000000,
            "Target points used per registration: a seeded uniform subset, the same for the "
            "completed and weighted targets (0: all).");
  s.add_int("icp.max_iterations", 100, 1, 100000, "ICP iterations at most.");
  s.add_double("icp.relative_tolerance", 1e-6, 0.0, 1.0,
               "ICP stops when an iteration lowers the (weighted) mean squared error by less "
               "than this fraction.");
  s.add_double_list("init.yaw_deg", {0, 45, -45}, -360, 360,
                    "Initial-pose conditions: the true pose turned by these angles about the "
                    "vertical through the object (0: the true pose; the thesis: 0, +45, -45).");
  s.add_bool("recognition", true,
             "Register every model of the database from each condition and recognise by the "
             "lowest error (eq. 7.6); false: the true model only.");
  s.add_bool("sweep.run", false,
             "Also register the true model from a sweep of initial poses (the convergence "
             "basin).");
  s.add_double_list("sweep.yaw_deg", {-180, -150, -120, -90, -60, -30, 30, 60, 90, 120, 150, 180},
                    -360, 360, "Convergence basin: initial yaw offsets of the true model [deg].")
      .only_if("sweep.run", "true");
  s.add_double_list("sweep.shift_m", {0.0, 0.02, 0.05}, 0.0, 1.0,
                    "Convergence basin: initial horizontal shifts [m], in a seeded random "
                    "direction per trial and sweep pose.")
      .only_if("sweep.run", "true");
  s.add_bool("output.write_clouds", false,
             "Write each view's completed cloud as clouds/<object>_<view>.csv (table frame, "
             "metres: x, y, z, kind = original or mirrored, plausibility) and its true pose as "
             "clouds/<object>_<view>_truth.txt (4 x 4, model to table).");
  s.add_double("eval.success_adds", 0.1, 0.0, 10.0,
               "A pose is correct when its ADD-S is below this fraction of the model's "
               "bounding-box diagonal (Hinterstoisser et al.'s criterion).");
  return s;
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

// One object's view, completed, with what the registrations need: the true model and pose, and
// each model's pose before the conditions' turns (the synthetic views: the model's own table
// pose at the view's orientation; the recorded ones: the true object's pose).
struct PreparedView {
  std::string status = "ok", error;
  shape::Completion completion;
  std::size_t true_model = 0;
  Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();  // true model -> table
  std::vector<Eigen::Isometry3d> base;                      // per model
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();         // vertical axis of the turns
};

// The registrations of every view, whatever its source.
class IcpPlanBase : public StudyPlan {
 public:
  explicit IcpPlanBase(const Params& p, const RunEnv& env)
      : p_(p),
        seed_(env.seed),
        targets_(p.get_string_list("targets")),
        conditions_(p.get_double_list("init.yaw_deg")),
        sweep_yaw_(p.get_bool("sweep.run") ? p.get_double_list("sweep.yaw_deg")
                                           : std::vector<double>{}),
        sweep_shift_(p.get_bool("sweep.run") ? p.get_double_list("sweep.shift_m")
                                             : std::vector<double>{}) {}

  std::vector<std::string> inner_key_columns() const override {
    return {"target", "init", "model"};
  }
  std::vector<std::string> result_columns() const override {
    return {"init_kind",   "init_yaw_deg", "init_shift_m", "true_model", "points",
            "mse_m2",      "iterations",   "converged",    "queries",    "rot_err_deg",
            "trans_err_m", "add_m",        "adds_m",       "diameter_m", "pose_ok"};
  }
  std::vector<std::string> timing_columns() const override {
    return {"stage", "seconds", "registrations", "queries"};
  }

  TrialOutput run_trial(std::size_t i) const override {
    TrialOutput out;
    auto t = Clock::now();
    auto lap = [&](const std::string& stage, std::int64_t registrations = 0,
                   std::int64_t queries = 0) {
      out.timing_rows.push_back({stage, seconds_since(t), registrations, queries});
      t = Clock::now();
    };
    const PreparedView pv = prepare(i, lap);
    if (pv.status != "ok") {
      out.status = pv.status;
      out.error = pv.error;
      return out;
    }
    const shape::Completion& c = pv.completion;
    if (p_.get_bool("output.write_clouds")) {
      std::ostringstream csv, pose;
      csv << "x,y,z,kind,plausibility\n";
      for (std::size_t k = 0; k < c.points.size(); ++k)
        csv << c.points[k].x() << "," << c.points[k].y() << "," << c.points[k].z() << ","
            << (k < c.original.size() ? "original" : "mirrored") << "," << c.plausibility[k]
            << "\n";
      pose << pv.truth.matrix() << "\n";
      const auto key = trial_key(i);
      std::string stem = "clouds/" + std::get<std::string>(key[0]) + "_";
      stem += std::holds_alternative<std::string>(key[1]) ? std::get<std::string>(key[1])
                                                          : number_text(std::get<double>(key[1]));
      out.artifacts[stem + ".csv"] = csv.str();
      out.artifacts[stem + "_truth.txt"] = pose.str();
    }

    // The targets, subsampled (the completed and weighted targets share their subset).
    const auto max_points = static_cast<std::size_t>(p_.get_int("icp.data_points"));
    auto subset = [&](std::size_t n, const char* stream) {
      std::vector<std::size_t> idx(n);
      for (std::size_t k = 0; k < n; ++k) idx[k] = k;
      if (max_points == 0 || n <= max_points) return idx;
      Rng rng = Rng::derive(seed_, stream, i);
      for (std::size_t k = 0; k < max_points; ++k)  // partial Fisher-Yates
        std::swap(idx[k], idx[k + rng.uniform_index(n - k)]);
      idx.resize(max_points);
      std::sort(idx.begin(), idx.end());
      return idx;
    };
    struct Target {
      std::vector<Eigen::Vector3d> points;
      std::vector<double> weights;
    };
    std::map<std::string, Target> target_data;
    {
      Target orig, comp, weighted;
      for (auto k : subset(c.original.size(), "icp-recognition/subset-original"))
        orig.points.push_back(c.original[k]);
      for (auto k : subset(c.points.size(), "icp-recognition/subset-completed")) {
        comp.points.push_back(c.points[k]);
        weighted.points.push_back(c.points[k]);
        weighted.weights.push_back(c.plausibility[k]);
      }
      target_data["original"] = std::move(orig);
      target_data["completed"] = std::move(comp);
      target_data["weighted"] = std::move(weighted);
    }

    // The model indices (built per trial: nothing mutable is shared between threads).
    const bool recognition = p_.get_bool("recognition");
    std::vector<std::size_t> model_ids;
    for (std::size_t k = 0; k < models_.size(); ++k)
      if (recognition || k == pv.true_model) model_ids.push_back(k);
    std::map<std::size_t, registration::ModelIndex> index;
    for (auto k : model_ids) index.emplace(k, registration::ModelIndex(models_[k].points));
    lap("models");

    registration::IcpParams ip;
    ip.max_iterations = static_cast<int>(p_.get_int("icp.max_iterations"));
    ip.relative_tolerance = p_.get_double("icp.relative_tolerance");
    const double success = p_.get_double("eval.success_adds");

    // The sweep's shift directions: one seeded angle per sweep pose.
    Rng sweep_rng = Rng::derive(seed_, "icp-recognition/sweep", i);
    std::vector<double> sweep_dir(sweep_yaw_.size() * sweep_shift_.size());
    for (auto& d : sweep_dir) d = sweep_rng.uniform(0, 2 * kPi);

    for (const auto& target : targets_) {
      const Target& td = target_data.at(target);
      std::int64_t registrations = 0, queries = 0;
      auto register_one = [&](std::size_t k, const std::string& init, const std::string& kind,
                              double yaw_off_deg, double shift_m, double dir) {
        const Model& m = models_[k];
        const Eigen::Isometry3d initial =
            turn_about(pv.centre, yaw_off_deg * kPi / 180,
                       shift_m * Eigen::Vector2d(std::cos(dir), std::sin(dir))) *
            pv.base[k];
        const registration::IcpResult r =
            registration::icp(index.at(k), td.points, td.weights, initial, ip);
        ++registrations;
        queries += static_cast<std::int64_t>(r.queries);
        const bool is_true = k == pv.true_model;
        std::vector<Cell> row{target,
                              init,
                              m.name,
                              kind,
                              number_cell(yaw_off_deg),
                              number_cell(shift_m),
                              static_cast<std::int64_t>(is_true),
                              static_cast<std::int64_t>(td.points.size()),
                              number_cell(r.mse),
                              static_cast<std::int64_t>(r.iterations),
                              static_cast<std::int64_t>(r.converged),
                              static_cast<std::int64_t>(r.queries)};
        if (is_true) {
          const registration::PoseError e = registration::pose_error(index.at(k), r.pose, pv.truth);
          row.push_back(number_cell(e.rotation_rad * 180 / kPi));
          row.push_back(number_cell(e.translation_m));
          row.push_back(number_cell(e.add_m));
          row.push_back(number_cell(e.adds_m));
          row.push_back(number_cell(m.diagonal_m));
          row.emplace_back(static_cast<std::int64_t>(e.adds_m < success * m.diagonal_m));
        } else {
          row.insert(row.end(), 4, Cell{});
          row.push_back(number_cell(m.diagonal_m));
          row.emplace_back(Cell{});
        }
        out.rows.push_back(std::move(row));
      };
      for (double cond : conditions_)
        for (auto k : model_ids) register_one(k, condition_label(cond), "condition", cond, 0, 0);
      for (std::size_t a = 0; a < sweep_yaw_.size(); ++a)
        for (std::size_t b = 0; b < sweep_shift_.size(); ++b)
          register_one(
              pv.true_model,
              "sweep:yaw=" + number_text(sweep_yaw_[a]) + ",shift=" + number_text(sweep_shift_[b]),
              "sweep", sweep_yaw_[a], sweep_shift_[b], sweep_dir[a * sweep_shift_.size() + b]);
      lap("icp_" + target, registrations, queries);
    }
    return out;
  }

 protected:
  using Lap = std::function<void(const std::string&, std::int64_t, std::int64_t)>;
  virtual PreparedView prepare(std::size_t i, const Lap& lap) const = 0;

  shape::Completion complete(const std::vector<Eigen::Vector3d>& cloud,
                             const shape::ViewGeometry& geom, const Eigen::Vector3d& eye) const {
    shape::CompletionParams cp = detail::completion_params(p_, "completion.");
    cp.symmetry.shift_only = p_.get_string("symmetry.search") == "shift";
    return shape::complete_by_symmetry(cloud, geom, eye, cp);
  }

  Params p_;
  std::uint64_t seed_;
  std::vector<std::string> targets_;
  std::vector<double> conditions_, sweep_yaw_, sweep_shift_;
  std::vector<Model> models_;
};

// Study 5's synthetic views: every object in every orientation, the models sampled on the
// objects' meshes.
class SyntheticIcpPlan final : public IcpPlanBase {
 public:
  SyntheticIcpPlan(const Params& p, const RunEnv& env, std::vector<Object> objects)
      : IcpPlanBase(p, env),
        objects_(std::move(objects)),
        orient_(p.get_double_list("orientations_deg")) {
    const auto n = static_cast<std::size_t>(p.get_int("model.points"));
    for (std::size_t k = 0; k < objects_.size(); ++k) {
      Rng rng = Rng::derive(seed_, "icp-recognition/model", k);
      models_.push_back(
          make_model(objects_[k].name, shape::sample_surface(objects_[k].mesh, n, rng)));
    }
  }
  std::size_t num_trials() const override { return objects_.size() * orient_.size(); }
  std::vector<std::string> key_columns() const override { return {"object", "orientation_deg"}; }
  std::vector<Cell> trial_key(std::size_t i) const override {
    return {objects_[i / orient_.size()].name, number_cell(orient_[i % orient_.size()])};
  }

 protected:
  PreparedView prepare(std::size_t i, const Lap& lap) const override {
    PreparedView pv;
    pv.true_model = i / orient_.size();
    const Object& obj = objects_[pv.true_model];
    const double yaw = orient_[i % orient_.size()] * kPi / 180;
    pv.truth = synth::table_pose(obj.mesh, yaw);
    const TriangleMesh truth = transformed(obj.mesh, pv.truth);
    Rng view_rng = Rng::derive(seed_, "icp-recognition/view", i);
    const synth::ObjectView view =
        synth::render_object_view(truth, detail::view_params(p_), view_rng);
    lap("render", 0, 0);
    pv.completion = complete(view.cloud, detail::view_geometry(view),
                             view.camera.table_from_camera.translation());
    lap("completion", 0, 0);
    if (pv.completion.status != "ok") {
      pv.status = pv.completion.status;
      pv.error = "the symmetry search returned " + pv.completion.status;
    }
    // table_pose centres each footprint on the origin: the turns are about the vertical there.
    for (const auto& o : objects_) pv.base.push_back(synth::table_pose(o.mesh, yaw));
    return pv;
  }

 private:
  std::vector<Object> objects_;
  std::vector<double> orient_;
};

// The YCB-Video frames: every labelled object of every frame is a view; the models are
// YCB-Video's point samples.
class RecordedIcpPlan final : public IcpPlanBase {
 public:
  RecordedIcpPlan(const Params& p, const RunEnv& env) : IcpPlanBase(p, env) {
    const fs::path dir = recorded_dir(p, env);
    if (!fs::is_directory(dir / "frames") || !fs::is_directory(dir / "models"))
      p.fail("recorded.dir", "'" + dir.string() + "' has no frames/ and models/ folders");
    const auto names = io::ycb_video_model_names(dir / "models");
    for (const auto& n : names)
      models_.push_back(make_model(n, io::read_xyz_points(dir / "models" / n / "points.xyz")));
    const auto max_views = static_cast<std::size_t>(p.get_int("recorded.max_views"));
    for (const auto& id : io::ycb_video_frame_ids(dir / "frames")) {
      frames_.push_back(io::read_ycb_video_frame(dir / "frames", id, names));
      for (std::size_t o = 0; o < frames_.back().objects.size(); ++o)
        if (max_views == 0 || views_.size() < max_views) views_.emplace_back(frames_.size() - 1, o);
    }
  }
  std::size_t num_trials() const override { return views_.size(); }
  std::vector<std::string> key_columns() const override { return {"object", "frame"}; }
  std::vector<Cell> trial_key(std::size_t i) const override {
    const auto& f = frames_[views_[i].first];
    return {f.objects[views_[i].second].model, f.id};
  }

 protected:
  PreparedView prepare(std::size_t i, const Lap& lap) const override {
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
    pp.inlier_distance_m = p_.get_double("recorded.table_inlier_m");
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
    lap("segment", 0, 0);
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
    // Table frame: z = the plane's normal (towards the camera), x = the camera's x axis on the
    // plane, origin = the object's centroid dropped onto the plane.
    const Eigen::Vector3d n = plane.normal.normalized();
    Eigen::Vector3d x = Eigen::Vector3d::UnitX() - n.x() * n;
    if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitY() - n.y() * n;
    x.normalize();
    const Eigen::Vector3d y = n.cross(x);
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const auto& q : cam_cloud) centroid += q;
    centroid /= static_cast<double>(cam_cloud.size());
    const Eigen::Vector3d origin = centroid - (n.dot(centroid) + plane.offset) * n;
    Eigen::Isometry3d table_from_camera = Eigen::Isometry3d::Identity();
    table_from_camera.linear().row(0) = x.transpose();
    table_from_camera.linear().row(1) = y.transpose();
    table_from_camera.linear().row(2) = n.transpose();
    table_from_camera.translation() = -(table_from_camera.linear() * origin);
    std::vector<Eigen::Vector3d> cloud;
    for (const auto& q : cam_cloud) cloud.push_back(table_from_camera * q);
    shape::ViewGeometry geom;
    geom.width = f.width, geom.height = f.height;
    geom.fx = f.fx, geom.fy = f.fy, geom.cx = f.cx, geom.cy = f.cy;
    geom.camera_from_table = table_from_camera.inverse();
    geom.depth_m = f.depth_m;
    geom.mask = mask;
    pv.completion = complete(cloud, geom, table_from_camera.translation());
    lap("completion", 0, 0);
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
  std::vector<io::YcbVideoFrame> frames_;
  std::vector<std::pair<std::size_t, std::size_t>> views_;  // (frame, object)
};

// ---- Report.

struct RateCells {
  std::size_t k = 0, n = 0;
  std::vector<Cell> cells() const {
    const Interval ci = wilson_interval(k, n);
    return {static_cast<std::int64_t>(k), static_cast<std::int64_t>(n),
            n ? number_cell(static_cast<double>(k) / static_cast<double>(n)) : Cell{},
            n ? number_cell(ci.low) : Cell{}, n ? number_cell(ci.high) : Cell{}};
  }
};

Aggregation icp_aggregate(const Params& p, const TrialTables& tt) {
  const Table& t = tt.trials;
  Aggregation agg;
  const auto targets = distinct_values(t, "target");
  std::vector<std::string> conditions;
  for (double c : p.get_double_list("init.yaw_deg")) conditions.push_back(condition_label(c));

  // Pose estimation with the identity known: the true model's rows.
  Table pose(std::vector<std::string>{
      "target", "init", "n", "mse_mm2_mean", "ci95_low", "ci95_high", "mse_mm2_median",
      "rot_err_deg_median", "trans_err_mm_mean", "adds_mm_mean", "pose_ok", "pose_n", "rate",
      "rate_ci95_low", "rate_ci95_high", "add_ok", "add_rate"});
  // The strict criterion beside ADD-S's: ADD (the same model point under both poses) under the
  // same fraction of the diagonal, which counts a turn about a symmetry axis as an error.
  const double success = p.get_double("eval.success_adds");
  auto add_ok = [&](std::size_t r) {
    const auto add = t.number(r, "add_m"), diag = t.number(r, "diameter_m");
    return add && diag && *add < success * *diag;
  };
  // The view's column beside the object: the orientation (synthetic) or the frame (recorded).
  const std::string view_col = t.has_column("orientation_deg") ? "orientation_deg" : "frame";
  Table per_orientation(std::vector<std::string>{"target", "init", "object", view_col, "mse_mm2",
                                                 "adds_mm", "rot_err_deg"});
  for (const auto& tg : targets)
    for (const auto& init : conditions) {
      const std::vector<std::pair<std::string, std::string>> w{
          {"target", tg}, {"init", init}, {"true_model", "1"}};
      auto scaled = [&](const std::string& col, double f) {
        auto v = metric_values(t, col, w);
        for (auto& x : v) x *= f;
        return v;
      };
      const Summary mse = summarize(scaled("mse_m2", 1e6));
      if (mse.n == 0) continue;
      const auto ok = metric_values(t, "pose_ok", w);
      RateCells rate;
      rate.n = ok.size();
      for (double v : ok) rate.k += v > 0.5;
      std::vector<Cell> row{tg,
                            init,
                            static_cast<std::int64_t>(mse.n),
                            number_cell(mse.mean),
                            number_cell(mse.ci95_low),
                            number_cell(mse.ci95_high),
                            number_cell(mse.median),
                            number_cell(summarize(metric_values(t, "rot_err_deg", w)).median),
                            number_cell(summarize(scaled("trans_err_m", 1e3)).mean),
                            number_cell(summarize(scaled("adds_m", 1e3)).mean)};
      for (auto& cell : rate.cells()) row.push_back(cell);
      std::int64_t strict = 0;
      for (std::size_t r = 0; r < t.size(); ++r)
        if (t.text(r, "status") == "ok" && t.text(r, "target") == tg && t.text(r, "init") == init &&
            t.text(r, "true_model") == "1")
          strict += add_ok(r);
      row.emplace_back(strict);
      row.push_back(rate.n ? number_cell(static_cast<double>(strict) / rate.n) : Cell{});
      pose.add_row(row);
    }
  for (std::size_t r = 0; r < t.size(); ++r) {
    if (t.text(r, "status") != "ok" || t.text(r, "true_model") != "1" ||
        t.text(r, "init_kind") != "condition")
      continue;
    const auto mse = t.number(r, "mse_m2"), adds = t.number(r, "adds_m");
    per_orientation.add_row({t.text(r, "target"), t.text(r, "init"), t.text(r, "object"),
                             t.text(r, view_col), number_cell(*mse * 1e6), number_cell(*adds * 1e3),
                             number_cell(*t.number(r, "rot_err_deg"))});
  }
  agg.tables.push_back(
      {"pose",
       "Pose estimation with the identity known (the true model), per target and initial pose: "
       "final (weighted) mean squared error [mm^2] (mean, 95% Student-t interval, median), "
       "median rotation error [deg], mean translation error and ADD-S [mm], and the poses with "
       "ADD-S under eval.success_adds of the model's diagonal (count, views, rate, Wilson 95%); "
       "add_ok / add_rate: the same with ADD, which counts turns about a symmetry axis as errors",
       pose});
  agg.tables.push_back({"pose_per_orientation",
                        "Every view's final error [mm^2], ADD-S [mm] and rotation error [deg] "
                        "with the true model (the box plots' data)",
                        per_orientation});

  // Recognition by registration: per (view, target, condition), the model of lowest error.
  struct Decision {
    std::string object, predicted;
  };
  std::map<std::tuple<std::string, std::string, std::string, std::string>, Decision> decisions;
  std::map<std::tuple<std::string, std::string, std::string, std::string>, double> best;
  std::map<std::tuple<std::string, std::string, std::string, std::string>, std::size_t> n_models;
  for (std::size_t r = 0; r < t.size(); ++r) {
    if (t.text(r, "status") != "ok" || t.text(r, "init_kind") != "condition") continue;
    const auto key = std::make_tuple(t.text(r, "object"), t.text(r, view_col), t.text(r, "target"),
                                     t.text(r, "init"));
    const double mse = *t.number(r, "mse_m2");
    ++n_models[key];
    auto it = best.find(key);
    if (it == best.end() || mse < it->second) {  // ties: the earlier model
      best[key] = mse;
      decisions[key] = {t.text(r, "object"), t.text(r, "model")};
    }
  }
  std::size_t max_models = 0;
  for (const auto& [k, n] : n_models) max_models = std::max(max_models, n);
  if (max_models > 1) {
    Table rec(std::vector<std::string>{"init", "target", "correct", "n", "rate", "ci95_low",
                                       "ci95_high", "correct_merged", "n_merged", "rate_merged",
                                       "merged_ci95_low", "merged_ci95_high"});
    std::vector<std::string> layout_cols{"init"};
    for (const auto& tg : targets) layout_cols.push_back(tg);
    Table layout(layout_cols);
    Table confusion(
        std::vector<std::string>{"target", "init", "true_object", "predicted", "count"});
    Table f1(std::vector<std::string>{"target", "init", "class", "support", "predicted",
                                      "precision", "recall", "f1"});
    Table mcnemar(std::vector<std::string>{"init", "a", "b", "only_a", "only_b", "p_value"});
    std::map<std::pair<std::string, std::string>, std::map<std::pair<std::string, std::string>,
                                                           bool>>
        merged_correct;  // (init, target) -> (object, orientation) -> correct
    for (const auto& init : conditions) {
      std::vector<Cell> layout_row{init};
      for (const auto& tg : targets) {
        RateCells plain, merged;
        std::map<std::pair<std::string, std::string>, std::int64_t> counts;
        std::map<std::string, std::array<std::int64_t, 3>> cls;  // tp, support, predicted
        for (const auto& [key, d] : decisions) {
          if (std::get<2>(key) != tg || std::get<3>(key) != init) continue;
          ++plain.n, ++merged.n;
          plain.k += d.predicted == d.object;
          const bool mc = merged_name(d.predicted) == merged_name(d.object);
          merged.k += mc;
          merged_correct[{init, tg}][{std::get<0>(key), std::get<1>(key)}] = mc;
          ++counts[{d.object, d.predicted}];
          auto& a = cls[merged_name(d.object)];
          ++a[1];
          a[0] += mc;
          ++cls[merged_name(d.predicted)][2];
        }
        if (plain.n == 0) {
          layout_row.emplace_back(Cell{});
          continue;
        }
        std::vector<Cell> row{init, tg};
        for (auto& c : plain.cells()) row.push_back(c);
        for (auto& c : merged.cells()) row.push_back(c);
        rec.add_row(row);
        layout_row.push_back(
            number_cell(static_cast<double>(merged.k) / static_cast<double>(merged.n)));
        for (const auto& [pair, count] : counts)
          confusion.add_row({tg, init, pair.first, pair.second, count});
        for (const auto& [name, a] : cls) {
          const double prec = a[2] ? static_cast<double>(a[0]) / a[2] : NAN;
          const double recall = a[1] ? static_cast<double>(a[0]) / a[1] : NAN;
          const double f = (a[0] > 0) ? 2 * prec * recall / (prec + recall) : 0.0;
          f1.add_row({tg, init, name, a[1], a[2], a[2] ? number_cell(prec) : Cell{},
                      a[1] ? number_cell(recall) : Cell{}, a[1] ? number_cell(f) : Cell{}});
        }
      }
      layout.add_row(layout_row);
      for (std::size_t x = 0; x < targets.size(); ++x)
        for (std::size_t y = x + 1; y < targets.size(); ++y) {
          const auto& a = merged_correct[{init, targets[x]}];
          const auto& b = merged_correct[{init, targets[y]}];
          std::size_t only_a = 0, only_b = 0;
          for (const auto& [view, ca] : a) {
            const auto it = b.find(view);
            if (it == b.end()) continue;
            only_a += ca && !it->second;
            only_b += !ca && it->second;
          }
          mcnemar.add_row({init, targets[x], targets[y], static_cast<std::int64_t>(only_a),
                           static_cast<std::int64_t>(only_b),
                           number_cell(mcnemar_exact(only_a, only_b))});
        }
    }
    agg.tables.push_back(
        {"recognition",
         "Recognition by registration (eq. 7.6: the model of lowest final error), per initial "
         "pose and target: views recognised, views, rate and Wilson 95% interval; `merged` "
         "counts an object and its lying variant as one",
         rec});
    agg.tables.push_back({"recognition_table",
                          "Recognition rate, an object and its lying variant counted as one "
                          "(thesis table 7.1 layout: rows = initial pose, columns = target)",
                          layout});
    agg.tables.push_back({"confusion",
                          "Confusion counts per target and initial pose: true object, "
                          "recognised model",
                          confusion});
    agg.tables.push_back({"f1",
                          "Per class (lying variants merged): views of the class (support), "
                          "views recognised as it, precision, recall and F1",
                          f1});
    agg.tables.push_back({"paired_tests",
                          "Exact McNemar tests between targets on the same views (merged "
                          "recognition): views only a got right, only b, two-sided p",
                          mcnemar});
    for (const auto& init : conditions) {
      nlohmann::json f{{"kind", "confusion"},
                       {"table", "tables/confusion.csv"},
                       {"facet", "target"},
                       {"filter", {{"init", init}}},
                       {"title", "Recognition by registration, initial pose " + init}};
      agg.figures.push_back({file_stem("confusion_" + init),
                             "Confusion matrices (rows: true object, columns: recognised "
                             "model; colour: share of the row) per target, initial pose " +
                                 init + ".",
                             f.dump()});
    }
  }

  // The convergence basin of the true model, by either criterion.
  Table basin(std::vector<std::string>{"criterion", "target", "yaw_deg", "shift_m", "ok", "n",
                                       "mean", "ci95_low", "ci95_high", "adds_mm_median",
                                       "rot_err_deg_median"});
  {
    struct BasinCell {
      RateCells adds, add;
      std::vector<double> adds_mm, rot_deg;
    };
    std::map<std::tuple<std::string, double, double>, BasinCell> cells;
    std::vector<std::tuple<std::string, double, double>> order;
    for (std::size_t r = 0; r < t.size(); ++r) {
      if (t.text(r, "status") != "ok" || t.text(r, "init_kind") != "sweep") continue;
      const auto key = std::make_tuple(t.text(r, "target"), *t.number(r, "init_yaw_deg"),
                                       *t.number(r, "init_shift_m"));
      if (!cells.count(key)) order.push_back(key);
      BasinCell& cell = cells[key];
      ++cell.adds.n, ++cell.add.n;
      cell.adds.k += *t.number(r, "pose_ok") > 0.5;
      cell.add.k += add_ok(r);
      cell.adds_mm.push_back(*t.number(r, "adds_m") * 1e3);
      cell.rot_deg.push_back(*t.number(r, "rot_err_deg"));
    }
    // In the order of `targets`, then yaw, then shift.
    auto rank = [&](const std::string& tg) {
      return std::find(targets.begin(), targets.end(), tg) - targets.begin();
    };
    std::sort(order.begin(), order.end(), [&](const auto& a, const auto& b) {
      return std::make_tuple(rank(std::get<0>(a)), std::get<1>(a), std::get<2>(a)) <
             std::make_tuple(rank(std::get<0>(b)), std::get<1>(b), std::get<2>(b));
    });
    for (const char* criterion : {"ADD-S", "ADD"})
      for (const auto& key : order) {
        const BasinCell& cell = cells[key];
        std::vector<Cell> row{std::string(criterion), std::get<0>(key),
                              number_cell(std::get<1>(key)), number_cell(std::get<2>(key))};
        for (auto& c : (std::string(criterion) == "ADD" ? cell.add : cell.adds).cells())
          row.push_back(c);
        row.push_back(number_cell(summarize(cell.adds_mm).median));
        row.push_back(number_cell(summarize(cell.rot_deg).median));
        basin.add_row(row);
      }
    if (!order.empty()) {
      agg.tables.push_back(
          {"basin",
           "Convergence basin: the true model registered from the true pose turned by yaw_deg "
           "and shifted by shift_m; poses correct by ADD-S (indifferent to symmetries) or by ADD "
           "under eval.success_adds of the model's diagonal (count, views, rate `mean` with "
           "Wilson 95% interval); the median ADD-S [mm] and rotation error [deg] (meaningless "
           "about a symmetry axis)",
           basin});
      for (const char* criterion : {"ADD-S", "ADD"})
        for (double shift :
             p.get_bool("sweep.run") ? p.get_double_list("sweep.shift_m") : std::vector<double>{}) {
          nlohmann::json f{
              {"kind", "bar_ci"},
              {"table", "tables/basin.csv"},
              {"group", "yaw_deg"},
              {"hue", "target"},
              {"filter", {{"criterion", criterion}, {"shift_m", number_text(shift)}}},
              {"title", std::string("Correct poses (") + criterion +
                            ") by initial yaw offset, shift " + number_text(shift) + " m"},
              {"ylabel", "share of views with a correct pose"}};
          agg.figures.push_back(
              {file_stem(std::string("basin_") +
                         (std::string(criterion) == "ADD" ? "add" : "adds") + "_shift_" +
                         number_text(shift)),
               std::string("Share of views whose true model converged to a correct pose (") +
                   criterion +
                   "), per initial yaw offset, with Wilson 95% intervals; initial "
                   "shift " +
                   number_text(shift) + " m.",
               f.dump()});
        }
    }
  }

  // Time per registration and per correspondence (wall clock: not deterministic).
  Table timing(std::vector<std::string>{"target", "registrations", "seconds", "ms_per_registration",
                                        "queries", "us_per_query"});
  for (const auto& tg : targets) {
    double secs = 0, regs = 0, queries = 0;
    for (std::size_t r = 0; r < tt.timings.size(); ++r) {
      if (tt.timings.text(r, "stage") != "icp_" + tg) continue;
      secs += tt.timings.number(r, "seconds").value_or(0);
      regs += tt.timings.number(r, "registrations").value_or(0);
      queries += tt.timings.number(r, "queries").value_or(0);
    }
    if (regs == 0) continue;
    timing.add_row({tg, number_cell(regs), number_cell(secs), number_cell(1e3 * secs / regs),
                    number_cell(queries), number_cell(1e6 * secs / queries)});
  }
  agg.tables.push_back({"registration_time",
                        "Wall time per registration [ms] and per closest-point query [us] "
                        "(one thread per trial), per target",
                        timing, false});
  agg.tables.push_back({"timing", "Wall time per stage and view [s]",
                        detail::stage_timing_table(tt.timings), false});

  for (const auto& init : conditions) {
    nlohmann::json f{{"kind", "box"},
                     {"table", "tables/pose_per_orientation.csv"},
                     {"value", "mse_mm2"},
                     {"group", view_col},
                     {"hue", "target"},
                     {"filter", {{"init", init}}},
                     {"title", "Final registration error, true model, initial pose " + init},
                     {"ylabel", "(weighted) mean squared error [mm^2]"}};
    agg.figures.push_back({file_stem("pose_error_" + init),
                           "Final (weighted) mean squared error of the true model per "
                           "orientation and target, initial pose " +
                               init + ".",
                           f.dump()});
  }
  agg.notes_markdown =
      "Each object stands (or lies) on the table in every orientation and is seen by study "
      "5's stereo camera; the view is completed by the symmetry search. Targets: `original` "
      "is the view's cloud after outlier removal, `completed` adds the mirrored points, "
      "`weighted` is the completed cloud with every point weighted by its plausibility "
      "(originals: symmetry.plaus_max) in weighted ICP. Every data point is paired with its "
      "closest model point, so the error (eq. 7.3) is over the target's points. Models are "
      "uniform samples of the true meshes; a model's initial pose is its own table pose at "
      "the view's orientation, turned about the vertical by the condition's angle. "
      "Recognition picks the model of lowest final error; with the weighted target that is "
      "the weighted error.";
  return agg;
}

class IcpRecognitionStudy final : public Study {
 public:
  std::string name() const override { return "icp-recognition"; }
  std::string title() const override {
    return "ICP and weighted ICP of known models to partial and completed clouds: pose and "
           "recognition";
  }
  ParamSchema schema() const override { return icp_schema(); }
  std::unique_ptr<StudyPlan> plan(const Params& p, const RunEnv& env) const override {
    if (p.get_string("source") == "recorded") return std::make_unique<RecordedIcpPlan>(p, env);
    return std::make_unique<SyntheticIcpPlan>(p, env, detail::load_objects(p, env));
  }
  Aggregation aggregate(const Params& p, const TrialTables& t) const override {
    return icp_aggregate(p, t);
  }
};

}  // namespace

std::unique_ptr<Study> make_icp_recognition_study() {
  return std::make_unique<IcpRecognitionStudy>();
}

}  // namespace tabletop::studies
