// What a publish costs the writer's process beyond the thread that publishes: the wake-ups of its
// other threads (Fast DDS's event thread and receive threads) while samples go to a reliable reader
// in another process. Fast DDS's default restarts each reliable reader's NACK-suppression timer at
// every send, which wakes the event thread once per sample and reader, and that wake-up took the
// publishing thread's core in the middle of its publish (docs/performance.md, "NACK suppression").
#include "conbe/runtime/node.hpp"
#include "conbe/testing/process.hpp"
#include "in_process_node.hpp"

#include <EmotionPubSubTypes.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

namespace {

using namespace std::chrono_literals;
using conbe::testing::bin;
using conbe::testing::Process;

/// The voluntary context switches (each time a thread went to sleep) of every thread of this
/// process but the calling one.
long other_threads_sleeps() {
  long total = 0;
  const std::string self = std::to_string(gettid());
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
    if (task.path().filename() == self) continue;
    std::ifstream status(task.path() / "status");
    std::string line;
    while (std::getline(status, line))
      if (line.rfind("voluntary_ctxt_switches:", 0) == 0) total += std::stol(line.substr(line.find(':') + 1));
  }
  return total;
}

TEST(WriterWakeups, PublishingToAReliableReaderDoesNotWakeTheWritersOtherThreadsForEverySample) {
  setenv("ROS_DOMAIN_ID", std::to_string(conbe::testing::unique_domain_id()).c_str(), 1);
  auto node = conbe::testing::in_process_node("waking_writer");
  auto pub = node->publisher<conbe_msgs::msg::EmotionState>("emotion", conbe::rt::Qos::Pipeline);
  Process listener({bin("conbe-test-listener")});
  conbe_msgs::msg::EmotionState e;
  uint64_t step = 0;
  // Until the reader hears samples: paired, and its first acknowledgements are behind us.
  for (; step < 3000 && listener.output().find("heard step") == std::string::npos; ++step) {
    e.step(step);
    pub.publish(e);
    std::this_thread::sleep_for(2ms);
  }
  ASSERT_NE(listener.output().find("heard step"), std::string::npos) << listener.output();
  std::this_thread::sleep_for(300ms);

  constexpr int kSamples = 300;
  const long before = other_threads_sleeps();
  for (int i = 0; i < kSamples; ++i, ++step) {
    e.step(step);
    pub.publish(e);
    std::this_thread::sleep_for(2ms);  // each sample alone: nothing pending to merge wake-ups into
  }
  const long sleeps = other_threads_sleeps() - before;
  std::printf("%ld wake-ups of the writer's other threads for %d samples\n", sleeps, kSamples);
  // What remains is the reliable protocol's own traffic: a heartbeat every 250 ms and its ACKNACKs.
  EXPECT_LT(sleeps, kSamples / 4) << sleeps << " wake-ups of the writer's other threads for " << kSamples << " samples";
  ASSERT_TRUE(conbe::testing::wait_until(
      [&] { return listener.output().find("heard step " + std::to_string(step - 1) + "\n") != std::string::npos; }, 20s))
      << "the reader did not hear the last sample:\n" << listener.output();
  listener.signal(SIGINT);
  EXPECT_EQ(listener.wait(20s), 0) << listener.output();
}

}  // namespace
