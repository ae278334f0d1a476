#pragma once
// What the fuzz targets share: the input written to a file of the loader's kind (the loaders read
// paths), and the rule that a loader may only reject input with a tabletop::Error (a one-line
// bad-input error, exit 2 in the CLI). Any other exception, a crash, a leak-free hang or a
// sanitizer report is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "tabletop/core/error.hpp"

namespace tabletop::fuzz {

/// `bytes` as <tmp>/tabletop-fuzz-<pid>-<name> (rewritten on every input).
inline std::filesystem::path as_file(const std::uint8_t* data, std::size_t size,
                                     const std::string& name) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() /
                                  ("tabletop-fuzz-" + std::to_string(::getpid()) + "-" + name);
  std::ofstream(p, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return p;
}

/// Runs `load`; a tabletop::Error is the expected rejection.
template <class F>
void expect_only_bad_input_errors(F&& load) {
  try {
    load();
  } catch (const tabletop::Error&) {
  }
}

}  // namespace tabletop::fuzz
