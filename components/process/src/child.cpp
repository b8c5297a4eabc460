#include "conbe/process/child.hpp"

#include "conbe/process/environment.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <thread>

namespace conbe::process {

namespace {

/// NULL-terminated pointers into `strings` (which must outlive them), for execve.
std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (auto& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

/// write(2) of a whole text; async-signal-safe.
void write_all(int fd, const char* text, size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, text, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    text += n;
    size -= static_cast<size_t>(n);
  }
}

/// In the child, after a failed call: "<what>: <reason>\n" on its stderr, exit 127.
[[noreturn]] void fail_in_child(const std::string& what) {
  const int error = errno;
  write_all(STDERR_FILENO, what.data(), what.size());
  const char* reason = strerrordesc_np(error);  // a static string: no allocation, unlike strerror
  write_all(STDERR_FILENO, ": ", 2);
  if (reason) write_all(STDERR_FILENO, reason, std::strlen(reason));
  write_all(STDERR_FILENO, "\n", 1);
  ::_exit(127);
}

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

}  // namespace

Child::Child(SpawnOptions options) : stop_grace_(options.stop_grace) {
  if (options.argv.empty()) throw std::runtime_error("cannot start a process without a command");
  const std::string& exe = options.argv[0];
  // Everything the child needs is made here: after fork it must not allocate.
  std::vector<std::string> env = merged_environment(current_environment(), options.env);
  std::vector<char*> argv_ptrs = pointers(options.argv);
  std::vector<char*> env_ptrs = pointers(env);
  const std::string cannot_execute = "cannot execute " + exe;
  const std::string cannot_enter = "cannot enter " + options.working_dir + " to run " + exe;

  int out_fd = -1;   // the child's stdout/stderr, -1: inherited
  int pipe_fds[2] = {-1, -1};
  if (options.output == Output::Pipe) {
    if (::pipe2(pipe_fds, O_CLOEXEC) != 0) throw std::runtime_error("cannot start " + exe + ": pipe: " + std::strerror(errno));
    out_fd = pipe_fds[1];
  } else if (options.output == Output::File) {
    out_fd = ::open(options.output_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (out_fd < 0)
      throw std::runtime_error("cannot start " + exe + ": cannot open its output file " + options.output_file + ": " +
                               std::strerror(errno));
  }

  int in_fd = -1;  // the child's stdin, -1: inherited
  if (options.null_stdin && (in_fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC)) < 0) {
    const int error = errno;
    close_fd(out_fd);
    close_fd(pipe_fds[0]);
    throw std::runtime_error("cannot start " + exe + ": /dev/null: " + std::strerror(error));
  }

  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ < 0) {
    const int error = errno;
    close_fd(in_fd);
    close_fd(out_fd);
    close_fd(pipe_fds[0]);
    throw std::runtime_error("cannot start " + exe + ": fork: " + std::strerror(error));
  }
  if (pid_ == 0) {
    if (options.parent_death_signal) {
      ::prctl(PR_SET_PDEATHSIG, *options.parent_death_signal);
      if (::getppid() != parent) ::_exit(127);  // the parent died before prctl: nobody would send it
    }
    if (options.own_process_group) ::setpgid(0, 0);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::signal(SIGPIPE, SIG_DFL);
    if (in_fd >= 0) ::dup2(in_fd, STDIN_FILENO);  // dup2's copies are not close-on-exec
    if (out_fd >= 0) {
      ::dup2(out_fd, STDOUT_FILENO);
      ::dup2(out_fd, STDERR_FILENO);
    }
    for (const int fd : options.inherited_fds) ::fcntl(fd, F_SETFD, 0);
    if (!options.working_dir.empty() && ::chdir(options.working_dir.c_str()) != 0) fail_in_child(cannot_enter);
    ::execve(argv_ptrs[0], argv_ptrs.data(), env_ptrs.data());
    fail_in_child(cannot_execute);
  }
  close_fd(in_fd);
  close_fd(out_fd);
  // Close-on-exec; a kernel before 5.3 has none, and wait() then polls. (glibc 2.36's pidfd_open
  // is declared without extern "C" in <sys/pidfd.h>, so it is called through syscall.)
  exit_fd_ = static_cast<int>(::syscall(SYS_pidfd_open, pid_, 0));
  if (pipe_fds[0] >= 0) {
    output_fd_ = pipe_fds[0];
    ::fcntl(output_fd_, F_SETFL, O_NONBLOCK);
  }
}

Child::Child(Child&& other) noexcept
    : pid_(other.pid_),
      stop_grace_(other.stop_grace_),
      status_(other.status_),
      output_fd_(other.output_fd_),
      exit_fd_(other.exit_fd_) {
  other.pid_ = -1;
  other.output_fd_ = -1;
  other.exit_fd_ = -1;
}

Child& Child::operator=(Child&& other) noexcept {
  if (this != &other) {
    release();
    pid_ = other.pid_;
    stop_grace_ = other.stop_grace_;
    status_ = other.status_;
    output_fd_ = other.output_fd_;
    exit_fd_ = other.exit_fd_;
    other.pid_ = -1;
    other.output_fd_ = -1;
    other.exit_fd_ = -1;
  }
  return *this;
}

Child::~Child() { release(); }

void Child::release() {
  if (pid_ > 0 && !status_) stop(stop_grace_);
  close_fd(output_fd_);
  close_fd(exit_fd_);
  pid_ = -1;
}

void Child::signal(int signo) const {
  if (pid_ > 0 && !status_) ::kill(pid_, signo);
}

std::optional<ExitStatus> Child::poll() {
  if (status_ || pid_ <= 0) return status_;
  int status = 0;
  if (::waitpid(pid_, &status, WNOHANG) == pid_) status_ = ExitStatus(status);
  return status_;
}

std::optional<ExitStatus> Child::wait(std::chrono::milliseconds timeout) {
  using std::chrono::steady_clock;
  const auto deadline = steady_clock::now() + timeout;
  while (!poll()) {
    const auto left = deadline - steady_clock::now();
    if (left <= steady_clock::duration::zero()) break;
    if (exit_fd_ < 0) {
      std::this_thread::sleep_for(std::min<steady_clock::duration>(left, std::chrono::milliseconds(5)));
      continue;
    }
    // Rounded up, so that a wait never ends just before its deadline and loops without sleeping.
    const auto left_ms = std::chrono::ceil<std::chrono::milliseconds>(left).count();
    const auto poll_ms = static_cast<int>(std::min<decltype(left_ms)>(left_ms, std::numeric_limits<int>::max()));
    pollfd ended{exit_fd_, POLLIN, 0};
    ::poll(&ended, 1, poll_ms);  // EINTR: look again
  }
  return status_;
}

ExitStatus Child::stop(std::chrono::milliseconds grace) {
  if (pid_ <= 0) throw std::logic_error("stop: no child");
  if (poll()) return *status_;
  signal(SIGTERM);
  if (wait(grace)) return *status_;
  signal(SIGKILL);
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  status_ = ExitStatus(status);
  return *status_;
}

bool Child::read_output(std::string& into) {
  if (output_fd_ < 0) return false;
  char buffer[4096];
  while (true) {
    const ssize_t n = ::read(output_fd_, buffer, sizeof buffer);
    if (n > 0) {
      into.append(buffer, static_cast<size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno == EAGAIN) return true;
    close_fd(output_fd_);  // the end of the output (or an error: nothing more will come)
    return false;
  }
}

}  // namespace conbe::process
