#pragma once
// Study 6's tables and figures, derived from the trial tables alone: pose errors of the true
// model per target and initial pose, recognition by registration (rates with Wilson intervals,
// the thesis's table, confusion, per-class F1, exact McNemar tests between targets), the
// convergence basin by ADD-S and by ADD, and registration times.
#include "icp_recognition/options.hpp"
#include "tabletop/harness/study.hpp"

namespace tabletop::studies::icp_recognition {

harness::Aggregation aggregate(const Options& o, const harness::TrialTables& tables);

}  // namespace tabletop::studies::icp_recognition
