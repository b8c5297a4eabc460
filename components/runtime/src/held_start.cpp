#include "held_start.hpp"

#include "conbe/runtime/config.hpp"
#include "node_command_line.hpp"

#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <string>

namespace conbe::rt::detail {

void hold_until_launched(const std::optional<ComponentInterface>& declared) {
  const char* variable = std::getenv(kHeldStartFdVariable);
  if (!variable) return;
  const std::string text = variable;
  // Not for the processes this one starts.
  ::unsetenv(kHeldStartFdVariable);
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 6)
    throw ConfigError(std::string("$") + kHeldStartFdVariable + ": expected a file descriptor, got '" + text + "'");
  const int fd = std::stoi(text);
  const std::string json = declared ? to_json(*declared) : std::string();
  for (std::size_t sent = 0; sent < json.size();) {
    const ssize_t n = ::write(fd, json.data() + sent, json.size() - sent);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // the launcher is gone: the read below ends it
    sent += static_cast<std::size_t>(n);
  }
  ::shutdown(fd, SHUT_WR);  // the launcher reads to the end
  std::string answer;
  char buffer[256];
  while (answer.find('\n') == std::string::npos) {
    const ssize_t n = ::read(fd, buffer, sizeof(buffer));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    answer.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fd);
  const std::string start = "start ";
  if (answer.compare(0, start.size(), start) != 0 || answer.find('\n') == std::string::npos) throw ExitRequested(0);
  ::setenv("CONBE_LAUNCH_PEERS", answer.substr(start.size(), answer.find('\n') - start.size()).c_str(), 1);
}

}  // namespace conbe::rt::detail
