#include "tabletop/harness/agent_process.hpp"

#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <thread>

#include "tabletop/core/error.hpp"
#include "tabletop/core/interrupt.hpp"

extern char** environ;

namespace tabletop::harness {
namespace {

using Clock = std::chrono::steady_clock;

// Whether the process has ended (reaped here).
bool reaped(pid_t pid) {
  int status = 0;
  const pid_t r = waitpid(pid, &status, WNOHANG);
  return r == pid || (r < 0 && errno == ECHILD);
}

}  // namespace

AgentProcess::AgentProcess(std::string command, double timeout_s)
    : command_(std::move(command)), timeout_s_(timeout_s) {
  int sv[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
    throw IoError("agent '" + command_ + "': cannot make its socket: " + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, sv[1], 0);  // dup2 clears close-on-exec
  posix_spawn_file_actions_adddup2(&actions, sv[1], 1);
  std::string sh = "/bin/sh", dash_c = "-c";
  char* argv[] = {sh.data(), dash_c.data(), command_.data(), nullptr};
  const int rc = posix_spawn(&pid_, "/bin/sh", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  close(sv[1]);
  if (rc != 0) {
    close(sv[0]);
    throw IoError("agent '" + command_ + "': cannot start /bin/sh: " + std::strerror(rc));
  }
  fd_ = sv[0];
}

AgentProcess::~AgentProcess() {
  if (fd_ >= 0) {
    shutdown(fd_, SHUT_WR);  // the agent reads the end of its input
    close(fd_);
  }
  if (pid_ <= 0) return;
  const auto t0 = Clock::now();
  while (!reaped(pid_)) {
    if (Clock::now() - t0 > std::chrono::seconds(2)) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

void AgentProcess::fail(const std::string& what) const {
  throw DataError("agent: " + what);  // the run's manifest names its command
}

void AgentProcess::tell(const std::string& line) {
  if (!send_line(line))
    fail("stopped reading its input (" + std::string(std::strerror(errno)) + ")");
}

bool AgentProcess::send_line(const std::string& line) {
  const std::string data = line + "\n";
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(timeout_s_));
  std::size_t sent = 0;
  while (sent < data.size()) {
    check_interrupt();
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0)
      fail("has not read its input for " + seconds_text() + " s (--agent-timeout)");
    pollfd p{fd_, POLLOUT, 0};
    const int r = poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), 200)));
    if (r < 0 && errno != EINTR)
      fail("cannot wait for its input: " + std::string(std::strerror(errno)));
    if (r <= 0) continue;
    const ssize_t n =
        send(fd_, data.data() + sent, data.size() - sent, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n < 0 && (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK)) continue;
    if (n < 0) return false;  // errno says why
    sent += static_cast<std::size_t>(n);
  }
  return true;
}

std::string AgentProcess::seconds_text() const {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", timeout_s_);
  return buf;
}

std::string AgentProcess::ask(const std::string& line, const std::string& what) {
  const std::string stopped =
      "stopped before answering " + what + " (it exited, or closed its input or output)";
  // An agent that stopped reading may still have written its answer before it exited (e.g.
  // `echo nonsense`, which does not read at all): it is read below either way, and when there is
  // none, the end of its output says `stopped`. So which of the write and the exit comes first
  // changes nothing.
  send_line(line);
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(timeout_s_));
  for (;;) {
    if (const auto nl = pending_.find('\n'); nl != std::string::npos) {
      std::string answer = pending_.substr(0, nl);
      pending_.erase(0, nl + 1);
      if (!answer.empty() && answer.back() == '\r') answer.pop_back();
      return answer;
    }
    check_interrupt();
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0)
      fail("no answer to " + what + " within " + seconds_text() +
           " s (--agent-timeout; an agent must flush each answer line)");
    pollfd p{fd_, POLLIN, 0};
    const int r = poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), 200)));
    if (r < 0 && errno != EINTR)
      fail("cannot wait for its answer: " + std::string(std::strerror(errno)));
    if (r <= 0) continue;
    char buf[65536];
    const ssize_t n = recv(fd_, buf, sizeof buf, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(stopped);
    pending_.append(buf, static_cast<std::size_t>(n));
  }
}

void check_agent_speaks_protocol(const std::string& command, double timeout_s,
                                 const std::string& study) {
  using Json = nlohmann::json;
  const auto refuse = [&](const std::string& why) {
    throw DataError("--agent '" + command + "': " + why);
  };
  std::string answer;
  try {
    AgentProcess agent(command, timeout_s);
    answer =
        agent.ask(Json{{"type", "hello"}, {"protocol", kAgentProtocol}, {"study", study}}.dump(),
                  "the hello");
  } catch (const DataError& e) {
    const std::string m = e.what(), prefix = "agent: ";
    refuse(m.rfind(prefix, 0) == 0 ? m.substr(prefix.size()) : m);
  }
  Json reply;
  try {
    reply = Json::parse(answer);
  } catch (const Json::exception&) {
    refuse("its answer to the hello is not JSON: '" + answer.substr(0, 80) + "'");
  }
  if (!reply.is_object() || reply.value("protocol", Json()) != kAgentProtocol ||
      reply.value("ready", Json()) != true)
    refuse("its answer to the hello is not {\"protocol\": \"" + std::string(kAgentProtocol) +
           "\", \"ready\": true}: '" + answer.substr(0, 80) + "'");
}

}  // namespace tabletop::harness
