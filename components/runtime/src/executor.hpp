#pragma once
// Runs every callback of a Node on one thread: subscriptions (sources) flag themselves ready from
// DDS threads, timers fall due, and spin() takes the work in turn from next(). A source can be
// removed (Node::unsubscribe): a ready flag it left is discarded, and a late notify_ready of it is
// ignored; source numbers are never reused, so a stale one cannot wake another subscription.
// Internal to the runtime.

#include "timer_schedule.hpp"

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <vector>

namespace conbe::rt::detail {

class Executor {
 public:
  /// A new source; numbers count up from 0.
  size_t add_source();
  /// The source is gone: its pending readiness is dropped and it never comes out of next() again.
  void remove_source(size_t source);
  /// From any thread: the source has work (ignored for a removed source).
  void notify_ready(size_t source);
  /// Makes next() return (with no work) once, for housekeeping on the spin thread.
  void wake();
  void add_timer(std::chrono::nanoseconds period, std::function<void()> cb);
  /// `cb` once, at `when` (TimerSchedule::add_once).
  void add_timer_at(std::chrono::steady_clock::time_point when, std::function<void()> cb);
  /// The first call's exit code wins.
  void stop(int exit_code);
  [[nodiscard]] bool stopped() const;
  [[nodiscard]] int exit_code() const;

  /// Waits for work and returns it: the due timers' callbacks (in the order they were added) and
  /// the ready sources (in source order, each once however often it was notified). False once
  /// stopped.
  bool next(std::vector<size_t>& sources, std::vector<std::function<void()>*>& due);

 private:
  enum class SourceState : uint8_t { Idle, Ready, Removed };
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<SourceState> sources_;
  TimerSchedule timers_;
  bool woken_ = false;
  bool stopped_ = false;
  int exit_code_ = 0;
};

}  // namespace conbe::rt::detail
