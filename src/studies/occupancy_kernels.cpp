#include "tabletop/studies/occupancy_kernels.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "occupancy_kernels_internal.hpp"
#include "recorded_scenes.hpp"
#include "study_util.hpp"
#include "tabletop/core/error.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/core/stats.hpp"
#include "tabletop/gp/classifier.hpp"
#include "tabletop/io/pcd.hpp"
#include "tabletop/maps/cloud_grid.hpp"
#include "tabletop/maps/occupancy_grid.hpp"
#include "tabletop/maps/training_samples.hpp"
#include "tabletop/segment/support_plane.hpp"
#include "tabletop/synth/scene2d.hpp"

namespace tabletop::studies {
namespace occupancy {
namespace {

using detail::Clock;
using detail::seconds_since;

std::vector<double> fpr_grid(std::int64_t points) {
  std::vector<double> g;
  for (std::int64_t i = 0; i < points; ++i) g.push_back(static_cast<double>(i) / (points - 1));
  return g;
}

gp::KernelInit kernel_init(const Params& p) {
  gp::KernelInit init;
  init.length_scale = p.get_double("gp.init.length_scale_cells");
  init.signal_std = p.get_double("gp.init.signal_std");
  init.rq_alpha = p.get_double("gp.init.rq_alpha");
  init.nn_sigma0 = p.get_double("gp.init.nn_sigma0");
  init.nn_sigma = p.get_double("gp.init.nn_sigma_per_cell");
  return init;
}

gp::HyperFitOptions fit_options(const Params& p) {
  gp::HyperFitOptions o;
  o.optimise = p.get_bool("gp.optimise");
  o.max_iterations = static_cast<int>(p.get_int("gp.max_iterations"));
  return o;
}

// Result of one GP fit and prediction on a set of query cells.
struct GpOutcome {
  gp::HyperFitReport report;
  Eigen::VectorXd theta;
  std::vector<std::string> names;
  gp::LaplacePrediction prediction;
  double fit_s = 0, predict_s = 0;
};

GpOutcome fit_and_predict(const Params& p, const std::string& kernel_name, const Eigen::MatrixXd& x,
                          const Eigen::VectorXd& y, const Eigen::MatrixXd& x_star) {
  GpOutcome o;
  gp::GpClassifier gpc(gp::make_kernel(kernel_name, 2, kernel_init(p)),
                       gp::parse_likelihood(p.get_string("gp.likelihood")));
  auto t = Clock::now();
  o.report = gpc.fit(x, y, fit_options(p));
  o.fit_s = seconds_since(t);
  t = Clock::now();
  o.prediction = gpc.predict(x_star);
  o.predict_s = seconds_since(t);
  o.theta = gpc.kernel().params();
  o.names = gpc.kernel().param_names();
  return o;
}

// Training set from candidate cells (coordinates and p(occ)).
struct TrainingSet {
  Eigen::MatrixXd x;
  Eigen::VectorXd y;
  std::size_t occupied = 0, free = 0;
  std::vector<std::size_t> candidates;  // which candidates were drawn
};

TrainingSet draw_training(const Params& p, const std::vector<Eigen::Vector2d>& coords,
                          const std::vector<double>& prob, std::int64_t n_free, Rng& rng) {
  const auto sel = maps::select_training_cells(
      prob, static_cast<std::size_t>(p.get_int("gp.max_occupied_samples")),
      static_cast<std::size_t>(n_free), rng, p.get_string("gp.sampling") == "confidence");
  TrainingSet t;
  t.occupied = sel.occupied.size();
  t.free = sel.free.size();
  t.candidates = sel.occupied;
  t.candidates.insert(t.candidates.end(), sel.free.begin(), sel.free.end());
  t.x.resize(static_cast<Eigen::Index>(t.candidates.size()), 2);
  t.y.resize(static_cast<Eigen::Index>(t.candidates.size()));
  for (std::size_t k = 0; k < t.candidates.size(); ++k) {
    t.x.row(k) = coords[t.candidates[k]].transpose();
    t.y(k) = prob[t.candidates[k]] > 0.5 ? 1.0 : -1.0;
  }
  return t;
}

void append_hyperparameters(const GpOutcome& o, std::vector<Cell>& row) {
  for (const auto& col : hyperparameter_columns()) {
    Cell c;
    for (std::size_t k = 0; k < o.names.size(); ++k)
      if (o.names[k] == col) c = number_cell(o.theta(static_cast<Eigen::Index>(k)));
    row.push_back(c);
  }
}

void append_optimiser(const GpOutcome& o, std::vector<Cell>& row) {
  row.push_back(number_cell(o.report.initial_lml));
  row.push_back(number_cell(o.report.final_lml));
  row.push_back(o.report.status);
  row.push_back(static_cast<std::int64_t>(o.report.iterations));
  row.push_back(static_cast<std::int64_t>(o.report.evaluations));
  row.push_back(static_cast<std::int64_t>(o.report.laplace_converged ? 1 : 0));
}

const std::vector<std::string> kOptimiserColumns{"lml_initial",           "lml",
                                                 "optimizer_status",      "optimizer_iterations",
                                                 "optimizer_evaluations", "laplace_converged"};

void add_curve(TrialOutput& out, const std::string& method, const std::string& subset,
               const std::vector<double>& scores, const std::vector<int>& labels,
               const std::vector<double>& grid) {
  const auto tpr = roc_at(roc_curve(scores, labels), grid);
  for (std::size_t k = 0; k < grid.size(); ++k)
    out.curves.push_back({method, subset, grid[k], number_cell(tpr[k])});
}

// ---------------------------------------------------------------- synthetic scenes
class SyntheticPlan final : public StudyPlan {
 public:
  SyntheticPlan(const Params& p, const RunEnv& env)
      : p_(p),
        seed_(env.seed),
        kernels_(p.get_string_list("gp.kernels")),
        free_(p.get_int_list("gp.free_samples")),
        scenes_(static_cast<std::size_t>(p.get_int("scenes"))),
        grid_(fpr_grid(p.get_int("eval.roc_points"))),
        example_kernel_(example_kernel(p)),
        example_free_(example_free_samples(p)) {}

