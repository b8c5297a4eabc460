#include "conbe/keystore/openssl.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

extern char** environ;

namespace conbe::keystore {

void openssl(const std::vector<std::string>& args) {
  std::vector<std::string> argv{"openssl"};
  argv.insert(argv.end(), args.begin(), args.end());
  std::string command;
  for (const auto& a : argv) command += (command.empty() ? "" : " ") + a;

  // openssl's own output goes to a temporary file, so a failure can quote it and a success stays quiet.
  char log_path[] = "/tmp/conbe-keystore-openssl-XXXXXX";
  const int log_fd = mkstemp(log_path);
  if (log_fd < 0) throw OpensslError("cannot create a temporary file for openssl's output");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, log_fd, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, log_fd, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", 0, 0);
  std::vector<char*> cargv;
  for (auto& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  pid_t pid = -1;
  const int spawned = posix_spawnp(&pid, "openssl", &actions, nullptr, cargv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(log_fd);
  int status = 0;
  if (spawned == 0)
    while (waitpid(pid, &status, 0) < 0) {
    }
  std::ostringstream printed;
  printed << std::ifstream(log_path).rdbuf();
  std::remove(log_path);
  if (spawned != 0)
    throw OpensslError("cannot run openssl (is Debian's 'openssl' package installed? bringup/install-deps installs it)");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw OpensslError("'" + command + "' failed:\n" + printed.str());
}

}  // namespace conbe::keystore
