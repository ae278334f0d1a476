#pragma once
#include <memory>

#include "segment_entropy/options.hpp"
#include "tabletop/harness/study.hpp"

namespace tabletop::studies::segment_entropy {

/// The trials: one per scene of each source (synthetic scenes 0 .. scenes - 1, every mOSD file,
/// every YCB-Video frame); the ranking classifier of the dialog is trained here, once.
std::unique_ptr<harness::StudyPlan> make_plan(const Options& o, const Params& p,
                                              const harness::RunEnv& env);

}  // namespace tabletop::studies::segment_entropy
