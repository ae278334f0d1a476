#pragma once
// The trials of study 3: (scene, resolution, recognition) on synthetic table tops, every method
// predicting every cell against the truth; or one trial per recorded cloud, every method
// predicting held-out observed cells (k-fold). A trial returns one row per method.
#include <memory>

#include "height_maps/options.hpp"
#include "tabletop/harness/study.hpp"

namespace tabletop::studies::height_maps {

/// The plan of a run; reads and fuses the recorded clouds first in the recorded mode.
std::unique_ptr<harness::StudyPlan> make_plan(const Options& o, const Params& p,
                                              const harness::RunEnv& env);

}  // namespace tabletop::studies::height_maps
