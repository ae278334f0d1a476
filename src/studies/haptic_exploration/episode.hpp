#pragma once
// One exploration of one scene: from the camera's map, the finger moves cell by cell along the
// strategy's plans, each move one haptic measurement; the map (the occupancy grid, or the GP map
// on its evidence) is updated after every measurement and scored every eval.every steps.
#include <cstdint>
#include <string>
#include <vector>

#include "grid_scenes/grid_scenes.hpp"
#include "haptic_exploration/methods.hpp"
#include "haptic_exploration/options.hpp"
#include "tabletop/explore/coverage.hpp"
#include "tabletop/explore/roadmap.hpp"
#include "tabletop/harness/study.hpp"

namespace tabletop::studies::haptic_exploration {

/// The map's state at one step count.
struct Checkpoint {
  int step = 0;
  double auc_all = 0, auc_unknown = 0;  // against the truth; unknown: cells unseen by the camera
  double variance_sum = 0;              // sum over cells of p (1 - p) of the map
  double latent_variance_sum = 0;       // the GP model's sum of latent variances (NaN for og)
  int path_length = 0, replans = 0, contacts = 0, plans = 0;
};

/// A snapshot of the example scene's exploration for the figures.
struct Frame {
  int step = 0;
  std::vector<double> p;             // map p(occ) per cell
  std::vector<std::size_t> visited;  // cells the finger measured so far, in order
  std::vector<std::size_t> plan;     // the current plan's remaining cells
};

struct Episode {
  std::vector<Checkpoint> checkpoints;  // step 0 (the camera's map), then every eval.every
  int steps = 0;                        // measurements made (< budget when it stopped early)
  std::string stop = "budget";          // budget | covered (nothing unknown) | unreachable (STC) |
                                        // no_reachable_goal (roadmap)
  int false_alarms = 0;                 // contacts at free cells
  int gp_updates = 0, newton_iterations = 0, gp_points = 0;
  // The GP model's record: the one-off hyperparameter fit's outcome (Ceres' status, or FIXED)
  // and the updates whose Newton search stopped short of its tolerance or whose B did not factor.
  std::string fit_status;
  int unconverged_updates = 0, not_pd_updates = 0;
  double fit_s = 0, update_s = 0, predict_s = 0, plan_s = 0;
  std::vector<double> log_hyperparameters;  // the one-off fit's (GP model)
  std::vector<std::string> hyperparameter_names;
  std::vector<Frame> frames;    // example scene only
  std::string first_plan_json;  // example scene only: the first plan, for its figure
};

struct EpisodeSetup {
  const Options& options;
  const grid_scenes::GridScene& scene;
  const Strategy* strategy;  // a built-in strategy, or nullptr: the outside agent plans
  bool gp_model = false;
  std::string kernel;      // GP model's kernel
  std::uint64_t seed = 1;  // the run's master seed
  std::size_t scene_index = 0;
  bool example = false;                            // record frames and the first plan
  const harness::ExternalMethod* agent = nullptr;  // the outside agent (`score --agent`)
  std::string trial;                               // the agent's name of the trial
};

Episode explore_scene(const EpisodeSetup& setup);

/// The seed of a scene's roadmap draws (and of an outside agent's): every strategy and scene
/// model of the scene gets the same.
std::uint64_t planner_seed(std::uint64_t seed, std::size_t scene);

/// The arm's cell at the start: the observed free cell nearest `anchor` (the scene's arm anchor,
/// beside the camera; cell (w, v) at (w, v)), or the cell nearest it when none is free.
std::size_t start_cell(const maps::OccupancyGrid& camera, const Eigen::Vector2d& anchor);

}  // namespace tabletop::studies::haptic_exploration
