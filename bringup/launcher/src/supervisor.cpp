#include "conbe/launch/supervisor.hpp"

#include "conbe/launch/shm_cleaner.hpp"
#include "conbe/process/child.hpp"
#include "conbe/process/executable.hpp"
#include "conbe/runtime/interface_query.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/signalfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <utility>

namespace conbe::launch {
namespace {

using Clock = std::chrono::steady_clock;

// How long a held component may take to tell its declared topics (it loads its libraries and
// parameters, nothing else: 0.03-0.3 s each on a quiet machine).
constexpr std::chrono::seconds kTellTimeout{20};

/// A file descriptor, closed with its owner.
class Fd {
 public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}
  Fd(Fd&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}
  Fd& operator=(Fd&& other) noexcept {
    if (this != &other) {
      reset();
      fd_ = std::exchange(other.fd_, -1);
    }
    return *this;
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() { reset(); }
  void reset() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  [[nodiscard]] int get() const { return fd_; }

 private:
  int fd_ = -1;
};

enum class State { NotStarted, Running, WaitingRestart, Done, Failed };

struct Child {
  ComponentSpec spec;
  std::string path;
  std::optional<process::Child> process;  // the newest start, until it has ended and its output is read
  bool live = false;                       // started and not reaped yet
  std::string pending;  // a partial output line
  State state = State::NotStarted;
  int restarts = 0;
  Clock::time_point restart_at{};
  Clock::time_point started_at{};
  std::vector<std::size_t> after;  // the components (indices) that must be ready before its first start
  Fd held;                  // a held start's socket (held_start.hpp), until its go
  std::string told;         // what it wrote there: its declared topics
  bool told_all = false;    // it closed its side
  std::string last_line;    // of its output, for a component that could not tell its topics
};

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
    for (std::size_t i = 0; i < children_.size(); ++i) {
      Child& c = children_[i];
      if (c.spec.after_previous) {
        if (i > 0) c.after.push_back(i - 1);
        continue;
      }
      // A component named there but left out by its `if:` is not in children_: nothing to wait for.
      for (std::size_t j = 0; j < i; ++j)
        if (std::find(c.spec.after.begin(), c.spec.after.end(), children_[j].spec.name) != c.spec.after.end())
          c.after.push_back(j);
    }
  }

