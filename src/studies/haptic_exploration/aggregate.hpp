#pragma once
// Study 2's tables and figures, derived from the trial tables alone: the map's AUC and
// uncertainty over steps (mean, std and interval across scenes), at the report steps, PRM-U3
// against STC, U1 and U2 paired by scene, the area under the AUC-over-steps curve, exploration
// statistics (path, replans, contacts), the GP updates' cost.
#include "haptic_exploration/options.hpp"
#include "tabletop/harness/study.hpp"

namespace tabletop::studies::haptic_exploration {

harness::Aggregation aggregate(const Options& o, const harness::TrialTables& tables);

}  // namespace tabletop::studies::haptic_exploration
