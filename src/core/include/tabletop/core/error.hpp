#pragma once
// Error types for bad input. Algorithm outcomes (non-convergence, jitter) are not errors: they are
// returned in result structs. The CLI prints what() on one line and exits with status 2.
#include <stdexcept>
#include <string>

namespace tabletop {

/// Base of every bad-input error; what() is one line naming the file/key/field and the value.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// A configuration file or --set override is invalid (unknown key, wrong type, out of range).
class ConfigError : public Error {
 public:
  using Error::Error;
};

/// A data file (cloud, mesh, image, table) is missing, unreadable or malformed.
class DataError : public Error {
 public:
  using Error::Error;
};

/// A result could not be written (permissions, existing run directory without --force).
class IoError : public Error {
 public:
  using Error::Error;
};

}  // namespace tabletop
