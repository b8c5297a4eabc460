// conbe::process::Child on real processes (/bin/sh, sleep, env, pwd): exit codes, deaths by signal,
// SIGTERM then SIGKILL, the environment, the working folder, output to a pipe or a file, the process
// group, the signals a child starts with and the parent-death signal.
#include "conbe/process/child.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <thread>

namespace conbe::process {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

Child shell(const std::string& script, Output output = Output::Pipe) {
  SpawnOptions o;
  o.argv = {"/bin/sh", "-c", script};
  o.output = output;
  return Child(std::move(o));
}

/// Everything the child writes until it closes its output (it ended), or what came within 20 s.
std::string all_output(Child& c) {
  std::string out;
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (c.read_output(out) && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(5ms);
  return out;
}

/// Reads the output until it contains `text` (20 s at most); returns whether it did.
bool read_until(Child& c, std::string& out, const std::string& text) {
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (out.find(text) == std::string::npos && std::chrono::steady_clock::now() < deadline) {
    c.read_output(out);
    std::this_thread::sleep_for(5ms);
  }
  return out.find(text) != std::string::npos;
}

/// Whether `pid` is gone or a zombie (ended, not yet reaped by whoever is its parent now).
bool ended(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return true;
  const auto close = line.rfind(')');  // "pid (comm) S ...": the state follows the command's name
  return close != std::string::npos && line.size() > close + 2 && line[close + 2] == 'Z';
}

bool ends_within(pid_t pid, std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!ended(pid) && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(10ms);
  return ended(pid);
}

TEST(Child, GivesTheExitCode) {
  Child c = shell("exit 3");
  const auto s = c.wait(20s);
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->exited());
  EXPECT_EQ(s->exit_code(), 3);
  EXPECT_FALSE(c.running());
}

TEST(Child, GivesTheSignalThatKilledIt) {
  Child c = shell("kill -KILL $$");
  const auto s = c.wait(20s);
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->killed());
  EXPECT_EQ(s->signal(), SIGKILL);
  EXPECT_EQ(s->code(), 128 + SIGKILL);
}

TEST(Child, WaitReturnsNothingWhileItRuns) {
  Child c = shell("exec sleep 60");
  EXPECT_FALSE(c.wait(50ms));
  EXPECT_TRUE(c.running());
  EXPECT_EQ(c.stop(10s).signal(), SIGTERM);
}

