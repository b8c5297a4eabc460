#include "timer_schedule.hpp"

#include <algorithm>

namespace conbe::rt::detail {

void TimerSchedule::add(std::chrono::nanoseconds period, Clock::time_point now, std::function<void()> callback) {
  timers_.push_back({period, now + period, std::move(callback)});
}

void TimerSchedule::add_once(Clock::time_point when, std::function<void()> callback) {
  timers_.push_back({std::chrono::nanoseconds::zero(), when, std::move(callback)});
}

TimerSchedule::Clock::time_point TimerSchedule::collect_due(Clock::time_point now, Clock::time_point latest,
                                                            std::vector<std::function<void()>*>& due) {
  timers_.remove_if([](const Timer& t) { return t.spent; });
  auto wake = latest;
  for (auto& t : timers_) {
    if (t.period == std::chrono::nanoseconds::zero()) {
      if (t.next_due <= now) {
        due.push_back(&t.callback);
        t.spent = true;
      } else {
        wake = std::min(wake, t.next_due);
      }
      continue;
    }
    if (t.next_due <= now) {
      due.push_back(&t.callback);
      t.next_due += t.period;
      if (t.next_due < now) t.next_due = now + t.period;  // fell behind: skip, do not burst
    }
    wake = std::min(wake, t.next_due);
  }
  return wake;
}

}  // namespace conbe::rt::detail
