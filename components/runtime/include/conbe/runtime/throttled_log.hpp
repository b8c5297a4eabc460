#pragma once
// Repeated warnings, rate-limited with a count (issue 13: a 10 kHz flood of NaN targets wrote one
// WARN line per sample, 4 MB of log in 10 s). Per key (what is wrong, where), the first warning is
// written at once; later ones at most once per period, each saying how many like it were not
// written since the last line, so nothing is lost from the count.
//
//   conbe::rt::ThrottledLog warnings(node.log());
//   warnings.warn("joint_targets/arm: refused", "joint_targets/arm frame 7: refused: NaN position");
//   -> "... refused: NaN position (+9999 more like it in the last 1 s)"

#include "conbe/runtime/log.hpp"

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <string>

namespace conbe::rt {

class ThrottledLog {
 public:
  using Clock = std::chrono::steady_clock;
  using Sink = std::function<void(const std::string& line)>;

  /// Writes through `log` at WARN level.
  explicit ThrottledLog(const Logger& log, Clock::duration period = std::chrono::seconds(1));
  /// Writes every line that passes to `sink` (tests).
  explicit ThrottledLog(Sink sink, Clock::duration period = std::chrono::seconds(1));

  /// Writes `message` if `key` has not been written within the period, with the count of those
  /// held back since; else counts it. `now` is only for pacing (tests pass their own).
  void warn(const std::string& key, const std::string& message, Clock::time_point now = Clock::now());
  /// Writes a last line for every key with warnings held back ("... N more like it").
  void flush();

  /// Every warning given, written or not.
  [[nodiscard]] uint64_t total() const { return total_; }

 private:
  struct Entry {
    Clock::time_point last_written{};
    uint64_t held_back = 0;
    std::string last_message;
  };
  void write(const std::string& message, uint64_t held_back);
  Sink sink_;
  Clock::duration period_;
  std::map<std::string, Entry> entries_;
  uint64_t total_ = 0;
};

}  // namespace conbe::rt
