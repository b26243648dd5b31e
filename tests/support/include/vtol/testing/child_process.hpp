// Test support: start one of the project's executables as a real child process, read its
// stdout line by line with a timeout, signal it, and collect its exit status. Used by the
// multi-process tests (real DDS between real processes); never by production code.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace vtol::testing {

class ChildProcess {
 public:
  // argv[0] is a path (e.g. bin_path("vtol-topic")). stderr is inherited (shows in ctest).
  explicit ChildProcess(std::vector<std::string> argv, std::vector<std::string> extra_env = {});
  ~ChildProcess();  // kills (SIGKILL) and reaps a child still running
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  // Next stdout line, or nullopt on timeout or end of output.
  std::optional<std::string> read_line(std::chrono::milliseconds timeout);
  // Reads lines until one contains `text`; returns it, or nullopt on timeout.
  std::optional<std::string> wait_for_line(const std::string& text, std::chrono::milliseconds timeout);
  void signal(int sig);
  // Waits for exit; returns the exit code (128+signal when killed), nullopt on timeout.
  std::optional<int> wait(std::chrono::milliseconds timeout);
  bool running();

 private:
  pid_t pid_ = -1;
  int stdout_fd_ = -1;
  std::string buffer_;
  std::optional<int> exit_code_;
};

// Absolute path of a built executable in build/bin.
std::string bin_path(const std::string& name);
// Gives this test process (and every child it starts) a DDS domain of its own, so tests
// running in parallel never see each other's samples. Returns the domain id.
int isolate_dds_domain();

}  // namespace vtol::testing
