#pragma once
// Study 4's tables and figures: detection per feature set (the splits run here, on the trials'
// segment rows), the repairs and their paired tests, the example scenes' confusion and F1.
#include "segment_entropy/options.hpp"
#include "tabletop/harness/study.hpp"

namespace tabletop::studies::segment_entropy {

harness::Aggregation aggregate(const Options& o, const harness::TrialTables& tables);

}  // namespace tabletop::studies::segment_entropy