  std::size_t num_trials() const override { return scenes_ * free_.size() * kernels_.size(); }
  std::vector<std::string> key_columns() const override { return {"scene", "kernel", "n_free"}; }
  std::vector<Cell> trial_key(std::size_t i) const override {
    const auto [s, f, k] = split(i);
    return {static_cast<std::int64_t>(s), kernels_[k], free_[f]};
  }
  std::vector<std::string> result_columns() const override {
    std::vector<std::string> c{"n_cells",
                               "n_observed",
                               "n_unobserved",
                               "n_occupied",
                               "n_occupied_unobserved",
                               "n_train",
                               "n_train_occupied",
                               "n_train_free",
                               "auc_all",
                               "auc_unobserved",
                               "auc_observed",
                               "camera_auc_all",
                               "camera_auc_unobserved"};
    c.insert(c.end(), kOptimiserColumns.begin(), kOptimiserColumns.end());
    c.insert(c.end(), hyperparameter_columns().begin(), hyperparameter_columns().end());
    return c;
  }
  std::vector<std::string> curve_columns() const override {
    return {"method", "subset", "fpr", "tpr"};
  }
  std::vector<std::string> timing_columns() const override { return {"fit_s", "predict_s"}; }

  TrialOutput run_trial(std::size_t i) const override {
    const auto [s, f, k] = split(i);
    // The scene and its observation depend on the scene only; the training draw on the scene
    // and the sample count: every kernel sees the same data (paired comparisons).
    Rng scene_rng = Rng::derive(seed_, "occupancy-kernels/scene", s);
    const synth::Scene2D scene = synth::generate_scene2d(scene_params(), scene_rng);
    const maps::OccupancyGrid camera = observe(scene, scene_rng);
    const std::size_t n = camera.size();
    std::vector<Eigen::Vector2d> coords(n);
    std::vector<double> prob(n);
    std::vector<std::size_t> observed_cells;
    for (std::size_t c = 0; c < n; ++c) {
      coords[c] = Eigen::Vector2d(static_cast<double>(c % camera.cols),
                                  static_cast<double>(c / camera.cols));
      prob[c] = camera.probability(c);
      if (camera.observed(c)) observed_cells.push_back(c);
    }
    std::vector<Eigen::Vector2d> cand_coords;
    std::vector<double> cand_prob;
    for (std::size_t c : observed_cells)
      cand_coords.push_back(coords[c]), cand_prob.push_back(prob[c]);
    Rng sample_rng =
        Rng::derive(seed_, "occupancy-kernels/sample", s, static_cast<std::uint64_t>(free_[f]));
    const TrainingSet train = draw_training(p_, cand_coords, cand_prob, free_[f], sample_rng);

    Eigen::MatrixXd all(static_cast<Eigen::Index>(n), 2);
    for (std::size_t c = 0; c < n; ++c) all.row(c) = coords[c].transpose();
    const GpOutcome gp = fit_and_predict(p_, kernels_[k], train.x, train.y, all);

    std::vector<int> truth(scene.occupied.begin(), scene.occupied.end());
    std::vector<double> gp_p(gp.prediction.probability.data(),
                             gp.prediction.probability.data() + n);
    std::vector<double> gp_un, cam_un, gp_obs;
    std::vector<int> truth_un, truth_obs;
    std::int64_t occ = 0, occ_un = 0;
    for (std::size_t c = 0; c < n; ++c) {
      occ += truth[c];
      if (camera.observed(c)) {
        gp_obs.push_back(gp_p[c]), truth_obs.push_back(truth[c]);
      } else {
        gp_un.push_back(gp_p[c]), cam_un.push_back(prob[c]), truth_un.push_back(truth[c]);
        occ_un += truth[c];
      }
    }
    TrialOutput out;
    out.results = {static_cast<std::int64_t>(n),
                   static_cast<std::int64_t>(observed_cells.size()),
                   static_cast<std::int64_t>(n - observed_cells.size()),
                   occ,
                   occ_un,
                   static_cast<std::int64_t>(train.x.rows()),
                   static_cast<std::int64_t>(train.occupied),
                   static_cast<std::int64_t>(train.free),
                   number_cell(auc(gp_p, truth)),
                   number_cell(auc(gp_un, truth_un)),
                   number_cell(auc(gp_obs, truth_obs)),
                   number_cell(auc(prob, truth)),
                   number_cell(auc(cam_un, truth_un))};
    append_optimiser(gp, out.results);
    append_hyperparameters(gp, out.results);
    out.timings = {gp.fit_s, gp.predict_s};
    add_curve(out, kernels_[k], "all", gp_p, truth, grid_);
    add_curve(out, kernels_[k], "unobserved", gp_un, truth_un, grid_);
    if (k == 0) {  // the camera-only grid is the same for every kernel: once per (scene, n_free)
      add_curve(out, "camera", "all", prob, truth, grid_);
      add_curve(out, "camera", "unobserved", cam_un, truth_un, grid_);
    }
    if (static_cast<std::int64_t>(s) == p_.get_int("eval.example_scene") &&
        kernels_[k] == example_kernel_ && free_[f] == example_free_)
      out.artifacts["example/example_grid.csv"] =
          example_table(camera, truth, gp, train, coords).to_csv();
    return out;
  }

