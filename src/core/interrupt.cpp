#include "tabletop/core/interrupt.hpp"

#include <unistd.h>

#include <csignal>

namespace tabletop {
namespace {

volatile std::sig_atomic_t g_signal = 0;
struct sigaction g_old_int, g_old_term;

extern "C" void on_signal(int sig) {
  if (g_signal != 0) {  // the second one: stop now
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  g_signal = sig;
  static const char kMessage[] =
      "\ntabletop: stopping; finished trials are kept (signal again to stop at once)\n";
  const ssize_t unused = ::write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
  (void)unused;
}

}  // namespace

InterruptScope::InterruptScope() {
  g_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a blocking wait returns EINTR and the loop checks the flag
  sigaction(SIGINT, &sa, &g_old_int);
  sigaction(SIGTERM, &sa, &g_old_term);
}

InterruptScope::~InterruptScope() {
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
}

int interrupt_signal() { return g_signal; }

void check_interrupt() {
  if (const int s = g_signal) throw Interrupted(s, "interrupted by " + signal_name(s));
}

std::string signal_name(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(signal);
}

void set_interrupt_for_testing(int signal) { g_signal = signal; }

}  // namespace tabletop
