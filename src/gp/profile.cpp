#include "tabletop/gp/profile.hpp"

#include <ctime>

namespace tabletop::gp {
namespace {

thread_local LaplaceProfile* sink = nullptr;
thread_local ProfileTimer* innermost = nullptr;  // the running timer nested deepest

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

LaplaceProfile* set_laplace_profile(LaplaceProfile* s) {
  LaplaceProfile* previous = sink;
  sink = s;
  return previous;
}

LaplaceProfile* laplace_profile() { return sink; }

ProfileTimer::ProfileTimer(double LaplaceProfile::*slot) : sink_(sink), slot_(slot) {
  if (!sink_) return;
  parent_ = innermost;
  innermost = this;
  start_ = thread_cpu_seconds();
}

ProfileTimer::~ProfileTimer() {
  if (!sink_) return;
  const double elapsed = thread_cpu_seconds() - start_;
  sink_->*slot_ += elapsed - nested_;
  if (parent_) parent_->nested_ += elapsed;
  innermost = parent_;
}

}  // namespace tabletop::gp
