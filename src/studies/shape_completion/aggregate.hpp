#pragma once
// Study 5's tables and figures, derived from the trial tables alone: deviation, faces and
// centroid error per search and method, per object and per orientation (box-plot data), the
// Bayesian linear fit of deviation against plausibility, stage timings.
#include "shape_completion/options.hpp"
#include "tabletop/harness/study.hpp"

namespace tabletop::studies::shape_completion {

harness::Aggregation aggregate(const Options& o, const harness::TrialTables& tables);

}  // namespace tabletop::studies::shape_completion
