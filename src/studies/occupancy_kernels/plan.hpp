#pragma once
// The trials of study 1: (scene, free-sample count, kernel), on synthetic scenes scored against
// the truth behind the occluders, or on recorded clouds scored on held-out observed cells.
#include <memory>
#include <string>
#include <vector>

#include "occupancy_kernels/options.hpp"
#include "tabletop/harness/study.hpp"

namespace tabletop::studies::occupancy_kernels {

/// The log-hyperparameter columns of trials.csv (the union over all kernels).
const std::vector<std::string>& hyperparameter_columns();

/// The plan of a run; reads and grids the recorded clouds first in the recorded mode.
std::unique_ptr<harness::StudyPlan> make_plan(const Options& o, const Params& p,
                                              const harness::RunEnv& env);

}  // namespace tabletop::studies::occupancy_kernels
