#include "conbe/runtime/throttled_log.hpp"

#include <sstream>

namespace conbe::rt {

ThrottledLog::ThrottledLog(const Logger& log, Clock::duration period)
    : sink_([&log](const std::string& line) { log.warn(line); }), period_(period) {}

ThrottledLog::ThrottledLog(Sink sink, Clock::duration period) : sink_(std::move(sink)), period_(period) {}

void ThrottledLog::write(const std::string& message, uint64_t held_back) {
  if (held_back == 0) {
    sink_(message);
    return;
  }
  std::ostringstream line;
  line << message << " (+" << held_back << " more like it since the last such line, not written)";
  sink_(line.str());
}

void ThrottledLog::warn(const std::string& key, const std::string& message, Clock::time_point now) {
  ++total_;
  auto [it, first] = entries_.try_emplace(key);
  Entry& e = it->second;
  if (first || now - e.last_written >= period_) {
    write(message, e.held_back);
    e.last_written = now;
    e.held_back = 0;
    e.last_message.clear();
    return;
  }
  ++e.held_back;
  e.last_message = message;
}

void ThrottledLog::flush() {
  for (auto& [key, e] : entries_) {
    if (e.held_back == 0) continue;
    std::ostringstream line;
    line << e.last_message << " (the last of " << e.held_back << " more like it, not written)";
    sink_(line.str());
    e.held_back = 0;
  }
}

}  // namespace conbe::rt
