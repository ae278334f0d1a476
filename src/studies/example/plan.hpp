#pragma once
// The template study's trials: scene x camera height, one row per method.
#include <memory>

#include "example/options.hpp"
#include "tabletop/harness/study.hpp"

namespace tabletop::studies::example {

std::unique_ptr<harness::StudyPlan> make_plan(const Options& o, const Params& p,
                                              const harness::RunEnv& env);

}  // namespace tabletop::studies::example
