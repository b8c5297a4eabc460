#pragma once
// Message stamps. Components compute from the stamps of their inputs, never from the wall clock:
// these helpers convert builtin_interfaces::msg::Time to and from seconds and nanoseconds.

#include <Time.h>

#include <cstdint>

namespace conbe::rt {

[[nodiscard]] int64_t to_ns(const builtin_interfaces::msg::Time& t);
[[nodiscard]] double to_seconds(const builtin_interfaces::msg::Time& t);
[[nodiscard]] builtin_interfaces::msg::Time time_from_ns(int64_t ns);
[[nodiscard]] builtin_interfaces::msg::Time time_from_seconds(double s);

/// Wall clock (system_clock) in ns: for the camera, the hardware, latency stamps and heartbeats only.
[[nodiscard]] int64_t wall_clock_ns();

}  // namespace conbe::rt