 private:
  std::tuple<std::size_t, std::size_t, std::size_t> split(std::size_t i) const {
    const std::size_t k = i % kernels_.size();
    const std::size_t f = (i / kernels_.size()) % free_.size();
    const std::size_t s = i / (kernels_.size() * free_.size());
    return {s, f, k};
  }
  synth::Scene2DParams scene_params() const {
    synth::Scene2DParams sp;
    sp.cols = static_cast<int>(p_.get_int("scene.cols"));
    sp.rows = static_cast<int>(p_.get_int("scene.rows"));
    sp.objects = static_cast<int>(p_.get_int("scene.objects"));
    sp.min_size_cells = p_.get_double("scene.min_size_cells");
    sp.max_size_cells = p_.get_double("scene.max_size_cells");
    sp.max_aspect = p_.get_double("scene.max_aspect");
    return sp;
  }
  maps::BeamSensorParams sensor() const {
    maps::BeamSensorParams b;
    b.fov_deg = p_.get_double("camera.fov_deg");
    b.beam_spacing_deg = p_.get_double("camera.beam_spacing_deg");
    b.range_noise_cells = p_.get_double("camera.range_noise_cells");
    b.max_range_cells = p_.get_double("camera.max_range_cells");
    b.p_hit = p_.get_double("camera.p_hit");
    b.p_free = p_.get_double("camera.p_free");
    b.angular_sigma_deg = p_.get_double("camera.angular_sigma_deg");
    return b;
  }
  maps::OccupancyGrid observe(const synth::Scene2D& scene, Rng& rng) const {
    maps::OccupancyGrid grid(scene.cols, scene.rows);
    const maps::BeamSensorParams b = sensor();
    const double max_heading = p_.get_double("camera.max_heading_deg") * M_PI / 180.0;
    maps::CameraPose2D pose;
    pose.position = Eigen::Vector2d(-p_.get_double("camera.offset_cells"), 0.5 * (scene.rows - 1));
    for (std::int64_t o = 0; o < p_.get_int("camera.observations"); ++o) {
      pose.heading_rad = rng.uniform(-max_heading, max_heading);
      maps::integrate_scan(grid, synth::simulate_scan(scene, pose, b, rng), b);
    }
    return grid;
  }
  Table example_table(const maps::OccupancyGrid& camera, const std::vector<int>& truth,
                      const GpOutcome& gp, const TrainingSet& train,
                      const std::vector<Eigen::Vector2d>& coords) const {
    Table t(
        {"w", "v", "truth", "observed", "camera_p", "gp_p", "gp_mean", "gp_std", "train_label"});
    std::vector<Cell> label(camera.size());
    for (Eigen::Index r = 0; r < train.x.rows(); ++r) {
      const std::size_t c = static_cast<std::size_t>(train.x(r, 1)) * camera.cols +
                            static_cast<std::size_t>(train.x(r, 0));
      label[c] = static_cast<std::int64_t>(train.y(r));
    }
    for (std::size_t c = 0; c < camera.size(); ++c) {
      const auto ci = static_cast<Eigen::Index>(c);
      t.add_row({static_cast<std::int64_t>(coords[c].x()), static_cast<std::int64_t>(coords[c].y()),
                 static_cast<std::int64_t>(truth[c]), static_cast<std::int64_t>(camera.observed(c)),
                 camera.probability(c), gp.prediction.probability(ci), gp.prediction.mean(ci),
                 std::sqrt(gp.prediction.variance(ci)), label[c]});
    }
    return t;
  }

