#pragma once
// Study 3's tables and figures, derived from the trial tables alone: every metric per
// resolution, recognition and method; the thesis's method table (SMSE and MSLL, mean ± std);
// prediction times; per-scene box plots and the example map (synthetic), or the held-out scores
// of recorded scenes.
#include "height_maps/options.hpp"
#include "tabletop/harness/study.hpp"

namespace tabletop::studies::height_maps {

harness::Aggregation aggregate(const Options& o, const harness::TrialTables& tables);

}  // namespace tabletop::studies::height_maps
