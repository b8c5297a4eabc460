#include "conbe/runtime/log.hpp"

#include <unistd.h>

#include <cerrno>

#include <string>

namespace conbe::rt {

Logger::Logger(std::string component, LogLevel threshold) : component_(std::move(component)), threshold_(threshold) {}

void Logger::write(LogLevel level, const std::string& message) const {
  if (level < threshold_) return;
  static constexpr const char* kNames[] = {"DEBUG", "INFO ", "WARN ", "ERROR"};
  const std::string line = "[" + component_ + "] " + kNames[static_cast<int>(level)] + " " + message + "\n";
  // One write(2) per line: lines from concurrent threads and processes never interleave.
  const int fd = level >= LogLevel::Warn ? STDERR_FILENO : STDOUT_FILENO;
  // A failed write (EPIPE: the reader is gone, SIGPIPE being ignored by the runtime) loses the
  // line, never the process.
  size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<size_t>(n);
  }
}

}  // namespace conbe::rt