  Params p_;
  std::uint64_t seed_;
  std::vector<std::string> kernels_;
  std::vector<std::int64_t> free_;
  std::size_t scenes_;
  std::vector<double> grid_;
  std::string example_kernel_;
  std::int64_t example_free_;
};

// ---------------------------------------------------------------- recorded clouds
struct RecordedScene {
  std::string name;
  maps::CloudGrid grid;
};

class RecordedPlan final : public StudyPlan {
 public:
  RecordedPlan(const Params& p, const RunEnv& env, std::vector<RecordedScene> scenes)
      : p_(p),
        seed_(env.seed),
        kernels_(p.get_string_list("gp.kernels")),
        free_(p.get_int_list("gp.free_samples")),
        scenes_(std::move(scenes)),
        grid_(fpr_grid(p.get_int("eval.roc_points"))) {}

  std::size_t num_trials() const override {
    return scenes_.size() * free_.size() * kernels_.size();
  }
  std::vector<std::string> key_columns() const override { return {"scene", "kernel", "n_free"}; }
  std::vector<Cell> trial_key(std::size_t i) const override {
    const auto [s, f, k] = split(i);
    return {scenes_[s].name, kernels_[k], free_[f]};
  }
  std::vector<std::string> result_columns() const override {
    std::vector<std::string> c{
        "n_cells", "n_observed",  "n_occupied_observed",  "n_occluded",     "n_unknown",
        "folds",   "auc_heldout", "baseline_auc_heldout", "mean_p_occluded"};
    c.insert(c.end(), kOptimiserColumns.begin(), kOptimiserColumns.end());
    c.insert(c.end(), hyperparameter_columns().begin(), hyperparameter_columns().end());
    return c;
  }
  std::vector<std::string> curve_columns() const override {
    return {"method", "subset", "fpr", "tpr"};
  }
  std::vector<std::string> timing_columns() const override { return {"fit_s", "predict_s"}; }

