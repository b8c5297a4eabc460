#pragma once
// A child process: started with fork/exec from a SpawnOptions, owned by this object (the destructor
// stops it when it still runs: SIGTERM, then SIGKILL, and reaps it, so none is left behind).
//
// The child starts with nothing blocked and SIGPIPE at its default: a parent that blocks signals for
// a signalfd or ignores SIGPIPE (conbe-launch, so that `conbe-launch ... | head` cannot kill it) does
// not pass that on. Between fork and exec the child calls only async-signal-safe functions (the
// parent may run threads); everything it needs (arguments, environment, messages) is built before.
// An executable that cannot be run (or a working folder that does not exist) is a child that prints
// why on its output and exits with code 127, as a shell does.

#include "conbe/process/exit_status.hpp"

#include <sys/types.h>

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace conbe::process {

/// Where the child's stdout and stderr go (both to the same place).
enum class Output {
  Inherit,  // this process's
  Pipe,     // a pipe this object reads (read_output)
  File,     // SpawnOptions::output_file, created or truncated
};

struct SpawnOptions {
  std::vector<std::string> argv;                 // argv[0]: the executable's path (no PATH search)
  std::map<std::string, std::string> env;        // added to (or replacing in) this process's environment
  std::string working_dir;                       // empty: this process's
  bool null_stdin = false;                       // stdin from /dev/null (nothing waits on our terminal)
  Output output = Output::Inherit;
  std::string output_file;                       // with Output::File
  bool own_process_group = false;                // a terminal's Ctrl-C then reaches only us, not the child
  std::optional<int> parent_death_signal;        // PR_SET_PDEATHSIG: sent to the child when we die, however
  std::chrono::milliseconds stop_grace{5000};    // the destructor's wait between SIGTERM and SIGKILL
  std::vector<int> inherited_fds;                // open in the child under the same numbers (every other
                                                 // descriptor of ours is close-on-exec)
};

class Child {
 public:
  /// Starts the child. Throws std::runtime_error when it cannot (no argv, fork, pipe or the output
  /// file fails), naming the executable.
  explicit Child(SpawnOptions options);
  ~Child();
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  Child(Child&& other) noexcept;
  Child& operator=(Child&& other) noexcept;

  [[nodiscard]] pid_t pid() const { return pid_; }
  /// Whether it has not been seen to end yet (polls).
  [[nodiscard]] bool running() { return !poll(); }
  /// Sends `signo` to the child unless it has been reaped.
  void signal(int signo) const;
  /// How it ended, once it has, without blocking.
  std::optional<ExitStatus> poll();
  /// Waits up to `timeout` for it to end: asleep until it does (on a pidfd), not polling.
  std::optional<ExitStatus> wait(std::chrono::milliseconds timeout);
  /// SIGTERM, up to `grace` for it to end, then SIGKILL (and waits for that).
  ExitStatus stop(std::chrono::milliseconds grace);

  /// With Output::Pipe: appends what the child has written so far to `into`, without blocking.
  /// Returns false once the child has closed its output (it ended) and everything was read; the
  /// pipe is then closed.
  bool read_output(std::string& into);
  /// The pipe's read end (non-blocking, close-on-exec) to poll(2) on; -1 when there is none (left).
  [[nodiscard]] int output_fd() const { return output_fd_; }

 private:
  void release();
  pid_t pid_ = -1;
  std::chrono::milliseconds stop_grace_{5000};
  std::optional<ExitStatus> status_;
  int output_fd_ = -1;
  int exit_fd_ = -1;  // pidfd_open's: readable once the child has ended (-1: the kernel has none)
};

}  // namespace conbe::process
