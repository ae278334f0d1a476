#pragma once
// Study 5 (thesis ch. 6, sec. 7.3.1): symmetry-based completion of unknown objects, Poisson
// meshing with and without plausibility, mesh deviation from the truth.
#include <memory>

#include "tabletop/harness/study.hpp"

namespace tabletop::studies::shape_completion {

std::unique_ptr<harness::Study> make_study();

}  // namespace tabletop::studies::shape_completion
