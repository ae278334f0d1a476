// Study 3 (thesis ch. 4.2): a table-top height map from stereo (and recognition), fused per cell,
// predicted by GP regression (subset of data by confidence or uniformly, subset of regressors,
// FITC, a compact-support GP on a sparse Cholesky) against nearest, natural-neighbour and
// trivial interpolation.
#include "tabletop/studies/height_maps.hpp"

#include "recorded/recorded_scenes.hpp"
#include "study_util.hpp"
#include "table_query.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tabletop/core/error.hpp"
#include "tabletop/core/regression_metrics.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/core/stats.hpp"
#include "tabletop/gp/compact_kernel.hpp"
#include "tabletop/gp/grid_regression.hpp"
#include "tabletop/gp/regression.hpp"
#include "tabletop/gp/sparse_regression.hpp"
#include "tabletop/io/pcd.hpp"
#include "tabletop/maps/cloud_grid.hpp"
#include "tabletop/maps/height_map.hpp"
#include "tabletop/maps/interpolation.hpp"
#include "tabletop/maps/kalman_height.hpp"
#include "tabletop/maps/recognition_sensor.hpp"
#include "tabletop/maps/training_samples.hpp"
#include "tabletop/segment/support_plane.hpp"
#include "tabletop/synth/scene3d.hpp"
#include "tabletop/synth/stereo_camera.hpp"

