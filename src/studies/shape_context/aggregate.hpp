#pragma once
// Study 7's tables and figures, derived from the trial tables alone: best accuracy and AUC in
// the thesis's layout (training sets x models), repeatability, robustness to degraded masks,
// ROC curves and the probability maps.
#include "shape_context/options.hpp"
#include "tabletop/harness/study.hpp"

namespace tabletop::studies::shape_context {

harness::Aggregation aggregate(const Options& o, const harness::TrialTables& tables);

}  // namespace tabletop::studies::shape_context
