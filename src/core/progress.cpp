#include "tabletop/core/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>

namespace tabletop {

std::string format_duration(double s) {
  char buf[32];
  if (!std::isfinite(s) || s < 0) return "?";
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%.1fs", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%dm%02ds", int(s) / 60, int(s) % 60);
  else
    std::snprintf(buf, sizeof buf, "%dh%02dm", int(s) / 3600, (int(s) % 3600) / 60);
  return buf;
}

Progress::Progress(std::string label, std::size_t total, std::ostream& out, bool is_terminal,
                   double log_interval_s, bool quiet)
    : label_(std::move(label)),
      total_(total),
      out_(&out),
      terminal_(is_terminal),
      quiet_(quiet),
      interval_s_(is_terminal ? 0.2 : log_interval_s),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

Progress Progress::on_stderr(std::string label, std::size_t total, bool quiet) {
  return Progress(std::move(label), total, std::cerr, isatty(STDERR_FILENO) == 1, 5.0, quiet);
}

double Progress::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::advance(std::size_t count) {
  std::lock_guard<std::mutex> lock(mutex_);
  done_ += count;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_print_).count() >= interval_s_) {
    last_print_ = now;
    print_locked(false);
  }
}

void Progress::beat(double quiet_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  if (finished_ || std::chrono::duration<double>(now - last_print_).count() < quiet_s) return;
  last_print_ = now;
  print_locked(false);
}

Heartbeat::Heartbeat(double interval_s, std::function<void(double)> beat) {
  const auto start = std::chrono::steady_clock::now();
  thread_ = std::thread([this, interval_s, start, beat = std::move(beat)] {
    std::unique_lock<std::mutex> lock(mutex_);
    const auto period = std::chrono::duration<double>(interval_s);
    auto next = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
    while (!wake_.wait_until(lock, next, [this] { return stop_; })) {
      lock.unlock();
      beat(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      lock.lock();
      next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
    }
  });
}

Heartbeat::~Heartbeat() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void Progress::skip(std::size_t count) {
  std::lock_guard<std::mutex> lock(mutex_);
  done_ += count;
  skipped_ += count;
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  print_locked(true);
}

void Progress::print_locked(bool final) {
  if (quiet_) return;
  const double elapsed = elapsed_s();
  const std::size_t timed = done_ - skipped_;
  const double eta = timed ? elapsed * static_cast<double>(total_ - done_) / timed : NAN;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s: %zu/%zu (%.0f%%) elapsed %s, ETA %s", label_.c_str(), done_,
                total_, total_ ? 100.0 * done_ / total_ : 100.0, format_duration(elapsed).c_str(),
                final ? "0s" : format_duration(eta).c_str());
  if (terminal_) {
    *out_ << "\r" << buf << "\x1b[K";
    if (final) *out_ << "\n";
  } else {
    *out_ << buf << "\n";
  }
  out_->flush();
}

}  // namespace tabletop
