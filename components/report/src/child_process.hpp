#pragma once
// One component of the chain as a child process of conbe-report: started with fork/exec, its output
// (stdout and stderr) to a log file, killed with the parent (PR_SET_PDEATHSIG) so no orphan is left,
// stopped with SIGTERM then SIGKILL by the destructor.

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace conbe::report {

class ChildProcess {
 public:
  /// Throws std::runtime_error if the executable cannot be started.
  ChildProcess(std::string name, std::vector<std::string> argv, const std::string& log_path);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] pid_t pid() const { return pid_; }
  /// The exit code (128 + signal when killed) once it has exited, without blocking.
  [[nodiscard]] std::optional<int> poll();
  /// SIGTERM, up to `grace` for it to exit, then SIGKILL. Returns the exit code.
  int stop(std::chrono::milliseconds grace = std::chrono::milliseconds(5000));

 private:
  std::string name_;
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
};

}  // namespace conbe::report
