// conbe-record started AFTER the sim robot (bringup/sim.yaml on condition 1, looping) still records
// what the robot published latched (transient local) before it started: both SOM maps (cognition
// publishes them once, at start) and every component's declared parameters (each runtime publishes
// them once, at start). The recorder reads a topic whose publishers are all transient local as
// transient local, so DDS hands it those samples as it joins. Ordered by events, not by time: the
// recorder starts once the replay plays (every component is up and has published), and stops once it
// has recorded live traffic after its subscriptions.
#include "conbe/mcap/reader.hpp"
#include "conbe/testing/process.hpp"
#include "conbe/testing/temp_dir.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <thread>

using namespace std::chrono_literals;

namespace {

const std::string kSource = CONBE_SOURCE_DIR;
const std::string kBuild = CONBE_BUILD_DIR;

/// NodeParameters.node: the first field, a CDR string (little endian after the 4-byte header).
std::string node_of(const std::vector<uint8_t>& cdr) {
  uint32_t length = 0;
  if (cdr.size() < 8) return "";
  std::memcpy(&length, cdr.data() + 4, 4);
  if (length == 0 || 8 + length > cdr.size()) return "";
  return std::string(reinterpret_cast<const char*>(cdr.data() + 8), length - 1);  // without its NUL
}

/// The message count of the newest progress line in the recorder's output.
uint64_t recorded_messages(const std::string& output) {
  static const std::regex progress(": ([0-9]+) messages, ");
  uint64_t n = 0;
  for (auto it = std::sregex_iterator(output.begin(), output.end(), progress); it != std::sregex_iterator(); ++it)
    n = std::stoull((*it)[1]);
  return n;
}

}  // namespace

TEST(RecordLatched, ARecorderStartedAfterTheRobotRecordsItsMapsAndParameters) {
  const conbe::testing::TempDir dir;
  const std::string file = dir.file("late.mcap");
  conbe::testing::Process launch({conbe::testing::bin("conbe-launch"), kSource + "/bringup/sim.yaml", "--run-dir", dir.file("run"),
                                  "dataset:=" + kBuild + "/datasets/condition1", "bridge.bind_port:=0", "replay.loop:=true"});
  ASSERT_TRUE(launch.wait_for_output("playing ", 120s)) << launch.output();

  conbe::testing::Process recorder({conbe::testing::bin("conbe-record"), "-o", file, "progress_period_s:=0.2"});
  for (const char* t : {"/conbe/behavior/map", "/conbe/emotion/map", "/conbe/parameters", "/conbe/emotion"})
    ASSERT_TRUE(recorder.wait_for_output(std::string("recording ") + t + " (", 60s)) << t << "\n" << recorder.output();
  // Live messages recorded after the subscriptions: the latched ones came as they matched, before.
  const uint64_t at_subscription = recorded_messages(recorder.output());
  const auto deadline = std::chrono::steady_clock::now() + 120s;
  while (recorded_messages(recorder.output()) < at_subscription + 300 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(100ms);
  ASSERT_TRUE(launch.running()) << "the robot stopped before the recorder had it: " << launch.output();
  ASSERT_EQ(recorder.stop(), 0) << recorder.output();
  launch.stop();

  std::map<std::string, std::vector<std::vector<uint8_t>>> data;
  const auto scan = conbe::mcap::Reader::open(file).scan(
      [&](const conbe::mcap::MessageView& m) { data[m.channel.topic].emplace_back(m.data.begin(), m.data.end()); });
  ASSERT_TRUE(scan.complete);
  EXPECT_EQ(data["/conbe/behavior/map"].size(), 1u) << "cognition publishes its behavior map once, before the recorder started";
  EXPECT_EQ(data["/conbe/emotion/map"].size(), 1u);
  std::set<std::string> nodes;
  for (const auto& m : data["/conbe/parameters"]) nodes.insert(node_of(m));
  for (const char* n : {"replay", "dopamine", "motivation", "cognition", "emotion", "behavior", "motion", "hw_dynamixel", "eyes", "bridge"})
    EXPECT_TRUE(nodes.count(n)) << n << "'s parameters (published at its start) are not in the recording";
  EXPECT_GT(data["/conbe/emotion"].size(), 0u) << "live traffic recorded too";
}