namespace tabletop::studies {
namespace {

using detail::distinct_values;
using detail::metric_values;

using detail::Clock;
using detail::seconds_since;

const std::vector<std::string> kMethods{"sod_confidence", "sod_uniform", "sr",
                                        "fitc",           "fitc_grid",   "compact",
                                        "nearest",        "natural",     "trivial"};

ParamSchema height_schema() {
  ParamSchema s;
  s.add_choice("source", "synthetic", {"synthetic", "recorded"},
               "Synthetic table tops, or recorded clouds scored on held-out observed cells.");
  s.add_int("scenes", 50, 1, 100000, "Number of synthetic scenes.").only_if("source", "synthetic");
  s.add_double("scene.table_size_m", 1.0, 0.1, 10.0, "Side of the square table [m].")
      .only_if("source", "synthetic");
  s.add_int("scene.objects", 10, 0, 100,
            "Objects per scene (boxes and cylinders, overlaps allowed).")
      .only_if("source", "synthetic");
  s.add_double("scene.p_cylinder", 0.5, 0.0, 1.0, "Probability that an object is a cylinder.")
      .only_if("source", "synthetic");
  s.add_int_list("grid.resolutions", {250, 500}, 8, 2000, "Cells per side of the height map.")
      .only_if("source", "synthetic");
  s.add_int("camera.observations", 3, 1, 20,
            "Stereo observations per scene, each fixating a random object.")
      .only_if("source", "synthetic");
  s.add_double("camera.baseline_m", 0.09, 0.01, 1.0, "Stereo baseline [m].")
      .only_if("source", "synthetic");
  s.add_double("camera.disparity_noise_px", 0.3, 0.0, 10.0,
               "Std of the Gaussian disparity noise [px].")
      .only_if("source", "synthetic");
  s.add_int("camera.cloud_stride", 1, 1, 64,
            "Use every k-th pixel of each depth image (in both directions). 1 is the protocol's "
            "dense stereo; larger strides are for speed, and leave most surface voxels hit once "
            "(one hit, log-odds 0.85, does not pass l_occ = 0.85).")
      .only_if("source", "synthetic");
  s.add_double("votes.l_free", -0.4, -10.0, 0.0, "Voxel log-odds below this vote free (-1).");
  s.add_double("votes.l_occ", 0.85, 0.0, 10.0, "Voxel log-odds above this vote occupied (+1).");
  s.add_double("votes.max_height_m", 0.4, 0.05, 5.0, "Top of the voxel columns [m].");
  s.add_choice("votes.backend", "dense", {"dense", "octomap"},
               "Voxel log-odds: OctoMap's insertPointCloud update applied to a dense block over "
               "the voted columns (identical leaves, much faster), or the OctoMap octree itself.");
  s.add_double("fusion.sigma1_m", 0.01, 1e-4, 1.0,
               "Stereo height std at cost 1 (R1 = c sigma1^2) [m].");
  s.add_choice_list("fusion.recognition", {"without", "with"}, {"without", "with"},
                    "Fuse the recognition virtual sensor (RANSAC pose of each fixated object, "
                    "known shape) or not.")
      .only_if("source", "synthetic");
  s.add_double("fusion.sigma2_m", 0.01, 1e-4, 1.0,
               "Recognition height std scale (R2 = sqrt(p (1 - p)) sigma2^2) [m].")
      .only_if("source", "synthetic");
  s.add_double("fusion.footprint_sigma_m", 0.005, 1e-4, 0.1,
               "Std of the recognition footprint's blur (point and pose errors) [m].")
      .only_if("source", "synthetic");
  s.add_double("fusion.occupied_height_m", 0.01, 0.0, 1.0,
               "A fused height above this counts as occupied for sampling [m].");
  s.add_choice_list("gp.methods", kMethods, kMethods, "Predictors to compare.");
  s.add_int("gp.free_samples", 600, 1, 100000, "Free (table) cells in the training subset.");
  s.add_int("gp.occupied_samples", 400, 1, 100000, "Occupied cells in the training subset.");
  s.add_double("gp.init.length_scale_m", 0.05, 1e-4, 10.0, "Initial SE length scale [m].");
  s.add_double("gp.init.signal_std_m", 0.1, 1e-4, 10.0, "Initial SE signal std [m].");
  s.add_double("gp.init.noise_std_m", 0.01, 1e-5, 1.0, "Initial noise std [m].");
  s.add_int("gp.max_iterations", 50, 1, 10000, "L-BFGS iterations of the hyperparameter fit.");
  s.add_double("gp.compact_support_factor", 3.0, 0.5, 20.0,
               "Support radius of the compact kernel in learned SE length scales.");
  s.add_double("gp.grid_spacing", 1.0, 0.1, 10.0,
               "fitc_grid: spacing of the inducing grid in learned SE length scales.");
  s.add_int("gp.grid_max_per_axis", 50, 2, 128,
            "fitc_grid: at most this many inducing inputs per axis (the grid has its square).");
  s.add_bool("gp.compact_variance", true,
             "Compute the compact GP's predictive variance (slow on large maps).");
  s.add_int("eval.example_scene", 0, 0, 100000, "Scene of the example figure.")
      .only_if("source", "synthetic");
  s.add_string("recorded.dir", "mosd/learn",
               "Folder of PCD files (relative paths are under the data root).")
      .only_if("source", "recorded");
  s.add_int("recorded.max_scenes", 5, 0, 100000,
            "Use only the first N files (natural order); 0: all.")
      .only_if("source", "recorded");
  s.add_string("recorded.file", "", "Use only this file of the folder (empty: every file).")
      .only_if("source", "recorded");
  s.add_double("recorded.cell_size_m", 0.005, 0.001, 0.1, "Height-map cell edge [m].")
      .only_if("source", "recorded");
  s.add_int("recorded.folds", 5, 2, 50, "k of the k-fold evaluation over the observed cells.")
      .only_if("source", "recorded");
  s.add_double("recorded.plane_inlier_distance_m", 0.01, 1e-4, 0.2,
               "RANSAC inlier distance of the table plane [m].")
      .only_if("source", "recorded");

  return s;
}

// ---- One scene: render, fuse, and the observed set.
struct FusedMap {
  int cols = 0, rows = 0;
  double cell_m = 0;
  std::vector<double> truth, mean, variance;
  std::vector<std::uint8_t> known;
};

FusedMap sense_and_fuse(const Params& p, std::uint64_t seed, std::size_t scene_index,
                        int resolution, bool recognition) {
  Rng rng = Rng::derive(seed, "height-maps/scene", scene_index);
  synth::Scene3DParams sp;
  sp.table_size_x_m = sp.table_size_y_m = p.get_double("scene.table_size_m");
  sp.objects = static_cast<int>(p.get_int("scene.objects"));
  sp.p_cylinder = p.get_double("scene.p_cylinder");
  const synth::Scene3D scene = synth::generate_scene3d(sp, rng);
  synth::StereoParams stereo;
  stereo.baseline_m = p.get_double("camera.baseline_m");
  stereo.disparity_noise_px = p.get_double("camera.disparity_noise_px");
  const Eigen::Vector3d head = synth::default_head_position(sp);
  std::vector<maps::Cloud> clouds;
  std::vector<std::pair<const synth::Object3D*, std::vector<Eigen::Vector2d>>> fixated;
  for (std::int64_t o = 0; o < p.get_int("camera.observations"); ++o) {
    Eigen::Vector3d target(0.5 * sp.table_size_x_m, 0.5 * sp.table_size_y_m, 0.0);
    const synth::Object3D* looked_at = nullptr;
    if (!scene.objects.empty()) {
      const auto& obj = scene.objects[rng.uniform_index(scene.objects.size())];
      looked_at = &obj;
      const Eigen::Vector2d c =
          obj.kind == synth::Object3D::Kind::kBox ? obj.box.center_xy : obj.cylinder.center_xy;
      target = Eigen::Vector3d(c.x(), c.y(), 0.5 * obj.top_height_m());
    }
    const synth::CameraPose pose = synth::head_pose_fixating(head, target);
    const synth::DepthImage depth = synth::render_depth(scene, pose, stereo, &rng);
    const synth::Cloud3D cloud = synth::to_table_cloud(
        depth, pose, stereo.intrinsics, static_cast<int>(p.get_int("camera.cloud_stride")));
    clouds.push_back({cloud.points, cloud.sensor_origin});
    if (looked_at) {
      // Segmentation and recognition are taken as given (the renderer's object ids and the
      // scene's dimensions stand for the thesis's database); the pose is estimated from the
      // object's points projected onto the table.
      std::vector<Eigen::Vector2d> pts;
      for (std::size_t k = 0; k < cloud.points.size(); ++k)
        if (cloud.object_id[k] == looked_at->id)
          pts.emplace_back(cloud.points[k].x(), cloud.points[k].y());
      fixated.emplace_back(looked_at, std::move(pts));
    }
  }
  maps::HeightGridSpec spec;
  spec.cols = spec.rows = resolution;
  spec.size_x_m = spec.size_y_m = sp.table_size_x_m;
  maps::VoxelVoteParams vp;
  vp.resolution_m = sp.table_size_x_m / resolution;
  vp.l_free = p.get_double("votes.l_free");
  vp.l_occ = p.get_double("votes.l_occ");
  vp.max_height_m = p.get_double("votes.max_height_m");
  vp.backend = p.get_string("votes.backend") == "octomap" ? maps::VoxelBackend::kOctoMap
                                                          : maps::VoxelBackend::kDense;
  const maps::HeightMeasurement hm = maps::heights_from_clouds(clouds, spec, vp);
  maps::HeightFusion fusion(resolution, resolution);
  const double sigma1 = p.get_double("fusion.sigma1_m");
  const double floor = 0.25 * vp.resolution_m * vp.resolution_m;
  for (std::size_t c = 0; c < hm.measured.size(); ++c)
    if (hm.measured[c])
      fusion.update(c, hm.height_m[c], maps::stereo_variance(hm.cost[c], sigma1, floor));
  if (recognition) {
    maps::FootprintParams fp;
    fp.sigma_along_m = fp.sigma_across_m = p.get_double("fusion.footprint_sigma_m");
    for (std::size_t k = 0; k < fixated.size(); ++k) {
      const synth::Object3D& obj = *fixated[k].first;
      const maps::KnownShape shape =
          obj.kind == synth::Object3D::Kind::kBox
              ? maps::KnownShape::box(obj.box.size_m.x(), obj.box.size_m.y(), obj.box.size_m.z())
              : maps::KnownShape::cylinder(obj.cylinder.radius_m, obj.cylinder.height_m);
      maps::RansacParams rp;
      rp.seed = mix64(seed ^ mix64(scene_index * 131 + k));
      const maps::PoseEstimate2D pose = maps::fit_shape(fixated[k].second, shape, rp);
      if (!pose.ok) continue;  // too few of the object's points in view: no measurement
      const maps::RecognitionMeasurement rm =
          maps::recognition_heights(pose, shape, spec, fp, p.get_double("fusion.sigma2_m"), floor);
      for (std::size_t j = 0; j < rm.cells.size(); ++j)
        fusion.update(rm.cells[j], rm.height_m[j], rm.variance_m2[j]);
    }
  }
  FusedMap m;
  m.cols = m.rows = resolution;
  m.cell_m = vp.resolution_m;
  m.truth = synth::height_map(scene, resolution, resolution);
  m.known = fusion.known_mask();
  m.mean.assign(m.truth.size(), NAN);
  m.variance.assign(m.truth.size(), NAN);
  for (std::size_t c = 0; c < m.truth.size(); ++c)
    if (m.known[c]) m.mean[c] = fusion.mean(c), m.variance[c] = fusion.variance(c);
  return m;
}

Eigen::MatrixXd cell_centres(const FusedMap& m, const std::vector<std::size_t>& cells) {
  Eigen::MatrixXd x(static_cast<Eigen::Index>(cells.size()), 2);
  for (std::size_t k = 0; k < cells.size(); ++k)
    x.row(static_cast<Eigen::Index>(k))
        << (static_cast<double>(cells[k] % m.cols) + 0.5) * m.cell_m,
        (static_cast<double>(cells[k] / m.cols) + 0.5) * m.cell_m;
  return x;
}

// Training subset: free and occupied cells drawn separately, by confidence (weight 1 / P_i) or
// uniformly.
std::vector<std::size_t> draw_subset(const Params& p, const FusedMap& m,
                                     const std::vector<std::size_t>& observed, bool by_confidence,
                                     Rng& rng) {
  const double occ_h = p.get_double("fusion.occupied_height_m");
  std::vector<double> w_free(observed.size(), 0.0), w_occ(observed.size(), 0.0);
  for (std::size_t k = 0; k < observed.size(); ++k) {
    const std::size_t c = observed[k];
    (m.mean[c] > occ_h ? w_occ : w_free)[k] = 1.0 / m.variance[c];
  }
  auto free = maps::sample_without_replacement(
      w_free, static_cast<std::size_t>(p.get_int("gp.free_samples")), rng, by_confidence);
  auto occ = maps::sample_without_replacement(
      w_occ, static_cast<std::size_t>(p.get_int("gp.occupied_samples")), rng, by_confidence);
  std::vector<std::size_t> out;
  for (auto k : occ) out.push_back(observed[k]);
  for (auto k : free) out.push_back(observed[k]);
  return out;
}

// An SE GP regressor with hyperparameters learned (exact GP) on the fused heights of `cells`;
// `x` receives the cells' centres.
std::unique_ptr<gp::GpRegressor> fit_subset_gp(const Params& p, const FusedMap& m,
                                               const std::vector<std::size_t>& cells,
                                               Eigen::MatrixXd& x) {
  gp::KernelInit init;
  init.length_scale = p.get_double("gp.init.length_scale_m");
  init.signal_std = p.get_double("gp.init.signal_std_m");
  auto gpr = std::make_unique<gp::GpRegressor>(gp::make_kernel("SE", 2, init),
                                               p.get_double("gp.init.noise_std_m"));
  x = cell_centres(m, cells);
  Eigen::VectorXd y(static_cast<Eigen::Index>(cells.size()));
  for (std::size_t k = 0; k < cells.size(); ++k) y(static_cast<Eigen::Index>(k)) = m.mean[cells[k]];
  gp::HyperFitOptions o;
  o.max_iterations = static_cast<int>(p.get_int("gp.max_iterations"));
  gpr->fit(x, y, o);
  return gpr;
}

// FITC with inducing inputs on a regular grid over the whole map (Kronecker structure) and the SE
// hyperparameters of `se`: mean and variance of f at every cell of the map.
gp::GridGpResult grid_fitc(const Params& p, const FusedMap& m, const gp::GpRegressor& se,
                           const std::vector<std::size_t>& cells, const Eigen::VectorXd& y) {
  const double ell = std::exp(se.kernel().params()(0));
  const auto axis = [&](int n) {
    Eigen::VectorXd a(n);
    for (int i = 0; i < n; ++i) a(i) = (i + 0.5) * m.cell_m;
    return a;
  };
  const auto inducing = [&](int n) {
    const double extent = n * m.cell_m;
    const double wanted = std::ceil(extent / (p.get_double("gp.grid_spacing") * ell));
    const int g = static_cast<int>(
        std::clamp(wanted, 2.0, static_cast<double>(p.get_int("gp.grid_max_per_axis"))));
    return gp::inducing_axis(0.0, extent, g);
  };
  const gp::GridSeParams params{.length_scale_x = ell,
                                .length_scale_y = ell,
                                .signal_std = std::exp(se.kernel().params()(1)),
                                .noise_std = se.noise_std()};
  return gp::grid_gp_regression(params, gp::GridApproximation::kFitc, axis(m.cols), axis(m.rows),
                                cells, y, inducing(m.cols), inducing(m.rows));
}

// The compact kernel of the sparse exact GP: support a multiple of the learned SE length
// scale, the SE fit's signal std.
std::unique_ptr<gp::CompactKernel> compact_kernel_from(const Params& p, const gp::GpRegressor& se) {
  gp::KernelInit init;
  init.length_scale = p.get_double("gp.compact_support_factor") * std::exp(se.kernel().params()(0));
  init.signal_std = std::exp(se.kernel().params()(1));
  return gp::make_compact_kernel(2, 2, init);
}

struct MethodResult {
  std::vector<double> mean, variance;  // over all cells (NaN where not predicted)
  std::string status = "ok", message;
  double seconds = 0;
  std::vector<Cell> extra;  // learned hyperparameters etc.
};

class HeightPlan final : public StudyPlan {
 public:
  HeightPlan(const Params& p, const RunEnv& env)
      : p_(p),
        seed_(env.seed),
        res_(p.get_int_list("grid.resolutions")),
        methods_(p.get_string_list("gp.methods")),
        recog_(p.get_string_list("fusion.recognition")) {}
  std::size_t num_trials() const override {
    return static_cast<std::size_t>(p_.get_int("scenes")) * res_.size() * recog_.size();
  }
  std::vector<std::string> key_columns() const override {
    return {"scene", "resolution", "recognition"};
  }
  std::vector<Cell> trial_key(std::size_t i) const override {
    const auto [s, r, g] = split(i);
    return {static_cast<std::int64_t>(s), res_[r], recog_[g]};
  }
  std::vector<std::string> inner_key_columns() const override { return {"method"}; }
  std::vector<std::string> result_columns() const override {
    return {"method_status",
            "n_cells",
            "n_observed",
            "n_train",
            "coverage",
            "smse_obs_truth",
            "smse_pred_obs",
            "smse_pred_truth_observed",
            "smse_pred_truth_all",
            "msll_all",
            "msll_observed",
            "log_ell",
            "log_sf",
            "log_noise"};
  }
  std::vector<std::string> timing_columns() const override { return {"method", "predict_s"}; }

