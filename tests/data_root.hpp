#pragma once
// Where the tests find the recorded data: $TABLETOP_DATA, else the build's default
// (../shared/data beside the checkout). Tests that need it skip when it is absent.
#include <cstdlib>
#include <filesystem>

namespace tabletop::testing {

inline std::filesystem::path test_data_root() {
  if (const char* e = std::getenv("TABLETOP_DATA"); e && *e) return e;
  return TABLETOP_DEFAULT_DATA_ROOT;
}

}  // namespace tabletop::testing
