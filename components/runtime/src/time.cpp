#include "conbe/runtime/time.hpp"

#include <chrono>
#include <cmath>

namespace conbe::rt {

int64_t to_ns(const builtin_interfaces::msg::Time& t) {
  return static_cast<int64_t>(t.sec()) * 1'000'000'000 + static_cast<int64_t>(t.nanosec());
}

double to_seconds(const builtin_interfaces::msg::Time& t) {
  return static_cast<double>(t.sec()) + static_cast<double>(t.nanosec()) * 1e-9;
}

builtin_interfaces::msg::Time time_from_ns(int64_t ns) {
  builtin_interfaces::msg::Time t;
  int64_t sec = ns / 1'000'000'000;
  int64_t rem = ns % 1'000'000'000;
  if (rem < 0) {
    rem += 1'000'000'000;
    --sec;
  }
  t.sec(static_cast<int32_t>(sec));
  t.nanosec(static_cast<uint32_t>(rem));
  return t;
}

builtin_interfaces::msg::Time time_from_seconds(double s) {
  return time_from_ns(static_cast<int64_t>(std::llround(s * 1e9)));
}

int64_t wall_clock_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace conbe::rt
