#pragma once
// Time on the wire: 8N1 is 10 bits per byte. One place computes it, in seconds, so the serial
// deadlines, the simulator's pacing and the benchmark's limits agree.

#include <chrono>
#include <cstddef>

namespace conbe::hw {

[[nodiscard]] constexpr double wire_time_s(size_t bytes, double baud_bps) {
  return static_cast<double>(bytes) * 10.0 / baud_bps;
}

/// How long a request/reply may take: out bytes + return delay + reply bytes + a margin (scheduling,
/// USB latency timer). Everything in seconds.
[[nodiscard]] constexpr double reply_timeout_s(size_t out_bytes, size_t reply_bytes, double baud_bps,
                                               double return_delay_s, double margin_s) {
  return wire_time_s(out_bytes + reply_bytes, baud_bps) + return_delay_s + margin_s;
}

[[nodiscard]] inline std::chrono::nanoseconds to_duration(double seconds) {
  return std::chrono::nanoseconds(static_cast<long long>(seconds * 1e9));
}

}  // namespace conbe::hw
