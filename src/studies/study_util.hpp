#pragma once
// Small helpers every study's trial and report code uses (internal).
#include <chrono>
#include <sstream>
#include <string>

namespace tabletop::studies::detail {

using Clock = std::chrono::steady_clock;

/// Wall time since `t` [s].
inline double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

/// A number as the shortest stream text ("45", "0.02", "-2.5"): for labels and file names.
inline std::string number_text(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace tabletop::studies::detail