  TrialOutput run_trial(std::size_t i) const override {
    const auto [s, r_index, g] = split(i);
    const int res = static_cast<int>(res_[r_index]);
    const FusedMap m = sense_and_fuse(p_, seed_, s, res, recog_[g] == "with");
    std::vector<std::size_t> observed;
    for (std::size_t c = 0; c < m.known.size(); ++c)
      if (m.known[c]) observed.push_back(c);
    std::vector<std::size_t> all(m.truth.size());
    for (std::size_t c = 0; c < all.size(); ++c) all[c] = c;
    const Eigen::MatrixXd x_all = cell_centres(m, all);
    const Eigen::MatrixXd x_obs = cell_centres(m, observed);
    Eigen::VectorXd y_obs(static_cast<Eigen::Index>(observed.size()));
    for (std::size_t k = 0; k < observed.size(); ++k)
      y_obs(static_cast<Eigen::Index>(k)) = m.mean[observed[k]];

    Rng rng_c = Rng::derive(seed_, "height-maps/confidence", s, static_cast<std::uint64_t>(res));
    Rng rng_u = Rng::derive(seed_, "height-maps/uniform", s, static_cast<std::uint64_t>(res));
    const std::vector<std::size_t> sub_c = draw_subset(p_, m, observed, true, rng_c);
    const std::vector<std::size_t> sub_u = draw_subset(p_, m, observed, false, rng_u);

    // Hyperparameters: learned by exact GP on each subset; SR, FITC and the compact GP reuse
    // those of the confidence subset (the uniform subset's GP is fitted when asked for).
    std::unique_ptr<gp::GpRegressor> gp_c, gp_u;
    Eigen::MatrixXd xs_c;
    const bool any_gp = std::any_of(methods_.begin(), methods_.end(), [](const std::string& mm) {
      return mm != "nearest" && mm != "natural" && mm != "trivial";
    });
    double fit_s_c = 0;  // the shared fit counts in the time of every method that uses it
    if (any_gp && !sub_c.empty()) {
      const auto t_fit = Clock::now();
      gp_c = fit_subset_gp(p_, m, sub_c, xs_c);
      fit_s_c = seconds_since(t_fit);
    }

    TrialOutput out;
    const MeanVariance train =
        mean_and_variance(std::vector<double>(y_obs.data(), y_obs.data() + y_obs.size()));
    std::vector<std::uint8_t> obs_mask(m.truth.size(), 0);
    for (auto c : observed) obs_mask[c] = 1;
    const double smse_obs_truth = smse(m.truth, m.mean, obs_mask);
    std::vector<std::pair<std::string, std::vector<double>>> example;
    for (const auto& method : methods_) {
      MethodResult r;
      const auto t0 = Clock::now();
      try {
        r = predict(method, m, x_all, observed, x_obs, y_obs, sub_u, gp_c.get(), xs_c, gp_u);
      } catch (const std::exception& e) {
        r.status = "error";
        r.message = e.what();
      }
      r.seconds = seconds_since(t0);
      const bool is_gp = method != "nearest" && method != "natural" && method != "trivial";
      if (is_gp && method != "sod_uniform") r.seconds += fit_s_c;
      const gp::GpRegressor* hyp = method == "sod_uniform" ? gp_u.get() : gp_c.get();
      std::size_t predicted = 0;
      std::vector<double> var_noisy(m.truth.size(), NAN);
      for (std::size_t c = 0; c < r.mean.size(); ++c) {
        predicted += std::isfinite(r.mean[c]);
        if (is_gp && hyp && c < r.variance.size() && std::isfinite(r.variance[c]))
          var_noisy[c] = r.variance[c] + hyp->noise_std() * hyp->noise_std();
      }
      const bool ok = r.status == "ok" && r.mean.size() == m.truth.size();
      const bool has_var = ok && is_gp && hyp && r.variance.size() == m.truth.size();
      auto msll_or_empty = [&](const std::vector<std::uint8_t>& mask) -> Cell {
        if (!has_var || !(train.variance > 0)) return {};
        return number_cell(msll(m.truth, r.mean, var_noisy, train.mean, train.variance, mask));
      };
      std::vector<Cell> row{
          method,
          r.status + (r.message.empty() ? "" : ": " + r.message),
          static_cast<std::int64_t>(m.truth.size()),
          static_cast<std::int64_t>(observed.size()),
          static_cast<std::int64_t>(method == "sod_uniform" ? sub_u.size() : sub_c.size()),
          ok ? number_cell(static_cast<double>(predicted) / m.truth.size()) : Cell{},
          number_cell(smse_obs_truth),
          ok ? number_cell(smse(m.mean, r.mean, obs_mask)) : Cell{},
          ok ? number_cell(smse(m.truth, r.mean, obs_mask)) : Cell{},
          ok ? number_cell(smse(m.truth, r.mean)) : Cell{},
          msll_or_empty({}),
          msll_or_empty(obs_mask)};
      if (is_gp && hyp) {
        row.push_back(number_cell(hyp->kernel().params()(0)));
        row.push_back(number_cell(hyp->kernel().params()(1)));
        row.push_back(number_cell(std::log(hyp->noise_std())));
      } else {
        row.resize(row.size() + 3);
      }
      out.rows.push_back(std::move(row));
      out.timing_rows.push_back({method, r.seconds});
      if (ok) example.emplace_back(method, std::move(r.mean));
    }
    if (static_cast<std::int64_t>(s) == p_.get_int("eval.example_scene") && res == res_.front() &&
        recog_[g] == recog_.back())
      out.artifacts["example/example_map.csv"] = example_table(m, example).to_csv();
    return out;
  }