  TrialOutput run_trial(std::size_t i) const override {
    const auto [s, f, k] = split(i);
    const maps::CloudGrid& g = scenes_[s].grid;
    const double l_occ = std::log(p_.get_double("recorded.p_point_occupied") /
                                  (1 - p_.get_double("recorded.p_point_occupied")));
    const double l_free = std::log(p_.get_double("recorded.p_point_free") /
                                   (1 - p_.get_double("recorded.p_point_free")));
    std::vector<std::size_t> observed, occluded;
    std::vector<double> prob;
    std::size_t unknown = 0, occ = 0;
    for (std::size_t c = 0; c < g.evidence.size(); ++c) {
      const auto e = g.evidence[c];
      if (e == maps::CellEvidence::kOccupied || e == maps::CellEvidence::kFree) {
        observed.push_back(c);
        // Evidence of the points in the cell, combined as independent measurements.
        const double l = e == maps::CellEvidence::kOccupied ? g.object_points[c] * l_occ
                                                            : g.table_points[c] * l_free;
        prob.push_back(1.0 / (1.0 + std::exp(-l)));
        occ += e == maps::CellEvidence::kOccupied;
      } else if (e == maps::CellEvidence::kOccluded) {
        occluded.push_back(c);
      } else {
        ++unknown;
      }
    }
    auto coord = [&](std::size_t c) {
      return Eigen::Vector2d(static_cast<double>(c % g.cols), static_cast<double>(c / g.cols));
    };
    const int folds = static_cast<int>(p_.get_int("recorded.folds"));
    // Fold assignment is a seeded shuffle of the observed cells, shared by every method.
    Rng fold_rng = Rng::derive(seed_, "occupancy-kernels/folds", s);
    std::vector<std::size_t> order(observed.size());
    for (std::size_t j = 0; j < order.size(); ++j) order[j] = j;
    for (std::size_t j = order.size(); j > 1; --j)
      std::swap(order[j - 1], order[fold_rng.uniform_index(j)]);
    std::vector<int> fold_of(observed.size());
    for (std::size_t j = 0; j < order.size(); ++j) fold_of[order[j]] = static_cast<int>(j % folds);

    Eigen::MatrixXd occ_x(static_cast<Eigen::Index>(occluded.size()), 2);
    for (std::size_t j = 0; j < occluded.size(); ++j) occ_x.row(j) = coord(occluded[j]).transpose();
    std::vector<double> scores, baseline;
    std::vector<int> labels;
    double p_occluded_sum = 0, fit_s = 0, predict_s = 0;
    GpOutcome last;
    for (int fold = 0; fold < folds; ++fold) {
      std::vector<Eigen::Vector2d> cand_coords;
      std::vector<double> cand_prob;
      std::vector<std::size_t> held;
      for (std::size_t j = 0; j < observed.size(); ++j) {
        if (fold_of[j] == fold)
          held.push_back(j);
        else
          cand_coords.push_back(coord(observed[j])), cand_prob.push_back(prob[j]);
      }
      Rng sample_rng = Rng::derive(seed_, "occupancy-kernels/recorded-sample",
                                   s * 1000 + static_cast<std::uint64_t>(fold),
                                   static_cast<std::uint64_t>(free_[f]));
      const TrainingSet train = draw_training(p_, cand_coords, cand_prob, free_[f], sample_rng);
      Eigen::MatrixXd query(static_cast<Eigen::Index>(held.size() + occluded.size()), 2);
      for (std::size_t j = 0; j < held.size(); ++j)
        query.row(j) = coord(observed[held[j]]).transpose();
      if (!occluded.empty()) query.bottomRows(occ_x.rows()) = occ_x;
      last = fit_and_predict(p_, kernels_[k], train.x, train.y, query);
      fit_s += last.fit_s, predict_s += last.predict_s;
      for (std::size_t j = 0; j < held.size(); ++j) {
        scores.push_back(last.prediction.probability(static_cast<Eigen::Index>(j)));
        baseline.push_back(0.5);  // a held-out cell has no evidence in the camera-only grid
        labels.push_back(prob[held[j]] > 0.5 ? 1 : 0);
      }
      for (std::size_t j = 0; j < occluded.size(); ++j)
        p_occluded_sum += last.prediction.probability(static_cast<Eigen::Index>(held.size() + j));
    }
    TrialOutput out;
    out.results = {
        static_cast<std::int64_t>(g.evidence.size()),
        static_cast<std::int64_t>(observed.size()),
        static_cast<std::int64_t>(occ),
        static_cast<std::int64_t>(occluded.size()),
        static_cast<std::int64_t>(unknown),
        static_cast<std::int64_t>(folds),
        number_cell(auc(scores, labels)),
        number_cell(auc(baseline, labels)),
        occluded.empty() ? Cell{} : number_cell(p_occluded_sum / (folds * occluded.size()))};
    append_optimiser(last, out.results);  // the last fold's fit
    append_hyperparameters(last, out.results);
    out.timings = {fit_s / folds, predict_s / folds};
    add_curve(out, kernels_[k], "heldout", scores, labels, grid_);
    if (k == 0) add_curve(out, "camera", "heldout", baseline, labels, grid_);
    return out;
  }

