#pragma once
// Internal to synth: the one-line messages of invalid arguments ("function: field = value
// (constraint)").
#include <Eigen/Core>
#include <sstream>
#include <stdexcept>
#include <string>

namespace tabletop::synth::detail {

inline std::string to_text(double value) {
  std::ostringstream os;
  os << value;
  return os.str();
}

inline std::string to_text(const Eigen::Vector3d& v) {
  return "(" + to_text(v.x()) + ", " + to_text(v.y()) + ", " + to_text(v.z()) + ")";
}

[[noreturn]] inline void fail(const char* function, const std::string& field,
                              const std::string& value, const std::string& constraint) {
  throw std::invalid_argument(std::string(function) + ": " + field + " = " + value + " (" +
                              constraint + ")");
}

}  // namespace tabletop::synth::detail