 private:
  // Every cell of the example scene: truth, fused map, its variance, and each method's mean.
  static Table example_table(
      const FusedMap& m, const std::vector<std::pair<std::string, std::vector<double>>>& preds) {
    std::vector<std::string> cols{"w", "v", "truth", "fused", "fused_variance", "known"};
    for (const auto& [name, v] : preds) cols.push_back("pred_" + name);
    Table t(cols);
    for (std::size_t c = 0; c < m.truth.size(); ++c) {
      std::vector<Cell> row{static_cast<std::int64_t>(c % m.cols),
                            static_cast<std::int64_t>(c / m.cols),
                            m.truth[c],
                            number_cell(m.mean[c]),
                            number_cell(m.variance[c]),
                            static_cast<std::int64_t>(m.known[c])};
      for (const auto& [name, v] : preds) row.push_back(number_cell(v[c]));
      t.add_row(std::move(row));
    }
    return t;
  }

  MethodResult predict(const std::string& method, const FusedMap& m, const Eigen::MatrixXd& x_all,
                       const std::vector<std::size_t>& observed, const Eigen::MatrixXd& x_obs,
                       const Eigen::VectorXd& y_obs, const std::vector<std::size_t>& sub_u,
                       const gp::GpRegressor* gp_c, const Eigen::MatrixXd& xs_c,
                       std::unique_ptr<gp::GpRegressor>& gp_u) const {
    MethodResult r;
    auto from = [&](const gp::RegressionPrediction& pr) {
      r.mean.assign(pr.mean.data(), pr.mean.data() + pr.mean.size());
      r.variance.assign(pr.variance.data(), pr.variance.data() + pr.variance.size());
    };
    if (method == "nearest" || method == "natural" || method == "trivial") {
      const maps::Interpolated in =
          method == "nearest"   ? maps::interpolate_nearest(x_obs, y_obs, x_all)
          : method == "natural" ? maps::interpolate_natural_neighbor(x_obs, y_obs, x_all)
                                : maps::interpolate_trivial(x_obs, y_obs, x_all);
      r.mean = in.value;
      return r;
    }
    if (!gp_c) {
      r.status = "no_data";
      r.message = "no observed cells to train on";
      return r;
    }
    if (method == "sod_confidence") {
      from(gp_c->predict(x_all));
    } else if (method == "sod_uniform") {
      Eigen::MatrixXd xs_u;
      gp_u = fit_subset_gp(p_, m, sub_u, xs_u);
      from(gp_u->predict(x_all));
    } else if (method == "sr") {
      const gp::SrPosterior post =
          gp::sr_posterior(gp_c->kernel(), gp_c->noise_std(), xs_c, x_obs, y_obs);
      if (!post.ok) return MethodResult{{}, {}, "not_pd", "SR system not positive definite", 0, {}};
      from(gp::sr_predict(gp_c->kernel(), xs_c, post, x_all));
    } else if (method == "fitc") {
      const gp::FitcPosterior post =
          gp::fitc_posterior(gp_c->kernel(), gp_c->noise_std(), xs_c, x_obs, y_obs);
      if (!post.ok)
        return MethodResult{{}, {}, "not_pd", "FITC system not positive definite", 0, {}};
      from(gp::fitc_predict(gp_c->kernel(), xs_c, post, x_all));
    } else if (method == "fitc_grid") {
      const gp::GridGpResult res = grid_fitc(p_, m, *gp_c, observed, y_obs);
      if (!res.ok) return MethodResult{{}, {}, "not_pd", res.message, 0, {}};
      r.mean.assign(res.mean.data(), res.mean.data() + res.mean.size());
      r.variance.assign(res.variance.data(), res.variance.data() + res.variance.size());
    } else if (method == "compact") {
      const auto kernel = compact_kernel_from(p_, *gp_c);
      gp::CompactGpOptions o;
      o.with_variance = p_.get_bool("gp.compact_variance");
      const gp::CompactGpResult res =
          gp::compact_gp_regression(*kernel, gp_c->noise_std(), x_obs, y_obs, x_all, o);
      if (res.status != gp::SparseSolveStatus::kOk)
        return MethodResult{{}, {}, gp::to_string(res.status), res.message, 0, {}};
      r.mean.assign(res.mean.data(), res.mean.data() + res.mean.size());
      if (o.with_variance)
        r.variance.assign(res.variance.data(), res.variance.data() + res.variance.size());
    }
    return r;
  }

