// The executor of a Node (executor.hpp, timer_schedule.hpp): which timers are due and in what
// order, and how ready subscriptions come out of next().
#include "executor.hpp"
#include "timer_schedule.hpp"

#include <gtest/gtest.h>

#include <string>
#include <thread>

namespace {

using namespace std::chrono_literals;
using conbe::rt::detail::Executor;
using conbe::rt::detail::TimerSchedule;
using Clock = TimerSchedule::Clock;

const Clock::time_point t0{};  // a fixed origin: no clock is read

TEST(TimerSchedule, ATimerIsFirstDueOnePeriodAfterItWasAddedAndWakesTheWaitThen) {
  TimerSchedule timers;
  int fired = 0;
  timers.add(100ms, t0, [&] { ++fired; });
  std::vector<std::function<void()>*> due;
  EXPECT_EQ(timers.collect_due(t0 + 99ms, t0 + 10s, due), t0 + 100ms);
  EXPECT_TRUE(due.empty());
  EXPECT_EQ(timers.collect_due(t0 + 100ms, t0 + 10s, due), t0 + 200ms);
  ASSERT_EQ(due.size(), 1u);
  (*due[0])();
  EXPECT_EQ(fired, 1);
}

TEST(TimerSchedule, DueTimersComeInTheOrderTheyWereAddedAndTheWakeIsTheSoonestNextDue) {
  TimerSchedule timers;
  std::string order;
  timers.add(30ms, t0, [&] { order += "a"; });
  timers.add(10ms, t0, [&] { order += "b"; });
  timers.add(20ms, t0, [&] { order += "c"; });
  std::vector<std::function<void()>*> due;
  const auto wake = timers.collect_due(t0 + 30ms, t0 + 10s, due);
  for (auto* cb : due) (*cb)();
  EXPECT_EQ(order, "abc");
  // a next at 60; b (due at 10, 20 missed) next at 40; c at 40.
  EXPECT_EQ(wake, t0 + 40ms);
}

TEST(TimerSchedule, ATimerThatFellBehindRunsOnceAndSkipsTheMissedTicks) {
  TimerSchedule timers;
  int fired = 0;
  timers.add(10ms, t0, [&] { ++fired; });
  std::vector<std::function<void()>*> due;
  // 55 ms late: 5 ticks missed; it runs once, next due a full period from now (no burst).
  EXPECT_EQ(timers.collect_due(t0 + 65ms, t0 + 10s, due), t0 + 75ms);
  EXPECT_EQ(due.size(), 1u);
  due.clear();
  EXPECT_EQ(timers.collect_due(t0 + 70ms, t0 + 10s, due), t0 + 75ms);
  EXPECT_TRUE(due.empty());
}

TEST(TimerSchedule, ATimerOnTimeKeepsItsPhase) {
  TimerSchedule timers;
  timers.add(10ms, t0, [] {});
  std::vector<std::function<void()>*> due;
  // A little late (3 ms) but within the period: the next tick stays on the 10 ms grid.
  EXPECT_EQ(timers.collect_due(t0 + 13ms, t0 + 10s, due), t0 + 20ms);
}

TEST(TimerSchedule, AOneShotIsDueOnceAtItsTimeAndThenGone) {
  TimerSchedule timers;
  int fired = 0;
  timers.add_once(t0 + 50ms, [&] { ++fired; });
  timers.add(100ms, t0, [] {});
  std::vector<std::function<void()>*> due;
  EXPECT_EQ(timers.collect_due(t0 + 10ms, t0 + 10s, due), t0 + 50ms);  // it is the soonest wake
  EXPECT_TRUE(due.empty());
  EXPECT_EQ(timers.collect_due(t0 + 60ms, t0 + 10s, due), t0 + 100ms);
  ASSERT_EQ(due.size(), 1u);
  (*due[0])();  // handed out: still valid until the next collect
  EXPECT_EQ(fired, 1);
  due.clear();
  EXPECT_EQ(timers.collect_due(t0 + 70ms, t0 + 10s, due), t0 + 100ms);
  EXPECT_TRUE(due.empty());
  due.clear();
  EXPECT_EQ(timers.collect_due(t0 + 100ms, t0 + 10s, due), t0 + 200ms);
  EXPECT_EQ(due.size(), 1u) << "only the periodic one";
}

TEST(TimerSchedule, WithoutTimersTheWakeIsTheLatestGiven) {
  TimerSchedule timers;
  std::vector<std::function<void()>*> due;
  EXPECT_EQ(timers.collect_due(t0, t0 + 1s, due), t0 + 1s);
  EXPECT_TRUE(timers.empty());
}

TEST(Executor, ReadySourcesComeOutOnceInSourceOrderHoweverOftenNotified) {
  Executor executor;
  const size_t a = executor.add_source(), b = executor.add_source(), c = executor.add_source();
  EXPECT_EQ(a, 0u);
  EXPECT_EQ(c, 2u);
  executor.notify_ready(c);
  executor.notify_ready(a);
  executor.notify_ready(c);
  std::vector<size_t> sources;
  std::vector<std::function<void()>*> due;
  ASSERT_TRUE(executor.next(sources, due));
  EXPECT_EQ(sources, (std::vector<size_t>{a, c}));
  EXPECT_TRUE(due.empty());
  executor.notify_ready(b);
  ASSERT_TRUE(executor.next(sources, due));
  EXPECT_EQ(sources, (std::vector<size_t>{b}));
}

TEST(Executor, ARemovedSourceLosesItsPendingReadinessAndIgnoresLateNotifications) {
  Executor executor;
  const size_t a = executor.add_source(), b = executor.add_source();
  executor.notify_ready(a);
  executor.notify_ready(b);
  executor.remove_source(a);
  executor.notify_ready(a);  // a listener's hand-off that raced the removal
  std::vector<size_t> sources;
  std::vector<std::function<void()>*> due;
  ASSERT_TRUE(executor.next(sources, due));
  EXPECT_EQ(sources, (std::vector<size_t>{b}));
  // Numbers are not reused: a new source cannot inherit a's stale hand-offs.
  EXPECT_EQ(executor.add_source(), 2u);
}

TEST(Executor, WakeReturnsOnceWithoutWork) {
  Executor executor;
  executor.add_source();
  executor.wake();
  std::vector<size_t> sources{7};
  std::vector<std::function<void()>*> due;
  ASSERT_TRUE(executor.next(sources, due));
  EXPECT_TRUE(sources.empty());
  EXPECT_TRUE(due.empty());
}

TEST(Executor, StopEndsAWaitingNextAndTheFirstExitCodeWins) {
  Executor executor;
  executor.add_source();
  std::thread stopper([&] {
    std::this_thread::sleep_for(20ms);  // lets next() wait (not an assertion on time)
    executor.stop(4);
    executor.stop(9);
  });
  std::vector<size_t> sources;
  std::vector<std::function<void()>*> due;
  EXPECT_FALSE(executor.next(sources, due));
  stopper.join();
  EXPECT_TRUE(executor.stopped());
  EXPECT_EQ(executor.exit_code(), 4);
  executor.notify_ready(0);
  EXPECT_FALSE(executor.next(sources, due));
}

TEST(Executor, ANotificationFromAnotherThreadWakesAWaitingNext) {
  Executor executor;
  const size_t s = executor.add_source();
  std::thread notifier([&] { executor.notify_ready(s); });
  std::vector<size_t> sources;
  std::vector<std::function<void()>*> due;
  ASSERT_TRUE(executor.next(sources, due));
  EXPECT_EQ(sources, (std::vector<size_t>{s}));
  notifier.join();
}

TEST(Executor, ATimerComesDueThroughNext) {
  Executor executor;
  int fired = 0;
  executor.add_timer(1ms, [&] { ++fired; });
  std::vector<size_t> sources;
  std::vector<std::function<void()>*> due;
  ASSERT_TRUE(executor.next(sources, due));
  ASSERT_EQ(due.size(), 1u);
  (*due[0])();
  EXPECT_EQ(fired, 1);
}

TEST(Executor, AOneShotTimerComesDueThroughNextNoSoonerThanAsked) {
  Executor executor;
  int fired = 0;
  const auto when = Clock::now() + 20ms;
  executor.add_timer_at(when + 1h, [&] { fired += 10; });  // a later one asked first: each comes at its time
  executor.add_timer_at(when, [&] { ++fired; });
  std::vector<size_t> sources;
  std::vector<std::function<void()>*> due;
  ASSERT_TRUE(executor.next(sources, due));
  EXPECT_GE(Clock::now(), when);
  EXPECT_TRUE(sources.empty());
  ASSERT_EQ(due.size(), 1u);
  (*due[0])();
  EXPECT_EQ(fired, 1);
  // Spent: a source made ready now comes out alone, and nothing else is pending.
  const size_t s = executor.add_source();
  executor.notify_ready(s);
  ASSERT_TRUE(executor.next(sources, due));
  EXPECT_EQ(sources, (std::vector<size_t>{s}));
  EXPECT_TRUE(due.empty());
}

}  // namespace
