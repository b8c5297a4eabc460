#pragma once
// The wall-clock timers of one Node (Node::every): which are due at a given time, and when the next
// one is. Pure bookkeeping over time points, so the executor's timer order can be tested without a
// clock. Internal to the runtime.

#include <chrono>
#include <functional>
#include <list>
#include <vector>

namespace conbe::rt::detail {

class TimerSchedule {
 public:
  using Clock = std::chrono::steady_clock;

  /// A timer first due one period after `now`.
  void add(std::chrono::nanoseconds period, Clock::time_point now, std::function<void()> callback);
  /// A callback due once, at `when`; dropped at the collect after the one that handed it out (its
  /// callback has run by then).
  void add_once(Clock::time_point when, std::function<void()> callback);

  /// Appends the callbacks of the timers due at `now` to `due`, in the order the timers were added,
  /// each at most once (a timer that fell more than a period behind skips the missed ticks instead
  /// of running them in a burst), and returns when the next timer is due (`latest` if sooner).
  Clock::time_point collect_due(Clock::time_point now, Clock::time_point latest, std::vector<std::function<void()>*>& due);

  [[nodiscard]] bool empty() const { return timers_.empty(); }

 private:
  struct Timer {
    std::chrono::nanoseconds period;  // zero: once
    Clock::time_point next_due;
    std::function<void()> callback;
    bool spent = false;  // a one-shot handed out
  };
  std::list<Timer> timers_;  // stable addresses: collect_due hands out pointers to callbacks
};

}  // namespace conbe::rt::detail