  std::tuple<std::size_t, std::size_t, std::size_t> split(std::size_t i) const {
    const std::size_t g = i % recog_.size();
    const std::size_t r = (i / recog_.size()) % res_.size();
    return {i / (recog_.size() * res_.size()), r, g};
  }

  Params p_;
  std::uint64_t seed_;
  std::vector<std::int64_t> res_;
  std::vector<std::string> methods_;
  std::vector<std::string> recog_;
};

Aggregation height_aggregate(const Params& p, const TrialTables& tt) {
  const Table& t = tt.trials;
  Aggregation agg;
  const auto methods = distinct_values(t, "method");
  const auto resolutions = distinct_values(t, "resolution");
  const auto recogs = distinct_values(t, "recognition");
  const std::vector<std::string> metrics{"smse_pred_truth_all",
                                         "smse_pred_truth_observed",
                                         "smse_pred_obs",
                                         "smse_obs_truth",
                                         "msll_all",
                                         "msll_observed",
                                         "coverage"};
  Table summary(std::vector<std::string>{"resolution", "recognition", "method", "metric", "n",
                                         "mean", "std", "ci95_low", "ci95_high", "median"});
  for (const auto& res : resolutions)
    for (const auto& rec : recogs)
      for (const auto& m : methods)
        for (const auto& metric : metrics) {
          const Summary sm = summarize(
              metric_values(t, metric, {{"resolution", res}, {"recognition", rec}, {"method", m}}));
          if (sm.n == 0) continue;
          summary.add_row({res, rec, m, metric, static_cast<std::int64_t>(sm.n),
                           number_cell(sm.mean), number_cell(sm.stddev), number_cell(sm.ci95_low),
                           number_cell(sm.ci95_high), number_cell(sm.median)});
        }
  agg.tables.push_back(
      {"summary",
       "Every metric per resolution, recognition and method across scenes (mean, sample std, 95% "
       "Student-t interval, median). SMSE is the mean squared error over the variance of the "
       "targets (thesis eq. 4.39); MSLL the mean standardised log loss (R&W eq. 2.34, against a "
       "Gaussian of the observed heights' mean and variance); coverage the fraction of cells "
       "predicted",
       summary});

  std::vector<std::string> cols{"method"};
  for (const auto& res : resolutions)
    for (const auto& rec : recogs)
      for (const char* metric : {"smse_all", "msll_all"})
        cols.push_back(std::string(metric) + "_" + res + "_" + rec);
  Table layout(cols);
  for (const auto& m : methods) {
    std::vector<Cell> row{m};
    for (const auto& res : resolutions)
      for (const auto& rec : recogs)
        for (const char* metric : {"smse_pred_truth_all", "msll_all"}) {
          const Summary sm = summarize(
              metric_values(t, metric, {{"resolution", res}, {"recognition", rec}, {"method", m}}));
          char buf[64] = "";
          if (sm.n > 0)
            std::snprintf(buf, sizeof buf, "%.4f ± %.4f", sm.mean,
                          std::isnan(sm.stddev) ? 0.0 : sm.stddev);
          row.emplace_back(std::string(buf));
        }
    layout.add_row(row);
  }
  agg.tables.push_back({"method_table",
                        "Prediction of every cell against the ground truth: mean ± std across "
                        "scenes of SMSE and MSLL per method, resolution and recognition (lower "
                        "is better)",
                        layout});

  Table timing(std::vector<std::string>{"resolution", "recognition", "method", "n",
                                        "predict_s_mean", "predict_s_median"});
  for (const auto& res : resolutions)
    for (const auto& rec : recogs)
      for (const auto& m : methods) {
        const Summary sm = summarize(metric_values(
            tt.timings, "predict_s", {{"resolution", res}, {"recognition", rec}, {"method", m}}));
        timing.add_row({res, rec, m, static_cast<std::int64_t>(sm.n), number_cell(sm.mean),
                        number_cell(sm.median)});
      }
  agg.tables.push_back({"timing",
                        "Wall time per prediction of the whole map (including the method's fit) "
                        "[s], one BLAS thread",
                        timing, false});

  using Json = nlohmann::ordered_json;
  for (const auto& [name, metric, label] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"smse_all", "smse_pred_truth_all", "SMSE, prediction vs truth, all cells"},
           {"smse_observed", "smse_pred_truth_observed",
            "SMSE, prediction vs truth, observed cells"},
           {"smse_pred_obs", "smse_pred_obs", "SMSE, prediction vs observation, observed cells"},
           {"msll_all", "msll_all", "MSLL, all cells"}}) {
    for (const auto& res : resolutions) {
      Json f{{"kind", "box"},
             {"table", "trials.csv"},
             {"value", metric},
             {"group", "method"},
             {"hue", "recognition"},
             {"filter", {{"resolution", res}}},
             {"title", label + ", " + res + " x " + res},
             {"ylabel", metric}};
      agg.figures.push_back({name + "_" + res,
                             "Per-scene " + label + " per method at " + res + " x " + res +
                                 " (boxes with and without recognition).",
                             f.dump()});
    }
  }
  if (!resolutions.empty()) {
    Json ex{{"kind", "height_example"},
            {"table", "example/example_map.csv"},
            {"title", "Scene " + std::to_string(p.get_int("eval.example_scene")) + ", " +
                          resolutions.front() + " x " + resolutions.front() + ", recognition " +
                          (recogs.empty() ? std::string("?") : recogs.back())}};
    agg.figures.push_back({"example",
                           "Ground truth, the fused height map, its variance (unknown cells "
                           "blank), and each predictor's map.",
                           ex.dump()});
  }
  agg.notes_markdown =
      "Synthetic table tops with boxes and cylinders seen by a stereo head from beside the "
      "table; heights from OctoMap voxel votes fused per cell by Kalman filters, with and "
      "without the recognition virtual sensor (each fixated object's pose by RANSAC with its "
      "known shape, its footprint's cells at its known height). `smse_obs_truth` is the noise "
      "floor of the observations; `smse_pred_obs` and `smse_pred_truth_observed` are on the "
      "observed cells, `smse_pred_truth_all` and `msll_all` on every cell.";
  return agg;
}

