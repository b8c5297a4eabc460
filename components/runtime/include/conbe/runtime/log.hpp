#pragma once
// Logging prefixed with the component's name: "[motivation] WARN  message". One line per call,
// written whole, so lines of concurrent threads never interleave.

#include <sstream>
#include <string>

namespace conbe::rt {

enum class LogLevel { Debug = 0, Info = 1, Warn = 2, Error = 3 };

class Logger {
 public:
  explicit Logger(std::string component, LogLevel threshold = LogLevel::Info);
  void write(LogLevel level, const std::string& message) const;
  void set_threshold(LogLevel level) { threshold_ = level; }

  template <class... Args> void debug(const Args&... args) const { emit(LogLevel::Debug, args...); }
  template <class... Args> void info(const Args&... args) const { emit(LogLevel::Info, args...); }
  template <class... Args> void warn(const Args&... args) const { emit(LogLevel::Warn, args...); }
  template <class... Args> void error(const Args&... args) const { emit(LogLevel::Error, args...); }

 private:
  template <class... Args> void emit(LogLevel level, const Args&... args) const {
    if (level < threshold_) return;
    std::ostringstream out;
    (out << ... << args);
    write(level, out.str());
  }
  std::string component_;
  LogLevel threshold_;
};

}  // namespace conbe::rt
