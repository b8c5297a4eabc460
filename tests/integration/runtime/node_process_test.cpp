// A component as a real process: bad configuration exits 2 with file, line and key; SIGTERM and
// SIGINT end it cleanly (exit 0); --help lists its parameters; a log into a closed pipe is not fatal
// (SIGPIPE); a callback that never returns does not keep it from stopping (forced exit, stop hooks).
#include "conbe/testing/process.hpp"
#include "conbe/testing/temp_dir.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <thread>

using namespace std::chrono_literals;
using conbe::testing::bin;
using conbe::testing::Process;

TEST(NodeProcess, MonitorRejectsABadDdsConfigWithFileLineAndKey) {
  conbe::testing::TempDir dir;
  const std::string file = dir.write("dds.yaml", "domain_id: 300\n");
  Process p({bin("conbe-monitor"), "--dds", file, "list"});
  EXPECT_EQ(p.wait(20s), 2);
  EXPECT_NE(p.output().find("dds.yaml:1: key 'domain_id': expected a number in [0, 232], got '300'"), std::string::npos)
      << p.output();
}

TEST(NodeProcess, StopsCleanlyOnSigtermAndSigint) {
  for (int sig : {SIGTERM, SIGINT}) {
    Process p({bin("conbe-monitor"), "hz", "nothing_here"});
    std::this_thread::sleep_for(1s);
    ASSERT_TRUE(p.running()) << p.output();
    p.signal(sig);
    EXPECT_EQ(p.wait(10s), 0) << p.output();
  }
}

TEST(NodeProcess, ALogIntoAClosedPipeIsNotFatal) {
  // The component's stdout and stderr are a pipe whose reader is gone (a SIGKILLed launcher): the
  // line it logs at SIGTERM gets EPIPE, and it still stops in order, exit 0 (SIGPIPE would be 141).
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const std::string exe = bin("conbe-test-talker");
  const std::string domain = "ROS_DOMAIN_ID=" + std::to_string(conbe::testing::unique_domain_id());
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    dup2(fds[1], STDOUT_FILENO);
    dup2(fds[1], STDERR_FILENO);
    close(fds[0]);
    close(fds[1]);
    putenv(const_cast<char*>(domain.c_str()));
    execl(exe.c_str(), exe.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(fds[1]);
  close(fds[0]);  // the reader goes away
  std::this_thread::sleep_for(2s);  // its participant is up (not asserted: only that it survives)
  kill(pid, SIGTERM);
  int status = 0;
  for (int i = 0; i < 2000 && waitpid(pid, &status, WNOHANG) == 0; ++i) std::this_thread::sleep_for(10ms);
  if (waitpid(pid, &status, WNOHANG) == 0) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    FAIL() << "did not stop";
  }
  EXPECT_FALSE(WIFSIGNALED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status;
}

TEST(NodeProcess, ACallbackThatNeverReturnsDoesNotKeepItFromStopping) {
  // The first timer callback blocks for 10 minutes; SIGTERM arrives meanwhile. With a stop timeout of
  // 1 s the runtime forces the exit (code 3) after running the stop hooks.
  Process p({bin("conbe-test-talker"), "hang_s:=600"}, {{"CONBE_STOP_TIMEOUT_S", "1"}});
  ASSERT_TRUE(p.wait_for_output("hanging in a callback", 20s)) << p.output();
  p.signal(SIGTERM);
  EXPECT_EQ(p.wait(60s), 3) << p.output();
  EXPECT_NE(p.output().find("talker stop hook ran"), std::string::npos) << p.output();
  EXPECT_NE(p.output().find("forcing the exit"), std::string::npos) << p.output();
}