// ---- Recorded clouds: the height map of a real scene, scored on held-out observed cells.
struct RecordedScene {
  std::string name;
  FusedMap map;  // truth left empty: there is no ground truth for a real scene
};

std::vector<RecordedScene> load_recorded_scenes(const Params& p, const RunEnv& env) {
  const auto files = recorded_files(p, env);
  const double cell = p.get_double("recorded.cell_size_m");
  std::vector<RecordedScene> scenes;
  for (const auto& file : files) {
    const TableScene ts =
        load_table_scene(file, p.get_double("recorded.plane_inlier_distance_m"), env.seed);
    const io::PointCloud& cloud = ts.cloud;
    const segment::PlaneFit& plane = ts.plane;
    maps::CloudGridParams gp;
    gp.cell_size_m = cell;
    gp.max_cells_per_side = 1000;
    const maps::CloudGrid grid = maps::project_cloud_to_grid(
        cloud.points, cloud.sensor_origin, plane.normal, plane.offset, plane.inliers, gp);
    // The cloud in the table frame of that grid, then votes and fusion as for stereo.
    maps::Cloud table_cloud;
    table_cloud.sensor_origin = grid.table_from_sensor * cloud.sensor_origin.cast<double>();
    for (const auto& q : cloud.points)
      if (q.allFinite())
        table_cloud.points.push_back((grid.table_from_sensor * q.cast<double>()).cast<float>());
    maps::HeightGridSpec spec;
    spec.cols = grid.cols;
    spec.rows = grid.rows;
    spec.size_x_m = grid.cols * cell;
    spec.size_y_m = grid.rows * cell;
    maps::VoxelVoteParams vp;
    vp.resolution_m = cell;
    vp.l_free = p.get_double("votes.l_free");
    vp.l_occ = p.get_double("votes.l_occ");
    vp.max_height_m = p.get_double("votes.max_height_m");
    vp.backend = p.get_string("votes.backend") == "octomap" ? maps::VoxelBackend::kOctoMap
                                                            : maps::VoxelBackend::kDense;
    const maps::HeightMeasurement hm = maps::heights_from_clouds({table_cloud}, spec, vp);
    maps::HeightFusion fusion(grid.cols, grid.rows);
    const double floor = 0.25 * cell * cell;
    for (std::size_t c = 0; c < hm.measured.size(); ++c)
      if (hm.measured[c])
        fusion.update(c, hm.height_m[c],
                      maps::stereo_variance(hm.cost[c], p.get_double("fusion.sigma1_m"), floor));
    RecordedScene rs;
    rs.name = file.filename().string();
    rs.map.cols = grid.cols;
    rs.map.rows = grid.rows;
    rs.map.cell_m = cell;
    rs.map.known = fusion.known_mask();
    rs.map.mean.assign(rs.map.known.size(), NAN);
    rs.map.variance.assign(rs.map.known.size(), NAN);
    for (std::size_t c = 0; c < rs.map.known.size(); ++c)
      if (rs.map.known[c]) rs.map.mean[c] = fusion.mean(c), rs.map.variance[c] = fusion.variance(c);
    scenes.push_back(std::move(rs));
  }
  return scenes;
}

