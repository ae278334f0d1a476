#pragma once
// The template study's table and figure, from the trial tables alone.
#include "example/options.hpp"
#include "tabletop/harness/study.hpp"

namespace tabletop::studies::example {

harness::Aggregation aggregate(const Options& o, const harness::TrialTables& tables);

}  // namespace tabletop::studies::example
