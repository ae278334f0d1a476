#pragma once
// The template study's method table: name -> one call that predicts the heights of the query
// cells from the seen ones. Both the trial code and the `methods` key's choices read it, so
// adding a method touches this table only.
#include <Eigen/Core>
#include <vector>

#include "tabletop/harness/method_table.hpp"

namespace tabletop::studies::example {

/// Heights at `x_query` from the seen heights `y` at `x` (positions [m], increasing).
using Predict = std::vector<double> (*)(const Eigen::VectorXd& x, const Eigen::VectorXd& y,
                                        const Eigen::VectorXd& x_query);

const harness::MethodTable<Predict>& methods();

}  // namespace tabletop::studies::example
