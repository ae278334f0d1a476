#pragma once
// The trials of study 2: scene x strategy x scene model (the occupancy grid, or the GP map with
// each kernel); one row per trial, the map's scores every eval.every steps as curves.
#include <memory>

#include "haptic_exploration/options.hpp"
#include "tabletop/harness/study.hpp"

namespace tabletop::studies::haptic_exploration {

std::unique_ptr<harness::StudyPlan> make_plan(const Options& o, const Params& p,
                                              const harness::RunEnv& env);

}  // namespace tabletop::studies::haptic_exploration
