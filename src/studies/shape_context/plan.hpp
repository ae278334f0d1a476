#pragma once
// The trials of study 7: one per training set, every model trained on its balanced patches and
// scored on the test patches, the repeatability images and their degraded masks; one row per
// model.
#include <memory>

#include "shape_context/options.hpp"
#include "tabletop/harness/study.hpp"

namespace tabletop::studies::shape_context {

/// The plan of a run; reads the Jacquard views first with images.test: jacquard.
std::unique_ptr<harness::StudyPlan> make_plan(const Options& o, const Params& p,
                                              const harness::RunEnv& env);

}  // namespace tabletop::studies::shape_context
