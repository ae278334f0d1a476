#include "icp_recognition/methods.hpp"

#include "icp_recognition/options.hpp"

namespace tabletop::studies::icp_recognition {
namespace {

Target original(const TargetSource& s) {
  Target t;
  for (auto k : s.original) t.points.push_back(s.completion.original[k]);
  return t;
}

Target completed(const TargetSource& s) {
  Target t;
  for (auto k : s.completed) t.points.push_back(s.completion.points[k]);
  return t;
}

Target weighted(const TargetSource& s) {
  Target t = completed(s);
  for (auto k : s.completed) t.weights.push_back(s.completion.plausibility[k]);
  return t;
}

}  // namespace

const harness::MethodTable<MakeTarget>& targets() {
  static const harness::MethodTable<MakeTarget> kTable{
      {"original", &original}, {"completed", &completed}, {"weighted", &weighted}};
  return kTable;
}

const std::vector<std::string>& target_names() { return targets().names(); }

}  // namespace tabletop::studies::icp_recognition
