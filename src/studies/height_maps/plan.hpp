#pragma once
// The trials of study 3: (scene, resolution, recognition) on synthetic table tops, every method
// predicting every cell against the truth; or one trial per recorded cloud, every method
// predicting held-out observed cells (k-fold). A trial returns one row per method.
#include <memory>
#include <string>

#include "height_maps/options.hpp"
#include "tabletop/harness/study.hpp"

namespace tabletop::studies::height_maps {

/// A lower bound on one trial's peak memory for maps of `cells` cells of edge `cell_m`: the larger
/// of the voxel phase (when `voxels`: the dense vote block, ceil(votes.max_height_m / cell_m)
/// voxels per cell at 6 bytes) and the GP phase (the exact subset GP's prediction of `queries`
/// cells at once: two n x queries matrices while its cross covariance is made, n =
/// gp.free_samples + gp.occupied_samples, and its fit's seven n x n matrices), plus ten doubles per
/// cell for the maps. The compact GP's sparse Cholesky factor over every observed cell comes on
/// top: its fill depends on the learned length scale, so it is not estimated. A run whose lower
/// bound exceeds the machine cannot succeed, which is what the check needs. `key` is the config key
/// that sets the cells (named when the run is refused).
harness::MemoryEstimate trial_memory(const Options& o, double cells, double queries, double cell_m,
                                     bool voxels, const std::string& key);

/// trial_memory of a synthetic trial (prediction or exploration) at the largest of
/// grid.resolutions, every cell queried.
harness::MemoryEstimate synthetic_trial_memory(const Options& o);

/// The plan of a run; reads and fuses the recorded clouds first in the recorded mode.
std::unique_ptr<harness::StudyPlan> make_plan(const Options& o, const Params& p,
                                              const harness::RunEnv& env);

}  // namespace tabletop::studies::height_maps
