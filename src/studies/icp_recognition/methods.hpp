#pragma once
// The registration targets study 6 compares, registered once (name -> the points and weights
// ICP registers every model to): the original cloud after outlier removal, the completed cloud,
// and the completed cloud with every point weighted by its plausibility (weighted ICP).
#include <Eigen/Core>
#include <vector>

#include "tabletop/harness/method_table.hpp"
#include "tabletop/shape/completion.hpp"

namespace tabletop::studies::icp_recognition {

struct Target {
  std::vector<Eigen::Vector3d> points;
  std::vector<double> weights;  // empty: plain ICP
};

/// A view's completion and the seeded subsets of its points every target draws from.
struct TargetSource {
  const shape::Completion& completion;
  const std::vector<std::size_t>& original;   // indices into completion.original
  const std::vector<std::size_t>& completed;  // indices into completion.points (shared by the
                                              // completed and weighted targets)
};

using MakeTarget = Target (*)(const TargetSource& source);
const harness::MethodTable<MakeTarget>& targets();

}  // namespace tabletop::studies::icp_recognition
