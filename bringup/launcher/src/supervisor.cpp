#include "conbe/launch/supervisor.hpp"

#include "conbe/launch/shm_cleaner.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/signalfd.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <optional>

namespace conbe::launch {
namespace {

using Clock = std::chrono::steady_clock;

enum class State { NotStarted, Running, WaitingRestart, Done, Failed };

struct Child {
  ComponentSpec spec;
  std::string path;
  pid_t pid = -1;
  int out_fd = -1;
  std::string pending;  // a partial output line
  State state = State::NotStarted;
  int restarts = 0;
  Clock::time_point restart_at{};
  Clock::time_point started_at{};
};

std::string describe_status(int status) {
  if (WIFEXITED(status)) return "exited with code " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("was killed by signal ") + strsignal(WTERMSIG(status));
  return "ended";
}

class Run {
 public:
  Run(const LaunchFile& launch, const std::string& bin_dir, const std::string& run_dir, const rt::Logger& log)
      : launch_(launch), run_dir_(run_dir), log_(log) {
    for (const auto& spec : launch.components) {
      Child c;
      c.spec = spec;
      c.path = find_executable(spec.executable, bin_dir);
      children_.push_back(std::move(c));
    }
  }

  int run() {
    for (const auto& c : children_)
      if (c.path.empty()) {
        log_.error("component '", c.spec.name, "': executable '", c.spec.executable,
                   "' not found (next to conbe-launch or on PATH): launch failed");
        return 1;
      }
    sigset_t mask;
    sigemptyset(&mask);
    sigaddset(&mask, SIGINT);
    sigaddset(&mask, SIGTERM);
    sigaddset(&mask, SIGCHLD);
    sigprocmask(SIG_BLOCK, &mask, &saved_mask_);
    signal_fd_ = signalfd(-1, &mask, SFD_CLOEXEC | SFD_NONBLOCK);
    // Our stdout may be a pipe whose reader goes away (`conbe-launch ... | head`): losing the
    // output must not kill the launcher in the middle of a run (children get SIG_DFL back).
    ::signal(SIGPIPE, SIG_IGN);

    report_shm(clean_zombie_shm());
    while (true) {
      pump(std::chrono::milliseconds(50));
      reap();
      if (shutting_down_) {
        if (advance_shutdown()) break;
      } else {
        advance_start();
        advance_restarts();
        if (all_ended()) break;
      }
    }
    // Drain what the children printed last.
    pump(std::chrono::milliseconds(0));
    for (auto& c : children_)
      if (c.out_fd >= 0) close_output(c);
    report_shm(clean_zombie_shm());
    ::close(signal_fd_);
    sigprocmask(SIG_SETMASK, &saved_mask_, nullptr);
    return exit_code_;
  }

 private:
  void report_shm(const ShmCleanResult& r) {
    if (r.zombie_segments + r.zombie_ports > 0)
      log_.info("removed stale Fast DDS shared memory: ", r.zombie_segments, " segments, ", r.zombie_ports, " ports");
  }

  void spawn(Child& c) {
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
    std::vector<std::string> argv = {c.path};
    if (!c.spec.params_file.empty()) argv.insert(argv.end(), {"--params", c.spec.params_file});
    argv.insert(argv.end(), c.spec.args.begin(), c.spec.args.end());
    argv.insert(argv.end(), c.spec.overrides.begin(), c.spec.overrides.end());
    // CONBE_STOP_TIMEOUT_S: the runtime forces its own exit (after its stop hooks) before our SIGKILL.
    std::vector<std::string> env = {"CONBE_RUN_DIR=" + run_dir_, "CONBE_READY_FILE=" + c.spec.ready_file,
                                    "CONBE_STOP_TIMEOUT_S=" + std::to_string(launch_.stop_timeout_s)};
    std::error_code ignored;
    std::filesystem::remove(c.spec.ready_file, ignored);
    for (const auto& [k, v] : c.spec.env) env.push_back(k + "=" + v);

    const pid_t parent = getpid();
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
      // The child: its own process group (a terminal's Ctrl-C reaches only the launcher, which
      // stops the components in order), and SIGTERM when the launcher dies, however it dies.
      sigprocmask(SIG_SETMASK, &saved_mask_, nullptr);
      ::signal(SIGPIPE, SIG_DFL);
      prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (getppid() != parent) _exit(127);
      setpgid(0, 0);
      dup2(fds[1], STDOUT_FILENO);
      dup2(fds[1], STDERR_FILENO);
      for (auto& e : env) putenv(e.data());
      std::vector<char*> args;
      for (auto& a : argv) args.push_back(a.data());
      args.push_back(nullptr);
      execv(args[0], args.data());
      dprintf(STDERR_FILENO, "cannot execute %s: %s\n", args[0], strerror(errno));
      _exit(127);
    }
    ::close(fds[1]);
    fcntl(fds[0], F_SETFL, O_NONBLOCK);
    c.pid = pid;
    c.out_fd = fds[0];
    c.state = State::Running;
    c.started_at = Clock::now();
    log_.info("started ", c.spec.name, " (pid ", pid, ")");
  }

