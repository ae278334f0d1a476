#pragma once
// The studies whose ci.yaml the per-study CLI tests run, and their gtest-safe names.
#include <gtest/gtest.h>

#include <string>

namespace tabletop::testing {

inline auto every_study() {
  return ::testing::Values("occupancy-kernels", "height-maps", "segment-entropy",
                           "shape-completion", "icp-recognition", "shape-context",
                           "haptic-exploration", "example");
}

inline std::string study_test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  for (auto& c : name)
    if (c == '-') c = '_';
  return name;
}

}  // namespace tabletop::testing
