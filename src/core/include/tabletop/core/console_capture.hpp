#pragma once
// Third-party code that prints to the console (PCL's Poisson reconstruction writes "Vertex pair
// not in list" to stderr; PCL's PCD reader warns there): a scope that sends file descriptors 1
// and 2 to a temporary file, so the user sees only tabletop's own messages, and keeps what was
// written for a caller that wants to report it.
//
// The redirection is process-wide: use it where no other thread writes to the console (loaders
// before the trials start, or a worker process's own trial).
#include <string>

namespace tabletop {

class ConsoleCapture {
 public:
  ConsoleCapture();   // starts capturing (a no-op if the temporary file cannot be made)
  ~ConsoleCapture();  // restores the console
  ConsoleCapture(const ConsoleCapture&) = delete;
  ConsoleCapture& operator=(const ConsoleCapture&) = delete;

  /// Restores the console now and returns what was written since the capture began (at most
  /// the first 64 KiB).
  std::string finish();

 private:
  int saved_out_ = -1, saved_err_ = -1, file_ = -1;
  std::string text_;
};

}  // namespace tabletop