  void close_output(Child& c) {
    if (!c.pending.empty()) print_line(c, c.pending);
    c.pending.clear();
    ::close(c.out_fd);
    c.out_fd = -1;
  }

  void print_line(const Child& c, const std::string& line) {
    const std::string out = c.spec.name + " | " + line + "\n";
    [[maybe_unused]] const ssize_t n = ::write(STDOUT_FILENO, out.data(), out.size());
  }

  void pump(std::chrono::milliseconds timeout) {
    std::vector<pollfd> fds = {{signal_fd_, POLLIN, 0}};
    std::vector<Child*> owners = {nullptr};
    for (auto& c : children_)
      if (c.out_fd >= 0) {
        fds.push_back({c.out_fd, POLLIN, 0});
        owners.push_back(&c);
      }
    if (::poll(fds.data(), fds.size(), static_cast<int>(timeout.count())) <= 0) return;
    if (fds[0].revents & POLLIN) {
      signalfd_siginfo info{};
      while (::read(signal_fd_, &info, sizeof(info)) == sizeof(info)) {
        if ((info.ssi_signo == SIGINT || info.ssi_signo == SIGTERM) && !shutting_down_) {
          log_.info("received ", strsignal(static_cast<int>(info.ssi_signo)), ": stopping components in reverse order");
          begin_shutdown(exit_code_);
        }
      }
    }
    for (size_t i = 1; i < fds.size(); ++i) {
      if (!(fds[i].revents & (POLLIN | POLLHUP))) continue;
      Child& c = *owners[i];
      char buffer[4096];
      while (true) {
        const ssize_t n = ::read(c.out_fd, buffer, sizeof(buffer));
        if (n > 0) {
          c.pending.append(buffer, static_cast<size_t>(n));
          for (size_t pos = c.pending.find('\n'); pos != std::string::npos; pos = c.pending.find('\n')) {
            print_line(c, c.pending.substr(0, pos));
            c.pending.erase(0, pos + 1);
          }
          continue;
        }
        if (n == 0) close_output(c);  // the child closed its output (it exited)
        break;
      }
    }
  }

  void reap() {
    while (true) {
      int status = 0;
      const pid_t pid = waitpid(-1, &status, WNOHANG);
      if (pid <= 0) return;
      for (auto& c : children_)
        if (c.pid == pid) on_exit(c, status);
    }
  }

  void on_exit(Child& c, int status) {
    c.pid = -1;
    const bool clean = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    // The others still run: segments only, never the ports they may have mapped (shm_cleaner.hpp).
    if (!clean) report_shm(clean_zombie_shm("/dev/shm", false));
    if (shutting_down_) {
      log_.info(c.spec.name, " ", describe_status(status));
      c.state = State::Done;
      return;
    }
    if (clean && c.spec.on_exit == OnExit::Shutdown) {
      log_.info(c.spec.name, " finished: shutting down the launch");
      c.state = State::Done;
      begin_shutdown(exit_code_);
      return;
    }
    // Exit code 2 is a usage or configuration error (every conbe executable, command_line.hpp): the
    // same command would fail the same way, so it is never restarted.
    const bool config_error = WIFEXITED(status) && WEXITSTATUS(status) == 2;
    const bool restart = !config_error && (c.spec.restart == RestartPolicy::Always ||
                                           (!clean && c.spec.restart == RestartPolicy::OnFailure));
    if (restart && c.restarts < c.spec.max_restarts) {
      const double delay_s = std::min(8.0, c.spec.backoff_s * static_cast<double>(1 << std::min(c.restarts, 16)));
      ++c.restarts;
      c.state = State::WaitingRestart;
      c.restart_at = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(delay_s));
      log_.warn(c.spec.name, " ", describe_status(status), ": restart ", c.restarts, " of ", c.spec.max_restarts,
                " in ", delay_s, " s");
      return;
    }
    if (clean) {
      log_.info(c.spec.name, " finished");
      c.state = State::Done;
      return;
    }
    c.state = State::Failed;
    log_.error("component '", c.spec.name, "' ", describe_status(status),
               restart ? " and has no restarts left" : "",
               config_error && c.spec.restart != RestartPolicy::Never ? " (a configuration error: not restarted)" : "",
               ": it failed for good, stopping the launch");
    begin_shutdown(1);
  }

