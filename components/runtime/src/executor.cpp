#include "executor.hpp"

namespace conbe::rt::detail {

size_t Executor::add_source() {
  std::lock_guard lock(mutex_);
  sources_.push_back(SourceState::Idle);
  return sources_.size() - 1;
}

void Executor::remove_source(size_t source) {
  std::lock_guard lock(mutex_);
  if (source < sources_.size()) sources_[source] = SourceState::Removed;
}

void Executor::notify_ready(size_t source) {
  {
    std::lock_guard lock(mutex_);
    if (source >= sources_.size() || sources_[source] == SourceState::Removed) return;
    sources_[source] = SourceState::Ready;
  }
  cv_.notify_one();
}

void Executor::wake() {
  {
    std::lock_guard lock(mutex_);
    woken_ = true;
  }
  cv_.notify_one();
}

void Executor::add_timer(std::chrono::nanoseconds period, std::function<void()> cb) {
  std::lock_guard lock(mutex_);
  timers_.add(period, TimerSchedule::Clock::now(), std::move(cb));
  cv_.notify_one();
}

void Executor::add_timer_at(std::chrono::steady_clock::time_point when, std::function<void()> cb) {
  std::lock_guard lock(mutex_);
  timers_.add_once(when, std::move(cb));
  cv_.notify_one();
}

void Executor::stop(int exit_code) {
  {
    std::lock_guard lock(mutex_);
    if (!stopped_) exit_code_ = exit_code;
    stopped_ = true;
  }
  cv_.notify_all();
}

bool Executor::stopped() const {
  std::lock_guard lock(mutex_);
  return stopped_;
}

int Executor::exit_code() const {
  std::lock_guard lock(mutex_);
  return exit_code_;
}

bool Executor::next(std::vector<size_t>& sources, std::vector<std::function<void()>*>& due) {
  sources.clear();
  due.clear();
  std::unique_lock lock(mutex_);
  while (!stopped_) {
    const auto now = TimerSchedule::Clock::now();
    auto wake = timers_.collect_due(now, now + std::chrono::seconds(1), due);
    for (size_t i = 0; i < sources_.size(); ++i)
      if (sources_[i] == SourceState::Ready) {
        sources_[i] = SourceState::Idle;
        sources.push_back(i);
      }
    if (!sources.empty() || !due.empty() || woken_) {
      woken_ = false;
      return true;
    }
    cv_.wait_until(lock, wake);
  }
  return false;
}

}  // namespace conbe::rt::detail
