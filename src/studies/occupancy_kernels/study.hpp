#pragma once
// Study 1 (thesis ch. 4.1, appendix A): which covariance function predicts a partially observed
// table-top occupancy grid best, by GP classification with the Laplace approximation.
#include <memory>

#include "tabletop/harness/study.hpp"

namespace tabletop::studies::occupancy_kernels {

std::unique_ptr<harness::Study> make_study();

}  // namespace tabletop::studies::occupancy_kernels
