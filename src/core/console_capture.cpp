#include "tabletop/core/console_capture.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace tabletop {

ConsoleCapture::ConsoleCapture() {
  std::FILE* tmp = std::tmpfile();
  if (!tmp) return;
  file_ = ::dup(::fileno(tmp));
  std::fclose(tmp);  // the dup keeps the (already unlinked) file open
  if (file_ < 0) return;
  std::cout.flush();
  std::cerr.flush();
  std::fflush(stdout);
  std::fflush(stderr);
  saved_out_ = ::dup(STDOUT_FILENO);
  saved_err_ = ::dup(STDERR_FILENO);
  if (saved_out_ < 0 || saved_err_ < 0 || ::dup2(file_, STDOUT_FILENO) < 0 ||
      ::dup2(file_, STDERR_FILENO) < 0) {
    finish();
  }
}

ConsoleCapture::~ConsoleCapture() { finish(); }

std::string ConsoleCapture::finish() {
  if (file_ < 0) return text_;
  std::cout.flush();
  std::cerr.flush();
  std::fflush(stdout);
  std::fflush(stderr);
  if (saved_out_ >= 0) {
    ::dup2(saved_out_, STDOUT_FILENO);
    ::close(saved_out_);
  }
  if (saved_err_ >= 0) {
    ::dup2(saved_err_, STDERR_FILENO);
    ::close(saved_err_);
  }
  saved_out_ = saved_err_ = -1;
  char buf[4096];
  ::lseek(file_, 0, SEEK_SET);
  for (ssize_t n; text_.size() < 65536 && (n = ::read(file_, buf, sizeof buf)) > 0;)
    text_.append(buf, static_cast<std::size_t>(n));
  ::close(file_);
  file_ = -1;
  return text_;
}

}  // namespace tabletop
