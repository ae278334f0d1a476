#pragma once
// Study 1's tables and figures, derived from the trial tables alone (so `tabletop report` can
// redo them): AUC per kernel, sample count and subset; the thesis's kernel table; the GP against
// the camera-only grid and kernel against kernel (exact Wilcoxon, Holm); learned
// hyperparameters and optimiser outcomes; vertically averaged ROC curves; timings.
#include "occupancy_kernels/options.hpp"
#include "tabletop/harness/study.hpp"

namespace tabletop::studies::occupancy_kernels {

harness::Aggregation aggregate(const Options& o, const harness::TrialTables& tables);

}  // namespace tabletop::studies::occupancy_kernels