  int run(const WiringCheck& check) {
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
    start_held(check);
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
      if (c.process) close_output(c);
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

  process::SpawnOptions spawn_options(const Child& c) const {
    process::SpawnOptions options;
    options.argv = component_command(c.spec, c.path);
    // CONBE_STOP_TIMEOUT_S: the runtime forces its own exit (after its stop hooks) before our SIGKILL.
    options.env = {{"CONBE_RUN_DIR", run_dir_},
                   {"CONBE_READY_FILE", c.spec.ready_file},
                   {"CONBE_STOP_TIMEOUT_S", std::to_string(launch_.stop_timeout_s)}};
    // Whether a failure of this run of it is restarted: of two participants that never paired, a
    // restartable one leaves to come back as a new participant (components/runtime/src/pairing_watch.hpp).
    const bool restartable = c.spec.restart != RestartPolicy::Never && c.restarts < c.spec.max_restarts;
    options.env["CONBE_RESTARTABLE"] = restartable ? "1" : "0";
    options.env["CONBE_LAUNCH_PEERS"] = running_peers(c);
    for (const auto& [k, v] : c.spec.env) options.env[k] = v;
    options.output = process::Output::Pipe;
    // Its own process group (a terminal's Ctrl-C reaches only the launcher, which stops the
    // components in order), and SIGTERM when the launcher dies, however it dies. It starts without
    // our blocked signals and with SIGPIPE at its default (conbe/process/child.hpp).
    options.own_process_group = true;
    options.parent_death_signal = SIGTERM;
    return options;
  }

  /// The conbe components running already: a component that waits for its peers before its first
  /// frame (replay) need not wait out discovery's announcement period once it knows them all.
  std::string running_peers(const Child& c) const {
    std::string peers;
    for (const auto& other : children_)
      if (&other != &c && other.live && other.state == State::Running && other.spec.declares_interface)
        peers += (peers.empty() ? "" : ",") + std::to_string(other.process->pid());
    return peers;
  }

  /// A new process of the component (its ready file from an earlier one removed first).
  void start_process(Child& c, process::SpawnOptions options) {
    std::error_code ignored;
    std::filesystem::remove(c.spec.ready_file, ignored);
    c.process.emplace(std::move(options));
    c.live = true;
  }

  /// Starts the component (a restart: anew), or lets a held one go.
  void spawn(Child& c) {
    if (c.held.get() >= 0) {
      const std::string go = "start " + running_peers(c) + "\n";
      [[maybe_unused]] const ssize_t n = ::write(c.held.get(), go.data(), go.size());
      c.held.reset();
    } else {
      start_process(c, spawn_options(c));
    }
    c.state = State::Running;
    c.started_at = Clock::now();
    log_.info("started ", c.spec.name, " (pid ", c.process->pid(), ")");
  }

  /// Every conbe component is started held: it tells its declared topics resolved for its parameters
  /// and waits (held_start.hpp). Once all have told them, `check` sees them; a component that could
  /// not tell them, or a refusal, ends the launch (code 2) before any component went on.
  void start_held(const WiringCheck& check) {
    std::vector<Child*> held;
    for (auto& c : children_) {
      if (!c.spec.declares_interface) continue;
      int sockets[2];
      if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets) != 0)
        throw std::runtime_error("cannot start " + c.spec.name + ": socketpair: " + std::strerror(errno));
      Fd ours(sockets[0]), theirs(sockets[1]);
      ::fcntl(ours.get(), F_SETFL, O_NONBLOCK);
      process::SpawnOptions options = spawn_options(c);
      options.env["CONBE_HELD_START_FD"] = std::to_string(theirs.get());
      options.inherited_fds = {theirs.get()};
      start_process(c, std::move(options));
      c.held = std::move(ours);
      held.push_back(&c);
    }
    const auto deadline = Clock::now() + kTellTimeout;
    while (!shutting_down_ && Clock::now() < deadline) {
      bool waiting = false;
      for (Child* c : held) {
        char buffer[4096];
        ssize_t n = 0;
        while (!c->told_all && (n = ::read(c->held.get(), buffer, sizeof(buffer))) > 0)
          c->told.append(buffer, static_cast<std::size_t>(n));
        if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR)) c->told_all = true;
        waiting = waiting || !c->told_all;
      }
      if (!waiting) break;
      pump(std::chrono::milliseconds(5));
    }
    if (shutting_down_) return;  // SIGINT/SIGTERM meanwhile: stopped as ever
    try {
      std::vector<rt::ComponentInterface> graph;
      for (Child* c : held) {
        const std::string what = launch_.path + ": component '" + c->spec.name + "': its declared topics: ";
        if (!c->told_all)
          throw rt::ConfigError(what + c->spec.executable + " did not tell them within " + std::to_string(kTellTimeout.count()) +
                                " s" + rt::kNotAConbeComponentHint);
        if (c->told.empty()) {
          for (int i = 0; i < 20 && c->process->output_fd() >= 0; ++i) pump(std::chrono::milliseconds(50));  // its last words
          const auto status = c->process->wait(std::chrono::milliseconds(2000));
          if (status) c->live = false;
          throw rt::ConfigError(what + c->spec.executable + (status ? " " + status->describe() : std::string(" closed its socket")) +
                                " before it told them" + (c->last_line.empty() ? "" : ": " + c->last_line) +
                                (status && status->exit_code() == 2 ? "" : rt::kNotAConbeComponentHint));
        }
        auto interfaces = rt::interfaces_from_json(c->told, c->spec.executable + "'s declared topics");
        if (interfaces.size() != 1)
          throw rt::ConfigError(what + c->spec.executable + " told " + std::to_string(interfaces.size()) + " interfaces, not one");
        graph.push_back(std::move(interfaces.front()));
        graph.back().component = c->spec.name;
      }
      check(launch_, graph);
    } catch (const rt::ConfigError& e) {
      log_.error("configuration error: ", e.what());
      begin_shutdown(2);
    }
  }

  void close_output(Child& c) {
    if (!c.pending.empty()) print_line(c, c.pending);
    c.pending.clear();
    if (!c.live) c.process.reset();  // reaped already: nothing left to wait for
  }

  void print_line(const Child& c, const std::string& line) {
    const std::string out = c.spec.name + " | " + line + "\n";
    [[maybe_unused]] const ssize_t n = ::write(STDOUT_FILENO, out.data(), out.size());
  }

  void pump(std::chrono::milliseconds timeout) {
    std::vector<pollfd> fds = {{signal_fd_, POLLIN, 0}};
    std::vector<Child*> owners = {nullptr};
    for (auto& c : children_)
      if (c.process && c.process->output_fd() >= 0) {
        fds.push_back({c.process->output_fd(), POLLIN, 0});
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
      const bool open = c.process->read_output(c.pending);
      for (size_t pos = c.pending.find('\n'); pos != std::string::npos; pos = c.pending.find('\n')) {
        c.last_line = c.pending.substr(0, pos);
        print_line(c, c.last_line);
        c.pending.erase(0, pos + 1);
      }
      if (!open) close_output(c);  // the child closed its output (it exited)
    }
  }

  void reap() {
    for (auto& c : children_)
      if (c.live)
        if (const auto status = c.process->poll()) on_exit(c, *status);
  }

  void on_exit(Child& c, const process::ExitStatus& status) {
    c.live = false;
    if (c.process->output_fd() < 0) c.process.reset();  // its output was read to the end
    const bool clean = status.success();
    // The others still run: segments only, never the ports they may have mapped (shm_cleaner.hpp).
    if (!clean) report_shm(clean_zombie_shm("/dev/shm", false));
    if (shutting_down_) {
      log_.info(c.spec.name, " ", status.describe());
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
    const bool config_error = status.exit_code() == 2;
    const bool restart = !config_error && (c.spec.restart == RestartPolicy::Always ||
                                           (!clean && c.spec.restart == RestartPolicy::OnFailure));
    if (restart && c.restarts < c.spec.max_restarts) {
      const double delay_s = std::min(8.0, c.spec.backoff_s * static_cast<double>(1 << std::min(c.restarts, 16)));
      ++c.restarts;
      c.state = State::WaitingRestart;
      c.restart_at = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(delay_s));
      log_.warn(c.spec.name, " ", status.describe(), ": restart ", c.restarts, " of ", c.spec.max_restarts,
                " in ", delay_s, " s");
      return;
    }
    if (clean) {
      log_.info(c.spec.name, " finished");
      c.state = State::Done;
      return;
    }
    c.state = State::Failed;
    log_.error("component '", c.spec.name, "' ", status.describe(),
               restart ? " and has no restarts left" : "",
               config_error && c.spec.restart != RestartPolicy::Never ? " (a configuration error: not restarted)" : "",
               ": it failed for good, stopping the launch");
    begin_shutdown(1);
  }

  /// Ready: set up (its wait_for_file exists, if it has one), or finished cleanly.
  bool is_ready(const Child& c) const {
    if (c.state == State::Done) return true;
    return c.state == State::Running && (c.spec.wait_for_file.empty() || std::filesystem::exists(c.spec.wait_for_file));
  }

  /// Starts, in file order, every component not started yet whose `after:` components are ready;
  /// fails the launch when one of those is not ready within its ready_timeout_s.
  void advance_start() {
    for (auto& c : children_) {
      if (c.state != State::NotStarted) continue;
      bool ready = true;
      for (const std::size_t i : c.after) {
        Child& before = children_[i];
        if (is_ready(before)) continue;
        ready = false;
        const double waited_s = std::chrono::duration<double>(Clock::now() - before.started_at).count();
        if (before.state == State::Running && waited_s > before.spec.ready_timeout_s) {
          log_.error("component '", before.spec.name, "' was not ready (", before.spec.wait_for_file, ") within ",
                     before.spec.ready_timeout_s, " s: launch failed");
          before.state = State::Failed;
          begin_shutdown(1);
          return;
        }
      }
      if (ready) spawn(c);
    }
  }

  void advance_restarts() {
    for (auto& c : children_)
      if (c.state == State::WaitingRestart && Clock::now() >= c.restart_at) spawn(c);
  }

  bool all_ended() const {
    for (const auto& c : children_)
      if (c.state == State::NotStarted || c.state == State::Running || c.state == State::WaitingRestart) return false;
    return true;
  }

  void begin_shutdown(int code) {
    shutting_down_ = true;
    exit_code_ = std::max(exit_code_, code);
    stop_index_ = children_.size();
    for (auto& c : children_) {
      if (c.state == State::WaitingRestart) c.state = State::Done;
      c.held.reset();  // a held component ends at once (held_start.hpp)
    }
  }

  /// Stops one component at a time, last started first. Returns true when all have stopped.
  bool advance_shutdown() {
    while (stop_index_ > 0) {
      Child& c = children_[stop_index_ - 1];
      if (!c.live) {
        --stop_index_;
        stop_sent_.reset();
        continue;
      }
      if (!stop_sent_) {
        c.process->signal(SIGTERM);
        stop_sent_ = Clock::now();
        killed_ = false;
        return false;
      }
      const double waited_s = std::chrono::duration<double>(Clock::now() - *stop_sent_).count();
      if (!killed_ && waited_s > launch_.stop_timeout_s) {
        log_.warn(c.spec.name, " did not stop within ", launch_.stop_timeout_s, " s: SIGKILL");
        c.process->signal(SIGKILL);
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
  return process::find_executable(name, {bin_dir});
}

std::vector<std::string> component_command(const ComponentSpec& spec, const std::string& path) {
  std::vector<std::string> argv = {path};
  if (!spec.params_file.empty()) argv.insert(argv.end(), {"--params", spec.params_file});
  argv.insert(argv.end(), spec.args.begin(), spec.args.end());
  argv.insert(argv.end(), spec.overrides.begin(), spec.overrides.end());
  return argv;
}

Supervisor::Supervisor(LaunchFile launch, std::string bin_dir, std::string run_dir)
    : launch_(std::move(launch)), bin_dir_(std::move(bin_dir)), run_dir_(std::move(run_dir)), log_("launch") {}

int Supervisor::run(const WiringCheck& check) { return Run(launch_, bin_dir_, run_dir_, log_).run(check); }

}  // namespace conbe::launch
