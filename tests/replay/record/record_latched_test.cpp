// conbe-record started AFTER the sim robot (bringup/sim.yaml on condition 1, looping) still records
// what the robot published latched (transient local) before it started: both SOM maps (cognition
// publishes them once, at start) and every component's declared parameters (each runtime publishes
// them once, at start). The recorder reads a topic whose publishers are all transient local as
// transient local, so DDS hands it those samples as it joins. Ordered by events, not by time: the
// recorder starts once the replay plays (every component is up and has published), and stops once the
// file it is writing holds every latched sample and live traffic.
#include "conbe/mcap/reader.hpp"
#include "conbe/testing/process.hpp"
#include "conbe/testing/temp_dir.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <map>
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

}  // namespace

TEST(RecordLatched, ARecorderStartedAfterTheRobotRecordsItsMapsAndParameters) {
  const conbe::testing::TempDir dir;
  const std::string file = dir.file("late.mcap");
  conbe::testing::Process launch({conbe::testing::bin("conbe-launch"), kSource + "/bringup/sim.yaml", "--run-dir", dir.file("run"),
                                  "dataset:=" + kBuild + "/datasets/condition1", "bridge.bind_port:=0", "replay.loop:=true"});
  ASSERT_TRUE(launch.wait_for_output("playing ", 120s)) << launch.output();

  conbe::testing::Process recorder({conbe::testing::bin("conbe-record"), "-o", file});
  for (const char* t : {"/conbe/behavior/map", "/conbe/emotion/map", "/conbe/parameters", "/conbe/emotion"})
    ASSERT_TRUE(recorder.wait_for_output(std::string("recording ") + t + " (", 60s)) << t << "\n" << recorder.output();
  // Every participant's latched samples come as the recorder matches its writers, which for a busy
  // participant (replay decodes both cameras) can be seconds after the subscription: the file the
  // recorder is writing is read (salvage: up to its last whole chunk) until everything is in it.
  const std::vector<std::string> kNodes = {"replay", "dopamine", "motivation", "cognition", "emotion", "behavior",
                                           "motion", "hw_dynamixel", "eyes", "bridge"};
  const auto recorded_so_far = [&file] {
    std::map<std::string, std::vector<std::vector<uint8_t>>> data;
    try {
      (void)conbe::mcap::Reader::open(file).scan(
          [&](const conbe::mcap::MessageView& m) { data[m.channel.topic].emplace_back(m.data.begin(), m.data.end()); },
          conbe::mcap::ScanMode::Salvage);
    } catch (const std::exception&) {  // not even the header written yet
    }
    return data;
  };
  const auto has_everything = [&kNodes](const std::map<std::string, std::vector<std::vector<uint8_t>>>& data) {
    std::set<std::string> nodes;
    if (const auto it = data.find("/conbe/parameters"); it != data.end())
      for (const auto& m : it->second) nodes.insert(node_of(m));
    for (const auto& n : kNodes)
      if (!nodes.count(n)) return false;
    for (const char* t : {"/conbe/behavior/map", "/conbe/emotion/map", "/conbe/emotion"})
      if (!data.count(t)) return false;
    return true;
  };
  const auto deadline = std::chrono::steady_clock::now() + 120s;
  while (!has_everything(recorded_so_far()) && std::chrono::steady_clock::now() < deadline && recorder.running())
    std::this_thread::sleep_for(300ms);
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
  for (const auto& n : kNodes)
    EXPECT_TRUE(nodes.count(n)) << n << "'s parameters (published at its start) are not in the recording";
  EXPECT_GT(data["/conbe/emotion"].size(), 0u) << "live traffic recorded too";
}
