#include "conbe/testing/process.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace conbe::testing {

std::string bin(const std::string& name) { return std::string(CONBE_BIN_DIR) + "/" + name; }

int unique_domain_id() {
  // Domain ids 0..232 are valid; the tests use 1..200 (clear of 0, the default a user's own system
  // may use, and of the demo's 201..232). The id is this process's while it holds the lock file
  // /tmp/conbe-dds-domains/<id>.lock (flock: released when the process ends, however it ends), so
  // no two concurrent test processes on this machine share one; the search starts at a pid-derived
  // id. The first call also puts this process and its children on localhost only
  // ($ROS_LOCALHOST_ONLY=1, unless already set): a test's traffic never leaves the machine and no
  // robot on the network is heard.
  static const int id = [] {
    if (!std::getenv("ROS_LOCALHOST_ONLY")) setenv("ROS_LOCALHOST_ONLY", "1", 1);
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "conbe-dds-domains";
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    constexpr int kFirst = 1, kCount = 200;
    const int start = static_cast<int>(getpid() % kCount);
    for (int k = 0; k < kCount; ++k) {
      const int candidate = kFirst + (start + k) % kCount;
      const std::string file = (dir / (std::to_string(candidate) + ".lock")).string();
      const int fd = ::open(file.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0666);
      if (fd < 0) continue;
      if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return candidate;  // fd stays open: the lock is ours
      ::close(fd);
    }
    throw std::runtime_error("unique_domain_id: all 200 test domains are locked by other processes");
  }();
  return id;
}

Process::Process(std::vector<std::string> argv, std::map<std::string, std::string> env) {
  if (argv.empty()) throw std::invalid_argument("Process: empty argv");
  if (!env.count("ROS_DOMAIN_ID")) env["ROS_DOMAIN_ID"] = std::to_string(unique_domain_id());
  if (!env.count("ROS_LOCALHOST_ONLY")) env["ROS_LOCALHOST_ONLY"] = std::getenv("ROS_LOCALHOST_ONLY") ? std::getenv("ROS_LOCALHOST_ONLY") : "1";
  static_cast<void>(std::filesystem::create_directories(std::filesystem::temp_directory_path()));
  char log_template[] = "/tmp/conbe-proc-XXXXXX";
  const int log_fd = mkstemp(log_template);
  if (log_fd < 0) throw std::runtime_error("mkstemp failed");
  log_path_ = log_template;

  std::vector<std::string> env_strings;
  for (const auto& [key, value] : env) env_strings.push_back(key + "=" + value);

  const pid_t parent = getpid();
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive the test
    if (getppid() != parent) _exit(127);
    setpgid(0, 0);
    dup2(log_fd, STDOUT_FILENO);
    dup2(log_fd, STDERR_FILENO);
    close(log_fd);
    for (const auto& entry : env_strings) putenv(const_cast<char*>(entry.c_str()));
    std::vector<char*> args;
    for (auto& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    execv(args[0], args.data());
    dprintf(STDERR_FILENO, "exec %s failed\n", args[0]);
    _exit(127);
  }
  close(log_fd);
}

Process::Process(Process&& other) noexcept
    : pid_(other.pid_), exit_code_(other.exit_code_), log_path_(std::move(other.log_path_)) {
  other.pid_ = -1;
}

Process& Process::operator=(Process&& other) noexcept {
  if (this != &other) {
    if (pid_ > 0 && !exit_code_) stop();
    pid_ = other.pid_;
    exit_code_ = other.exit_code_;
    log_path_ = std::move(other.log_path_);
    other.pid_ = -1;
  }
  return *this;
}

Process::~Process() {
  if (pid_ > 0 && !exit_code_) stop();
  if (!log_path_.empty()) std::remove(log_path_.c_str());
}

bool Process::running() {
  if (pid_ <= 0 || exit_code_) return false;
  return !wait(std::chrono::milliseconds(0)).has_value();
}

void Process::signal(int signo) const {
  if (pid_ > 0 && !exit_code_) ::kill(pid_, signo);
}

std::optional<int> Process::wait(std::chrono::milliseconds timeout) {
  if (exit_code_) return exit_code_;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    int status = 0;
    const pid_t r = waitpid(pid_, &status, WNOHANG);
    if (r == pid_) {
      exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      return exit_code_;
    }
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

int Process::stop(std::chrono::milliseconds grace) {
  if (exit_code_) return *exit_code_;
  signal(SIGTERM);
  if (auto code = wait(grace)) return *code;
  signal(SIGKILL);
  return wait(std::chrono::milliseconds(10000)).value_or(-1);
}

std::string Process::output() const {
  std::ifstream in(log_path_, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

bool Process::wait_for_output(const std::string& text, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (output().find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return output().find(text) != std::string::npos;
}

std::map<std::string, pid_t> started_pids(const std::string& launcher_output) {
  static const std::regex started(R"(started (\S+) \(pid (\d+)\))");
  std::map<std::string, pid_t> out;
  for (auto it = std::sregex_iterator(launcher_output.begin(), launcher_output.end(), started); it != std::sregex_iterator(); ++it)
    out[(*it)[1].str()] = static_cast<pid_t>(std::stol((*it)[2].str()));
  return out;
}

bool wait_until(const std::function<bool()>& condition, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return condition();
}

}  // namespace conbe::testing