 private:
  std::tuple<std::size_t, std::size_t, std::size_t> split(std::size_t i) const {
    const std::size_t k = i % kernels_.size();
    const std::size_t f = (i / kernels_.size()) % free_.size();
    return {i / (kernels_.size() * free_.size()), f, k};
  }
  Params p_;
  std::uint64_t seed_;
  std::vector<std::string> kernels_;
  std::vector<std::int64_t> free_;
  std::vector<RecordedScene> scenes_;
  std::vector<double> grid_;
};

std::vector<RecordedScene> load_recorded(const Params& p, const RunEnv& env) {
  const auto files = recorded_files(p, env);
  maps::CloudGridParams gp;
  gp.cell_size_m = p.get_double("recorded.cell_size_m");
  gp.min_height_m = p.get_double("recorded.min_height_m");
  gp.max_height_m = p.get_double("recorded.max_height_m");
  gp.table_band_m = p.get_double("recorded.table_band_m");
  gp.max_cells_per_side = static_cast<int>(p.get_int("recorded.max_cells_per_side"));
  std::vector<RecordedScene> scenes;
  for (const auto& file : files) {
    const TableScene ts =
        load_table_scene(file, p.get_double("recorded.plane_inlier_distance_m"), env.seed);
    const io::PointCloud& cloud = ts.cloud;
    const segment::PlaneFit& plane = ts.plane;
    RecordedScene rs;
    rs.name = file.filename().string();
    rs.grid = maps::project_cloud_to_grid(cloud.points, cloud.sensor_origin, plane.normal,
                                          plane.offset, plane.inliers, gp);
    scenes.push_back(std::move(rs));
  }
  return scenes;
}

}  // namespace

const std::vector<std::string>& hyperparameter_columns() {
  static const std::vector<std::string> cols{"log_ell",   "log_ell1",   "log_ell2", "log_sf",
                                             "log_alpha", "log_sigma0", "log_sigma"};
  return cols;
}

std::string example_kernel(const Params& p) {
  const auto& ks = p.get_string_list("gp.kernels");
  const std::string& want = p.get_string("eval.example_kernel");
  return std::find(ks.begin(), ks.end(), want) != ks.end() ? want : ks.front();
}

std::int64_t example_free_samples(const Params& p) {
  const auto& fs = p.get_int_list("gp.free_samples");
  const std::int64_t want = p.get_int("eval.example_free_samples");
  return std::find(fs.begin(), fs.end(), want) != fs.end() ? want : fs.front();
}

ParamSchema schema() {
  const std::vector<std::string> synthetic_only;
  ParamSchema s;
  s.add_choice("source", "synthetic", {"synthetic", "recorded"},
               "Synthetic scenes with a simulated camera, or recorded table-top clouds.");
  s.add_int("scenes", 100, 1, 100000, "Number of synthetic scenes.").only_if("source", "synthetic");
  s.add_int("scene.cols", 70, 8, 1000, "Grid width [cells].").only_if("source", "synthetic");
  s.add_int("scene.rows", 70, 8, 1000, "Grid height [cells].").only_if("source", "synthetic");
  s.add_int("scene.objects", 10, 0, 200, "Objects per scene (overlaps allowed).")
      .only_if("source", "synthetic");
  s.add_double("scene.min_size_cells", 2.0, 0.5, 500,
               "Smallest semi-axis / half side of an object [cells].")
      .only_if("source", "synthetic");
  s.add_double("scene.max_size_cells", 8.0, 0.5, 500,
               "Largest semi-axis / half side of an object [cells].")
      .only_if("source", "synthetic");
  s.add_double("scene.max_aspect", 3.0, 1.0, 20.0,
               "Largest aspect ratio of ellipses and rectangles.")
      .only_if("source", "synthetic");
  s.add_int("camera.observations", 3, 1, 100,
            "Camera observations per scene, all from one position.")
      .only_if("source", "synthetic");
  s.add_double("camera.offset_cells", 10.0, 0.0, 1000,
               "Camera distance to the left of the grid's left column [cells].")
      .only_if("source", "synthetic");
  s.add_double("camera.max_heading_deg", 30.0, 0.0, 89.0,
               "Viewing directions are uniform in +/- this angle about the grid's x axis [deg].")
      .only_if("source", "synthetic");
  s.add_double("camera.fov_deg", 45.0, 1.0, 179.0, "Horizontal field of view [deg].")
      .only_if("source", "synthetic");
  s.add_double("camera.beam_spacing_deg", 0.5, 0.01, 10.0,
               "Angle between neighbouring beams [deg].")
      .only_if("source", "synthetic");
  s.add_double("camera.range_noise_cells", 1.0, 0.01, 20.0,
               "Std of the Gaussian range noise [cells].")
      .only_if("source", "synthetic");
  s.add_double("camera.max_range_cells", 120.0, 1.0, 10000,
               "Range of a beam with no return [cells].")
      .only_if("source", "synthetic");
  s.add_double("camera.p_hit", 0.9, 0.5, 0.999,
               "Inverse sensor model: p(occ) at the measured range on the beam axis.")
      .only_if("source", "synthetic");
  s.add_double("camera.p_free", 0.35, 0.001, 0.5,
               "Inverse sensor model: p(occ) in front of the hit on the beam axis.")
      .only_if("source", "synthetic");
  s.add_double("camera.angular_sigma_deg", 0.25, 0.001, 10.0,
               "Gaussian fall-off of the evidence away from a beam's axis [deg].")
      .only_if("source", "synthetic");
  s.add_choice_list("gp.kernels", gp::kernel_names(), gp::kernel_names(),
                    "Covariance functions to compare.");
  s.add_choice("gp.likelihood", "probit", {"probit", "logistic"},
               "Likelihood of the GP classifier.");
  s.add_int_list("gp.free_samples", {200, 400, 600, 800}, 1, 100000,
                 "Numbers of free training cells.");
  s.add_int("gp.max_occupied_samples", 200, 1, 100000,
            "Cap on the number of occupied training cells.");
  s.add_choice(
      "gp.sampling", "confidence", {"confidence", "uniform"},
      "Training cells drawn with probability proportional to |p(occ) - 0.5|, or uniformly.");
  s.add_bool(
      "gp.optimise", true,
      "Learn the hyperparameters per trial (Ceres L-BFGS on the Laplace marginal likelihood).");
  s.add_int("gp.max_iterations", 50, 1, 10000, "L-BFGS iterations of the hyperparameter fit.");
  s.add_double("gp.init.length_scale_cells", 3.0, 1e-3, 1e4,
               "Initial length scale of SE, SEARD, Matern and RQ [cells].");
  s.add_double("gp.init.signal_std", 1.0, 1e-3, 1e3, "Initial signal standard deviation sf.");
  s.add_double("gp.init.rq_alpha", 1.0, 1e-3, 1e3, "Initial RQ shape alpha.");
  s.add_double("gp.init.nn_sigma0", 1.0, 1e-3, 1e3, "Initial NN bias-weight std sigma0.");
  s.add_double("gp.init.nn_sigma_per_cell", 0.05, 1e-5, 1e3,
               "Initial NN input-weight std sigma [1/cells].");
  s.add_int("eval.roc_points", 101, 3, 10001,
            "False-positive rates at which each ROC curve is sampled.");
  s.add_int("eval.example_scene", 0, 0, 100000, "Scene of the example figure (synthetic).")
      .only_if("source", "synthetic");
  s.add_choice("eval.example_kernel", "SEARD", gp::kernel_names(),
               "Kernel of the example figure and of the ROC-across-sample-counts figure.");
  s.add_int("eval.example_free_samples", 400, 1, 100000,
            "Free-sample count of the example figure and of the ROC-across-kernels figure.");
  s.add_string("recorded.dir", "mosd/learn",
               "Folder of PCD files (relative paths are under the data root).")
      .only_if("source", "recorded");
  s.add_int("recorded.max_scenes", 0, 0, 100000,
            "Use only the first N files (natural order); 0: all.")
      .only_if("source", "recorded");
  s.add_double("recorded.cell_size_m", 0.01, 0.001, 1.0, "Grid cell edge [m].")
      .only_if("source", "recorded");
  s.add_double("recorded.min_height_m", 0.01, 0.0, 1.0,
               "Points higher than this above the table are object points [m].")
      .only_if("source", "recorded");
  s.add_double("recorded.max_height_m", 0.4, 0.01, 5.0, "Points higher than this are ignored [m].")
      .only_if("source", "recorded");
  s.add_double("recorded.table_band_m", 0.01, 0.0, 0.2,
               "Points within this of the plane are table surface [m].")
      .only_if("source", "recorded");
  s.add_double("recorded.plane_inlier_distance_m", 0.01, 1e-4, 0.2,
               "RANSAC inlier distance of the table plane [m].")
      .only_if("source", "recorded");
  s.add_int("recorded.max_cells_per_side", 300, 8, 5000, "Refuse grids larger than this per side.")
      .only_if("source", "recorded");
  s.add_int("recorded.folds", 5, 2, 50, "k of the k-fold evaluation over the observed cells.")
      .only_if("source", "recorded");
  s.add_double("recorded.p_point_occupied", 0.7, 0.5001, 0.999,
               "Evidence of one object point for its cell's occupancy.")
      .only_if("source", "recorded");
  s.add_double("recorded.p_point_free", 0.4, 0.001, 0.4999,
               "Evidence of one table point (p(occ) < 0.5).")
      .only_if("source", "recorded");
  return s;
}

void validate(const Params& p) {
  if (p.get_string("source") == "synthetic") {
    if (p.get_double("scene.min_size_cells") > p.get_double("scene.max_size_cells"))
      p.fail("scene.min_size_cells", format_value(p.value("scene.min_size_cells")) +
                                         " is larger than scene.max_size_cells (" +
                                         format_value(p.value("scene.max_size_cells")) + ")");
    if (p.get_int("eval.example_scene") >= p.get_int("scenes"))
      p.fail("eval.example_scene",
             std::to_string(p.get_int("eval.example_scene")) +
                 " is not a scene (scenes: " + std::to_string(p.get_int("scenes")) + ")");
  }
  if (p.was_set("eval.example_kernel") && example_kernel(p) != p.get_string("eval.example_kernel"))
    p.fail("eval.example_kernel",
           "'" + p.get_string("eval.example_kernel") + "' is not in gp.kernels");
  if (p.was_set("eval.example_free_samples") &&
      example_free_samples(p) != p.get_int("eval.example_free_samples"))
    p.fail("eval.example_free_samples",
           std::to_string(p.get_int("eval.example_free_samples")) + " is not in gp.free_samples");
}

std::unique_ptr<StudyPlan> make_plan(const Params& p, const RunEnv& env) {
  if (p.get_string("source") == "synthetic") return std::make_unique<SyntheticPlan>(p, env);
  return std::make_unique<RecordedPlan>(p, env, load_recorded(p, env));
}

}  // namespace occupancy

namespace {
class OccupancyKernelsStudy final : public Study {
 public:
  std::string name() const override { return occupancy::kStudyName; }
  std::string title() const override {
    return "Covariance functions for GP occupancy-grid prediction (thesis ch. 4.1)";
  }
  ParamSchema schema() const override { return occupancy::schema(); }
  void validate(const Params& p) const override { occupancy::validate(p); }
  std::unique_ptr<StudyPlan> plan(const Params& p, const RunEnv& env) const override {
    return occupancy::make_plan(p, env);
  }
  Aggregation aggregate(const Params& p, const TrialTables& t) const override {
    return occupancy::aggregate(p, t);
  }
};
}  // namespace

std::unique_ptr<Study> make_occupancy_kernels_study() {
  return std::make_unique<OccupancyKernelsStudy>();
}

}  // namespace tabletop::studies