class RecordedHeightPlan final : public StudyPlan {
 public:
  RecordedHeightPlan(const Params& p, const RunEnv& env, std::vector<RecordedScene> scenes)
      : p_(p),
        seed_(env.seed),
        methods_(p.get_string_list("gp.methods")),
        scenes_(std::move(scenes)) {}
  std::size_t num_trials() const override { return scenes_.size(); }
  std::vector<std::string> key_columns() const override { return {"scene"}; }
  std::vector<Cell> trial_key(std::size_t i) const override { return {scenes_[i].name}; }
  std::vector<std::string> inner_key_columns() const override { return {"method"}; }
  std::vector<std::string> result_columns() const override {
    return {"method_status",    "n_cells",      "n_observed",  "folds",
            "coverage_heldout", "smse_heldout", "msll_heldout"};
  }
  std::vector<std::string> timing_columns() const override { return {"method", "predict_s"}; }

  TrialOutput run_trial(std::size_t i) const override {
    const FusedMap& m = scenes_[i].map;
    std::vector<std::size_t> observed;
    for (std::size_t c = 0; c < m.known.size(); ++c)
      if (m.known[c]) observed.push_back(c);
    const int folds = static_cast<int>(p_.get_int("recorded.folds"));
    Rng fold_rng = Rng::derive(seed_, "height-maps/folds", i);
    std::vector<std::size_t> order(observed.size());
    for (std::size_t j = 0; j < order.size(); ++j) order[j] = j;
    for (std::size_t j = order.size(); j > 1; --j)
      std::swap(order[j - 1], order[fold_rng.uniform_index(j)]);
    std::vector<int> fold_of(observed.size());
    for (std::size_t j = 0; j < order.size(); ++j) fold_of[order[j]] = static_cast<int>(j % folds);
    // Per method, pooled over the folds.
    struct Pool {
      std::vector<double> truth, mean, var;
      double seconds = 0;
      std::size_t predicted = 0, queried = 0;
      std::string status = "ok";
    };
    std::vector<Pool> pools(methods_.size());
    double train_mean_acc = 0, train_var_acc = 0;
    for (int fold = 0; fold < folds; ++fold) {
      Fold f;
      for (std::size_t j = 0; j < observed.size(); ++j)
        (fold_of[j] == fold ? f.held : f.train).push_back(observed[j]);
      f.view = m;  // the held-out cells become unknown for training
      for (auto c : f.held) f.view.known[c] = 0;
      f.x_tr = cell_centres(f.view, f.train);
      f.x_q = cell_centres(f.view, f.held);
      f.y_tr.resize(static_cast<Eigen::Index>(f.train.size()));
      for (std::size_t k = 0; k < f.train.size(); ++k)
        f.y_tr(static_cast<Eigen::Index>(k)) = m.mean[f.train[k]];
      const MeanVariance mv =
          mean_and_variance(std::vector<double>(f.y_tr.data(), f.y_tr.data() + f.y_tr.size()));
      train_mean_acc += mv.mean / folds;
      train_var_acc += mv.variance / folds;
      for (std::size_t k = 0; k < methods_.size(); ++k) {
        Pool& pool = pools[k];
        if (pool.status != "ok") continue;
        const auto t0 = Clock::now();
        double reused_fit_s = 0;
        try {
          const auto pred = fold_predict(methods_[k], f, i, fold, reused_fit_s);
          for (std::size_t q = 0; q < f.held.size(); ++q) {
            pool.truth.push_back(m.mean[f.held[q]]);
            pool.mean.push_back(pred.first[q]);
            pool.var.push_back(pred.second.empty() ? NAN : pred.second[q]);
            pool.predicted += std::isfinite(pred.first[q]);
          }
          pool.queried += f.held.size();
        } catch (const std::exception& e) {
          pool.status = std::string("error: ") + e.what();
        }
        pool.seconds += seconds_since(t0) + reused_fit_s;
      }
    }
    TrialOutput out;
    for (std::size_t k = 0; k < methods_.size(); ++k) {
      const Pool& pool = pools[k];
      const bool ok = pool.status == "ok";
      const bool has_var = ok && std::any_of(pool.var.begin(), pool.var.end(),
                                             [](double v) { return std::isfinite(v); });
      out.rows.push_back(
          {methods_[k], pool.status, static_cast<std::int64_t>(m.known.size()),
           static_cast<std::int64_t>(observed.size()), static_cast<std::int64_t>(folds),
           ok && pool.queried ? number_cell(static_cast<double>(pool.predicted) / pool.queried)
                              : Cell{},
           ok ? number_cell(smse(pool.truth, pool.mean)) : Cell{},
           has_var && train_var_acc > 0
               ? number_cell(msll(pool.truth, pool.mean, pool.var, train_mean_acc, train_var_acc))
               : Cell{}});
      out.timing_rows.push_back({methods_[k], pool.seconds / folds});
    }
    return out;
  }

 private:
  // One fold: training and held-out cells, and the subset GPs, fitted once and shared by the
  // methods that use them (their fit time is added to each such method's time).
  struct Fold {
    std::vector<std::size_t> train, held;
    FusedMap view;
    Eigen::MatrixXd x_tr, x_q;
    Eigen::VectorXd y_tr;
    std::unique_ptr<gp::GpRegressor> gp_confidence, gp_uniform;
    Eigen::MatrixXd xs_confidence, xs_uniform;
    double fit_s_confidence = 0, fit_s_uniform = 0;
  };

