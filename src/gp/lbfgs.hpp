#pragma once
// Internal to gp: minimising a negative log marginal likelihood with Ceres' L-BFGS line search,
// shared by the classifier and the regressor.
#include <ceres/ceres.h>

#include <Eigen/Core>

#include "tabletop/gp/classifier.hpp"

namespace tabletop::gp::detail {

/// Minimises `objective` (owned by Ceres from here on) from `theta`, which is left at the best
/// accepted point (or back at the start if that is not finite). Fills the report's status,
/// message, iterations and initial_lml; the caller adds its own counters.
HyperFitReport minimise_lbfgs(ceres::FirstOrderFunction* objective, Eigen::VectorXd& theta,
                              const HyperFitOptions& options);

}  // namespace tabletop::gp::detail
