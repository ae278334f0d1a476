#pragma once
// Study 1 (thesis ch. 4.1, appendix A): which covariance function predicts a partially observed
// table-top occupancy grid best, by GP classification with the Laplace approximation.
#include <memory>

#include "tabletop/studies/study.hpp"

namespace tabletop::studies {

std::unique_ptr<Study> make_occupancy_kernels_study();

}  // namespace tabletop::studies
