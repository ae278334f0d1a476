#pragma once
// An outside method that acts (`tabletop score CONFIG --agent CMD`): a child process that reads
// one request per line on its standard input and writes one answer per line on its standard
// output (JSON lines; the protocol of each interactive study is in docs/external-methods.md).
// The process runs `/bin/sh -c CMD`; its standard input and output are one end of a socket
// pair, its standard error is tabletop's.
#include <sys/types.h>
#include <string>

namespace tabletop::harness {

/// The protocol's name: the hello request carries it and the answer must repeat it.
inline constexpr const char* kAgentProtocol = "tabletop-agent-1";

class AgentProcess {
 public:
  /// Starts `command`; IoError when it cannot be started. `timeout_s` bounds each answer.
  AgentProcess(std::string command, double timeout_s);
  ~AgentProcess();  // ends the agent's input, waits for it briefly, then kills it
  AgentProcess(const AgentProcess&) = delete;
  AgentProcess& operator=(const AgentProcess&) = delete;

  /// Sends one line (without its newline). DataError "agent: ..." when the agent has stopped
  /// reading, or has not read for the timeout.
  void tell(const std::string& line);
  /// Sends one line and returns the agent's next line (without its newline). DataError "agent:
  /// ..." naming `what` (e.g. "plan 3") when it exits, closes its output or does not answer
  /// within the timeout.
  std::string ask(const std::string& line, const std::string& what);
  const std::string& command() const { return command_; }

 private:
  [[noreturn]] void fail(const std::string& what) const;
  // Sends one line; false when the agent has stopped reading (errno says why); DataError when it
  // has not read for the timeout.
  bool send_line(const std::string& line);
  std::string seconds_text() const;  // the timeout, as written
  std::string command_;
  double timeout_s_;
  int fd_ = -1;
  pid_t pid_ = -1;
  std::string pending_;  // read but not yet returned (after the last newline)
};

/// Starts `command` and asks it the hello request of the protocol; DataError "--agent 'CMD':
/// ..." unless it answers {"protocol": "tabletop-agent-1", "ready": true}.
void check_agent_speaks_protocol(const std::string& command, double timeout_s,
                                 const std::string& study);

}  // namespace tabletop::harness