  // Predictive mean (and variance including noise, GP methods only) at the held-out cells.
  // `reused_fit_s` receives the time of a subset-GP fit made earlier for another method.
  std::pair<std::vector<double>, std::vector<double>> fold_predict(const std::string& method,
                                                                   Fold& f, std::size_t scene,
                                                                   int fold,
                                                                   double& reused_fit_s) const {
    reused_fit_s = 0;
    std::pair<std::vector<double>, std::vector<double>> out;
    if (method == "nearest" || method == "natural" || method == "trivial") {
      const maps::Interpolated in =
          method == "nearest"   ? maps::interpolate_nearest(f.x_tr, f.y_tr, f.x_q)
          : method == "natural" ? maps::interpolate_natural_neighbor(f.x_tr, f.y_tr, f.x_q)
                                : maps::interpolate_trivial(f.x_tr, f.y_tr, f.x_q);
      out.first = in.value;
      return out;
    }
    const bool uniform = method == "sod_uniform";
    std::unique_ptr<gp::GpRegressor>& fitted = uniform ? f.gp_uniform : f.gp_confidence;
    Eigen::MatrixXd& xs = uniform ? f.xs_uniform : f.xs_confidence;
    double& fit_s = uniform ? f.fit_s_uniform : f.fit_s_confidence;
    if (!fitted) {
      const auto t0 = Clock::now();
      Rng rng = Rng::derive(
          seed_, uniform ? "height-maps/recorded-uniform" : "height-maps/recorded-confidence",
          scene, static_cast<std::uint64_t>(fold));
      const std::vector<std::size_t> sub = draw_subset(p_, f.view, f.train, !uniform, rng);
      fitted = fit_subset_gp(p_, f.view, sub, xs);
      fit_s = seconds_since(t0);
    } else {
      reused_fit_s = fit_s;  // a shared fit counts in every method that uses it
    }
    const gp::GpRegressor& gpr = *fitted;
    gp::RegressionPrediction pr;
    if (method == "sod_confidence" || method == "sod_uniform") {
      pr = gpr.predict(f.x_q);
    } else if (method == "sr") {
      const auto post = gp::sr_posterior(gpr.kernel(), gpr.noise_std(), xs, f.x_tr, f.y_tr);
      if (!post.ok) throw std::runtime_error("SR system not positive definite");
      pr = gp::sr_predict(gpr.kernel(), xs, post, f.x_q);
    } else if (method == "fitc") {
      const auto post = gp::fitc_posterior(gpr.kernel(), gpr.noise_std(), xs, f.x_tr, f.y_tr);
      if (!post.ok) throw std::runtime_error("FITC system not positive definite");
      pr = gp::fitc_predict(gpr.kernel(), xs, post, f.x_q);
    } else if (method == "fitc_grid") {
      const gp::GridGpResult res = grid_fitc(p_, f.view, gpr, f.train, f.y_tr);
      if (!res.ok) throw std::runtime_error(res.message);
      pr.mean.resize(static_cast<Eigen::Index>(f.held.size()));
      pr.variance.resize(pr.mean.size());
      for (std::size_t q = 0; q < f.held.size(); ++q) {
        pr.mean(static_cast<Eigen::Index>(q)) = res.mean(static_cast<Eigen::Index>(f.held[q]));
        pr.variance(static_cast<Eigen::Index>(q)) =
            res.variance(static_cast<Eigen::Index>(f.held[q]));
      }
    } else {  // compact
      const auto kernel = compact_kernel_from(p_, gpr);
      gp::CompactGpOptions co;
      co.with_variance = p_.get_bool("gp.compact_variance");
      const auto res =
          gp::compact_gp_regression(*kernel, gpr.noise_std(), f.x_tr, f.y_tr, f.x_q, co);
      if (res.status != gp::SparseSolveStatus::kOk) throw std::runtime_error(res.message);
      pr.mean = res.mean;
      pr.variance = res.variance;
    }
    out.first.assign(pr.mean.data(), pr.mean.data() + pr.mean.size());
    const double noise2 = gpr.noise_std() * gpr.noise_std();
    for (Eigen::Index k = 0; k < pr.variance.size(); ++k)
      out.second.push_back(pr.variance(k) + noise2);
    return out;
  }

  Params p_;
  std::uint64_t seed_;
  std::vector<std::string> methods_;
  std::vector<RecordedScene> scenes_;
};

Aggregation recorded_aggregate(const TrialTables& tt) {
  const Table& t = tt.trials;
  Aggregation agg;
  const auto methods = distinct_values(t, "method");
  Table summary(std::vector<std::string>{"method", "metric", "n", "mean", "std", "ci95_low",
                                         "ci95_high", "median"});
  for (const auto& m : methods)
    for (const char* metric : {"smse_heldout", "msll_heldout", "coverage_heldout"}) {
      const Summary sm = summarize(metric_values(t, metric, {{"method", m}}));
      if (sm.n == 0) continue;
      summary.add_row({m, metric, static_cast<std::int64_t>(sm.n), number_cell(sm.mean),
                       number_cell(sm.stddev), number_cell(sm.ci95_low), number_cell(sm.ci95_high),
                       number_cell(sm.median)});
    }
  agg.tables.push_back({"summary",
                        "Held-out observed cells of recorded scenes (k-fold): SMSE and MSLL of "
                        "each method's prediction against the fused observation, and coverage",
                        summary});
  using Json = nlohmann::ordered_json;
  Json f{{"kind", "box"},
         {"table", "trials.csv"},
         {"value", "smse_heldout"},
         {"group", "method"},
         {"title", "SMSE on held-out observed cells (recorded scenes)"},
         {"ylabel", "SMSE"}};
  agg.figures.push_back(
      {"smse_heldout", "Per-scene SMSE on held-out observed cells per method.", f.dump()});
  agg.notes_markdown =
      "Recorded clouds: the table plane by RANSAC, the cloud in the table frame inserted into "
      "an OctoMap from the sensor origin, voxel votes and Kalman fusion as for stereo. There is "
      "no ground truth for a real scene, so what is measured is the prediction of held-out "
      "observed cells (k-fold over the observed cells) against their fused observation; it "
      "scores interpolation between observed cells, not prediction behind real occluders.";
  return agg;
}

class HeightMapsStudy final : public Study {
 public:
  std::string name() const override { return "height-maps"; }
  std::string title() const override {
    return "Table-top height maps from stereo, predicted by GP regression (thesis ch. 4.2)";
  }
  ParamSchema schema() const override { return height_schema(); }
  void validate(const Params& p) const override {
    if (p.get_string("source") == "synthetic" &&
        p.get_int("eval.example_scene") >= p.get_int("scenes"))
      p.fail("eval.example_scene",
             std::to_string(p.get_int("eval.example_scene")) +
                 " is not a scene (scenes: " + std::to_string(p.get_int("scenes")) + ")");
  }
  std::unique_ptr<StudyPlan> plan(const Params& p, const RunEnv& env) const override {
    if (p.get_string("source") == "recorded")
      return std::make_unique<RecordedHeightPlan>(p, env, load_recorded_scenes(p, env));
    return std::make_unique<HeightPlan>(p, env);
  }
  Aggregation aggregate(const Params& p, const TrialTables& t) const override {
    return p.get_string("source") == "recorded" ? recorded_aggregate(t) : height_aggregate(p, t);
  }
};

}  // namespace

std::unique_ptr<Study> make_height_maps_study() { return std::make_unique<HeightMapsStudy>(); }

}  // namespace tabletop::studies
