#pragma once
// Progress of long work on stderr: "label: done/total (pct) elapsed, ETA". On a terminal the line
// is redrawn in place (at most 5 times a second); otherwise a line is written every few seconds.
// A Heartbeat keeps a slow stage from being silent.
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <ostream>
#include <string>
#include <thread>

namespace tabletop {

class Progress {
 public:
  Progress(std::string label, std::size_t total, std::ostream& out, bool is_terminal,
           double log_interval_s = 5.0, bool quiet = false);
  /// Progress on std::cerr, a terminal when stderr is one. Silent when `quiet`.
  static Progress on_stderr(std::string label, std::size_t total, bool quiet = false);

  void advance(std::size_t count = 1);
  /// Rewrites the line when nothing was written for `quiet_s` seconds (a Heartbeat calls it
  /// while long trials run, so the elapsed time moves even when no trial finishes).
  void beat(double quiet_s);
  /// Counts `count` items as done without time spent on them (trials taken from an interrupted
  /// run): they fill the count but not the rate the ETA is estimated from.
  void skip(std::size_t count);
  /// Final line (always written, unless quiet).
  void finish();
  double elapsed_s() const;

 private:
  void print_locked(bool final);
  std::string label_;
  std::size_t total_, done_ = 0, skipped_ = 0;
  std::ostream* out_;
  bool terminal_, quiet_ = false, finished_ = false;
  double interval_s_;
  std::chrono::steady_clock::time_point start_, last_print_;
  std::mutex mutex_;
};

/// While it lives, calls `beat(elapsed seconds)` every `interval_s` from a thread of its own
/// (the first call one interval after construction): a slow stage says it is still working.
/// The destructor stops the thread at once.
class Heartbeat {
 public:
  Heartbeat(double interval_s, std::function<void(double)> beat);
  ~Heartbeat();
  Heartbeat(const Heartbeat&) = delete;
  Heartbeat& operator=(const Heartbeat&) = delete;

 private:
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

/// "1h02m", "3m05s", "12.3s".
std::string format_duration(double seconds);

}  // namespace tabletop