  void advance_start() {
    while (next_ < children_.size()) {
      Child& prev = children_[next_ == 0 ? 0 : next_ - 1];
      if (next_ > 0 && !prev.spec.wait_for_file.empty() && !std::filesystem::exists(prev.spec.wait_for_file)) {
        const double waited_s = std::chrono::duration<double>(Clock::now() - prev.started_at).count();
        if (prev.state == State::Running && waited_s > prev.spec.ready_timeout_s) {
          log_.error("component '", prev.spec.name, "' was not ready (", prev.spec.wait_for_file, ") within ",
                     prev.spec.ready_timeout_s, " s: launch failed");
          prev.state = State::Failed;
          begin_shutdown(1);
        }
        return;
      }
      spawn(children_[next_++]);
      if (!children_[next_ - 1].spec.wait_for_file.empty()) return;
    }
  }

  void advance_restarts() {
    for (auto& c : children_)
      if (c.state == State::WaitingRestart && Clock::now() >= c.restart_at) spawn(c);
  }

  bool all_ended() const {
    if (next_ < children_.size()) return false;
    for (const auto& c : children_)
      if (c.state == State::Running || c.state == State::WaitingRestart) return false;
    return true;
  }

  void begin_shutdown(int code) {
    shutting_down_ = true;
    exit_code_ = std::max(exit_code_, code);
    stop_index_ = children_.size();
    for (auto& c : children_)
      if (c.state == State::WaitingRestart) c.state = State::Done;
  }

  /// Stops one component at a time, last started first. Returns true when all have stopped.
  bool advance_shutdown() {
    while (stop_index_ > 0) {
      Child& c = children_[stop_index_ - 1];
      if (c.pid <= 0) {
        --stop_index_;
        stop_sent_.reset();
        continue;
      }
      if (!stop_sent_) {
        ::kill(c.pid, SIGTERM);
        stop_sent_ = Clock::now();
        killed_ = false;
        return false;
      }
      const double waited_s = std::chrono::duration<double>(Clock::now() - *stop_sent_).count();
      if (!killed_ && waited_s > launch_.stop_timeout_s) {
        log_.warn(c.spec.name, " did not stop within ", launch_.stop_timeout_s, " s: SIGKILL");
        ::kill(c.pid, SIGKILL);
        killed_ = true;
      }
      return false;
    }
    return true;
  }

  const LaunchFile& launch_;
  std::string run_dir_;
  const rt::Logger& log_;
  std::vector<Child> children_;
  size_t next_ = 0;
  bool shutting_down_ = false;
  size_t stop_index_ = 0;
  std::optional<Clock::time_point> stop_sent_;
  bool killed_ = false;
  int exit_code_ = 0;
  int signal_fd_ = -1;
  sigset_t saved_mask_{};
};

}  // namespace

std::string find_executable(const std::string& name, const std::string& bin_dir) {
  namespace fs = std::filesystem;
  auto runnable = [](const fs::path& p) { return fs::is_regular_file(p) && ::access(p.c_str(), X_OK) == 0; };
  if (name.find('/') != std::string::npos) return runnable(name) ? name : "";
  if (runnable(fs::path(bin_dir) / name)) return (fs::path(bin_dir) / name).string();
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "";
  for (size_t start = 0; start <= dirs.size();) {
    const size_t end = std::min(dirs.find(':', start), dirs.size());
    const fs::path candidate = fs::path(dirs.substr(start, end - start)) / name;
    if (end > start && runnable(candidate)) return candidate.string();
    start = end + 1;
  }
  return "";
}

Supervisor::Supervisor(LaunchFile launch, std::string bin_dir, std::string run_dir)
    : launch_(std::move(launch)), bin_dir_(std::move(bin_dir)), run_dir_(std::move(run_dir)), log_("launch") {}

int Supervisor::run() { return Run(launch_, bin_dir_, run_dir_, log_).run(); }

}  // namespace conbe::launch
