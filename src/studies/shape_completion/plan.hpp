#pragma once
// The trials of study 5: every (object, orientation) is one partial view, completed by each
// symmetry search and meshed by every method; one row per (search, method).
#include <memory>

#include "shape_completion/options.hpp"
#include "tabletop/harness/study.hpp"

namespace tabletop::studies::shape_completion {

/// The plan of a run; loads the objects first (bad meshes are DataErrors naming the entry).
std::unique_ptr<harness::StudyPlan> make_plan(const Options& o, const Params& p,
                                              const harness::RunEnv& env);

}  // namespace tabletop::studies::shape_completion
