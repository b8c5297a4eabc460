// with_test_domain CMD [ARGS...]: runs CMD on a DDS test domain of its own (unique_domain_id(), held
// while CMD runs) and on localhost only, and exits with CMD's exit code. For test scripts in other
// languages (tests/js) that launch conbe processes: they get the isolation the C++ tests get.
#include "conbe/testing/process.hpp"

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: with_test_domain CMD [ARGS...]\n");
    return 2;
  }
  const int id = conbe::testing::unique_domain_id();  // also sets ROS_LOCALHOST_ONLY=1
  setenv("ROS_DOMAIN_ID", std::to_string(id).c_str(), 1);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    std::perror("with_test_domain: fork");
    return 1;
  }
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGTERM);  // a killed wrapper (ctest's timeout) takes the test along
    if (getppid() != parent) _exit(127);
    execvp(argv[1], argv + 1);
    std::perror("with_test_domain: exec");
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}
