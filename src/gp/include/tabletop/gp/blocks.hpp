#pragma once
// How many points (data or test) the GP regressors hold a cross-covariance for at a time: their
// memory is O(block x n) however many points there are. height-maps' memory estimate reads them.
#include <Eigen/Core>

namespace tabletop::gp {

// regression_predict's test points.
inline constexpr Eigen::Index kExactPredictionBlock = 1024;
// SR and FITC, data and test points: an m x 4096 block is 32 MB at m = 1000 inducing inputs.
inline constexpr Eigen::Index kSparseBlock = 4096;

}  // namespace tabletop::gp