/// This thread's voluntary context switches so far (each time it went to sleep).
long voluntary_switches() {
  std::ifstream status("/proc/thread-self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("voluntary_ctxt_switches:", 0) == 0) return std::stol(line.substr(line.find(':') + 1));
  return -1;
}

TEST(Child, WaitSleepsUntilTheChildEndsInsteadOfPolling) {
  // A wait that polled every 5 ms would go to sleep about 100 times in the child's half second.
  Child c = shell("exec sleep 0.5");
  const long before = voluntary_switches();
  ASSERT_TRUE(c.wait(20s));
  const long switches = voluntary_switches() - before;
  EXPECT_LT(switches, 10) << "the wait woke up " << switches << " times";
  EXPECT_FALSE(c.wait(20s)->killed());
}

TEST(Child, StopEndsAChildWithSigterm) {
  Child c = shell("exec sleep 60");
  const ExitStatus s = c.stop(20s);
  EXPECT_TRUE(s.killed());
  EXPECT_EQ(s.signal(), SIGTERM);
  EXPECT_TRUE(ended(c.pid()));
}

TEST(Child, StopKillsAChildThatIgnoresSigtermAfterTheGrace) {
  Child c = shell("trap '' TERM; echo ignoring; exec sleep 60");  // an ignored signal stays ignored across exec
  std::string out;
  ASSERT_TRUE(read_until(c, out, "ignoring"));
  const ExitStatus s = c.stop(200ms);
  EXPECT_TRUE(s.killed());
  EXPECT_EQ(s.signal(), SIGKILL);
}

TEST(Child, TheDestructorStopsAndReapsARunningChild) {
  pid_t pid = -1;
  {
    Child c = shell("exec sleep 60");
    pid = c.pid();
    ASSERT_TRUE(c.running());
  }
  const int r = ::kill(pid, 0);
  const int error = errno;
  EXPECT_EQ(r, -1);  // reaped: no such process, not even a zombie
  EXPECT_EQ(error, ESRCH);
}

TEST(Child, AddsAndReplacesEnvironmentVariables) {
  ::setenv("CONBE_CHILD_TEST_OLD", "old", 1);
  ::setenv("CONBE_CHILD_TEST_KEPT", "kept", 1);
  SpawnOptions o;
  o.argv = {"/usr/bin/env"};
  o.env = {{"CONBE_CHILD_TEST_OLD", "new"}, {"CONBE_CHILD_TEST_ADDED", "x=y"}};
  o.output = Output::Pipe;
  Child c(std::move(o));
  const std::string out = all_output(c);
  ::unsetenv("CONBE_CHILD_TEST_OLD");
  ::unsetenv("CONBE_CHILD_TEST_KEPT");
  EXPECT_NE(out.find("\nCONBE_CHILD_TEST_OLD=new\n"), std::string::npos) << out;
  EXPECT_EQ(out.find("CONBE_CHILD_TEST_OLD=old"), std::string::npos) << out;
  EXPECT_NE(out.find("CONBE_CHILD_TEST_ADDED=x=y\n"), std::string::npos) << out;
  EXPECT_NE(out.find("CONBE_CHILD_TEST_KEPT=kept\n"), std::string::npos) << out;
  ASSERT_TRUE(c.wait(20s));
}

TEST(Child, RunsInItsWorkingFolder) {
  const fs::path dir = fs::canonical(fs::temp_directory_path());
  SpawnOptions o;
  o.argv = {"/bin/pwd"};
  o.working_dir = dir.string();
  o.output = Output::Pipe;
  Child c(std::move(o));
  EXPECT_EQ(all_output(c), dir.string() + "\n");
  EXPECT_EQ(c.wait(20s)->exit_code(), 0);
}

TEST(Child, APipeCarriesStdoutAndStderrUntilTheEnd) {
  Child c = shell("echo out; echo err >&2; echo last");
  EXPECT_EQ(all_output(c), "out\nerr\nlast\n");
  EXPECT_FALSE(c.read_output(*std::make_unique<std::string>()));  // the pipe is closed
  EXPECT_EQ(c.output_fd(), -1);
}

TEST(Child, StdinFromDevNullOnlyWhenAsked) {
  // Our stdin is a pipe meanwhile, so that an inherited one is told from /dev/null.
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const int saved = ::dup(STDIN_FILENO);
  ::dup2(fds[0], STDIN_FILENO);
  std::map<bool, std::string> seen;
  for (const bool null_stdin : {true, false}) {
    SpawnOptions o;
    o.argv = {"/bin/readlink", "/proc/self/fd/0"};
    o.output = Output::Pipe;
    o.null_stdin = null_stdin;
    Child c(std::move(o));
    seen[null_stdin] = all_output(c);
  }
  ::dup2(saved, STDIN_FILENO);
  for (const int fd : {saved, fds[0], fds[1]}) ::close(fd);
  EXPECT_EQ(seen[true], "/dev/null\n");
  EXPECT_EQ(seen[false].rfind("pipe:", 0), 0u) << seen[false];
}

TEST(Child, AFileTakesStdoutAndStderr) {
  const fs::path file = fs::temp_directory_path() / ("conbe-child-test-" + std::to_string(::getpid()) + ".log");
  std::ofstream(file) << "an older run's text, which goes\n";
  SpawnOptions o;
  o.argv = {"/bin/sh", "-c", "echo out; echo err >&2"};
  o.output = Output::File;
  o.output_file = file.string();
  Child c(std::move(o));
  EXPECT_EQ(c.output_fd(), -1);
  ASSERT_TRUE(c.wait(20s));
  std::stringstream text;
  text << std::ifstream(file).rdbuf();
  fs::remove(file);
  EXPECT_EQ(text.str(), "out\nerr\n");
}

TEST(Child, AnOutputFileThatCannotBeOpenedIsAnErrorNamingIt) {
  SpawnOptions o;
  o.argv = {"/bin/true"};
  o.output = Output::File;
  o.output_file = "/nonexistent-folder/x.log";
  try {
    Child c(std::move(o));
    FAIL() << "started";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-folder/x.log"), std::string::npos) << e.what();
  }
}

TEST(Child, AnExecutableThatCannotRunExitsWith127AndSaysWhy) {
  SpawnOptions o;
  o.argv = {"/nonexistent/conbe-x"};
  o.output = Output::Pipe;
  Child c(std::move(o));
  EXPECT_EQ(all_output(c), "cannot execute /nonexistent/conbe-x: No such file or directory\n");
  EXPECT_EQ(c.wait(20s)->exit_code(), 127);
}

TEST(Child, AWorkingFolderThatDoesNotExistExitsWith127AndSaysWhy) {
  SpawnOptions o;
  o.argv = {"/bin/true"};
  o.working_dir = "/nonexistent-folder";
  o.output = Output::Pipe;
  Child c(std::move(o));
  EXPECT_EQ(all_output(c), "cannot enter /nonexistent-folder to run /bin/true: No such file or directory\n");
  EXPECT_EQ(c.wait(20s)->exit_code(), 127);
}

TEST(Child, AnOwnProcessGroupOnlyWhenAsked) {
  for (const bool own : {true, false}) {
    SpawnOptions o;
    o.argv = {"/bin/sh", "-c", "echo started; exec sleep 60"};
    o.output = Output::Pipe;
    o.own_process_group = own;
    Child c(std::move(o));
    std::string out;
    ASSERT_TRUE(read_until(c, out, "started"));  // setpgid has run
    if (own) EXPECT_EQ(::getpgid(c.pid()), c.pid());
    else EXPECT_EQ(::getpgid(c.pid()), ::getpgrp());
  }
}

// conbe-launch blocks SIGINT/SIGTERM/SIGCHLD (its signalfd) and ignores SIGPIPE; its components must
// not start that way (a blocked SIGTERM would not stop one; an ignored SIGPIPE survives exec).
TEST(Child, StartsWithNoSignalBlockedAndSigpipeAtItsDefault) {
  sigset_t blocked, saved;
  sigemptyset(&blocked);
  sigaddset(&blocked, SIGTERM);
  ::sigprocmask(SIG_BLOCK, &blocked, &saved);
  const auto previous = ::signal(SIGPIPE, SIG_IGN);
  SpawnOptions o;
  o.argv = {"/bin/grep", "-E", "^Sig(Blk|Ign):", "/proc/self/status"};
  o.output = Output::Pipe;
  Child c(std::move(o));
  ::signal(SIGPIPE, previous);
  ::sigprocmask(SIG_SETMASK, &saved, nullptr);
  std::istringstream lines(all_output(c));
  std::map<std::string, unsigned long long> masks;
  for (std::string name, hex; lines >> name >> hex;) masks[name] = std::stoull(hex, nullptr, 16);
  ASSERT_EQ(masks.size(), 2u);
  EXPECT_EQ(masks["SigBlk:"], 0u);
  EXPECT_EQ(masks["SigIgn:"] & (1ull << (SIGPIPE - 1)), 0u);
}

/// The pid of `sleep 60` started (with `pdeathsig`, or none) by an intermediate process that then exits.
pid_t orphan(std::optional<int> pdeathsig) {
  int fds[2];
  if (::pipe(fds) != 0) return -1;
  const pid_t middle = ::fork();
  if (middle == 0) {
    ::close(fds[0]);
    SpawnOptions o;
    o.argv = {"/bin/sleep", "60"};
    o.parent_death_signal = pdeathsig;
    Child c(std::move(o));
    const pid_t pid = c.pid();
    [[maybe_unused]] const auto n = ::write(fds[1], &pid, sizeof pid);
    ::_exit(0);  // no destructor: the child is left to the kernel's parent-death signal
  }
  ::close(fds[1]);
  pid_t pid = -1;
  if (::read(fds[0], &pid, sizeof pid) != sizeof pid) pid = -1;
  ::close(fds[0]);
  ::waitpid(middle, nullptr, 0);
  return pid;
}

TEST(Child, TheParentDeathSignalEndsTheChildWhenItsParentDies) {
  const pid_t with = orphan(SIGKILL);
  const pid_t without = orphan(std::nullopt);
  ASSERT_GT(with, 0);
  ASSERT_GT(without, 0);
  EXPECT_TRUE(ends_within(with, 20s));
  EXPECT_FALSE(ended(without));  // no parent-death signal: the orphan lives on
  ::kill(without, SIGKILL);
}

TEST(Child, AMovedChildIsOwnedByItsNewObject) {
  Child a = shell("exec sleep 60");
  const pid_t pid = a.pid();
  Child b = std::move(a);
  EXPECT_EQ(a.pid(), -1);  // NOLINT(bugprone-use-after-move): the moved-from object owns nothing
  EXPECT_EQ(b.pid(), pid);
  EXPECT_TRUE(b.running());
  EXPECT_EQ(b.stop(10s).signal(), SIGTERM);
}

TEST(Child, NoCommandIsAnError) { EXPECT_THROW(Child(SpawnOptions{}), std::runtime_error); }

}  // namespace
}  // namespace conbe::process
