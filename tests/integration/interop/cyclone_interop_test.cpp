// Issue 2: conbe's topic types interoperate with another DDS vendor. A Cyclone DDS participant
// (conbe-interop-cyclone, Cyclone's C API, types compiled by Cyclone's idlc from the conbe IDL in
// ROS 2 layout) and conbe processes (Fast DDS) exchange EmotionState, JointTargets (bounded
// sequences of bounded strings) and sensor_msgs JointState both ways on one domain, with the
// topics, type names and QoS the components use. Both sides talk UDP (Fast DDS's shared memory is
// unknown to Cyclone).
#include "conbe/testing/process.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <nlohmann/json.hpp>

#include <sstream>
#include <thread>
#include <string>
#include <vector>

using namespace std::chrono_literals;
using conbe::testing::bin;
using conbe::testing::Process;
using nlohmann::json;

namespace {

/// The lines of `output` that start with `prefix`.
std::vector<std::string> lines_starting(const std::string& output, const std::string& prefix) {
  std::vector<std::string> lines;
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(prefix, 0) == 0) lines.push_back(line);
  return lines;
}

/// The JSON objects conbe-monitor echo --json printed, one a line.
std::vector<json> json_lines(const std::string& output) {
  std::vector<json> samples;
  for (const auto& line : lines_starting(output, "{")) samples.push_back(json::parse(line));
  return samples;
}

/// The value of field=VALUE in a line of conbe-interop-cyclone (up to the next space).
std::string field(const std::string& line, const std::string& name) {
  const std::string key = " " + name + "=";
  const auto at = line.find(key);
  if (at == std::string::npos) return "<no " + name + ">";
  const auto begin = at + key.size();
  return line.substr(begin, line.find(' ', begin) - begin);
}

// Cyclone DDS (default config) talks on the host's first network interface, not on loopback: this
// test's Fast DDS processes cannot be localhost only (the tests' default), or the two never meet.
[[maybe_unused]] const bool kOnTheNetwork = [] { return setenv("ROS_LOCALHOST_ONLY", "0", 1) == 0; }();

Process cyclone(const std::string& mode, const std::string& type, int count, int timeout_s) {
  return Process({bin("conbe-interop-cyclone"), mode, type, std::to_string(count), std::to_string(timeout_s)});
}

Process monitor_echo(const std::string& topic, int count) {
  return Process({bin("conbe-monitor"), "echo", topic, "--json", "--count", std::to_string(count), "--wait", "20"});
}

}  // namespace

TEST(Interop, CycloneReadsConbeEmotionState) {
  Process talker({bin("conbe-test-talker")});
  Process reader = cyclone("echo", "emotion", 3, 30);
  ASSERT_EQ(reader.wait(40s), 0) << reader.output() << "\n--- talker:\n" << talker.output();
  const std::string out = reader.output();
  EXPECT_NE(out.find("as conbe_msgs::msg::dds_::EmotionState_"), std::string::npos) << out;
  const auto samples = lines_starting(out, "emotion ");
  ASSERT_EQ(samples.size(), 3u) << out;
  long previous_step = -1;
  for (const auto& s : samples) {
    EXPECT_EQ(field(s, "probabilities"), "1,0,0,0,0,0") << s;
    EXPECT_EQ(field(s, "expressed"), "0") << s;
    const long step = std::stol(field(s, "step"));
    EXPECT_GT(step, previous_step) << out;  // in order, none twice
    previous_step = step;
  }
}

TEST(Interop, ConbeReadsCycloneEmotionState) {
  Process writer = cyclone("publish", "emotion", 0, 60);
  ASSERT_TRUE(writer.wait_for_output("cyclone publish emotion", 10s)) << writer.output();
  Process monitor = monitor_echo("emotion", 3);
  ASSERT_EQ(monitor.wait(40s), 0) << monitor.output() << "\n--- cyclone:\n" << writer.output();
  const auto samples = json_lines(monitor.output());
  ASSERT_EQ(samples.size(), 3u) << monitor.output();
  uint64_t previous_step = 0;
  for (const auto& s : samples) {
    EXPECT_EQ(s["probabilities"], json::parse("[0, 0.25, 0.5, 0, 0.25, 0]")) << s;
    EXPECT_EQ(s["expressed"], 2) << s;
    const auto step = s["step"].get<uint64_t>();
    EXPECT_GE(step, 1000u) << s;
    EXPECT_GT(step, previous_step) << monitor.output();
    previous_step = step;
    EXPECT_EQ(s["frame"]["seq"], step) << s;
    EXPECT_EQ(s["frame"]["header"]["frame_id"], "cyclone") << s;
    EXPECT_EQ(s["frame"]["header"]["stamp"]["sec"], step - 900) << s;
    EXPECT_EQ(s["frame"]["header"]["stamp"]["nanosec"], 250000000u) << s;
  }
}

// Transient-local across vendors: a conbe reader that starts after the Cyclone writer's only sample
// still receives it (emotion is latched, Qos::State).
TEST(Interop, ConbeLateReaderGetsCyclonesLatchedEmotionState) {
  Process writer = cyclone("publish", "emotion", 1, 60);
  ASSERT_TRUE(writer.wait_for_output("cyclone publish: 1 samples written", 10s)) << writer.output();
  std::this_thread::sleep_for(1s);
  Process monitor = monitor_echo("emotion", 1);
  ASSERT_EQ(monitor.wait(40s), 0) << monitor.output() << "\n--- cyclone:\n" << writer.output();
  const auto samples = json_lines(monitor.output());
  ASSERT_EQ(samples.size(), 1u) << monitor.output();
  EXPECT_EQ(samples[0]["step"], 1000u) << samples[0];
}

TEST(Interop, CycloneReadsConbeJointTargetsAndJointState) {
  Process talker({bin("conbe-interop-talker")});
  Process targets = cyclone("echo", "joint_targets", 2, 30);
  Process states = cyclone("echo", "joint_states", 2, 30);
  ASSERT_EQ(targets.wait(40s), 0) << targets.output() << "\n--- talker:\n" << talker.output();
  ASSERT_EQ(states.wait(40s), 0) << states.output() << "\n--- talker:\n" << talker.output();
  EXPECT_NE(targets.output().find("as conbe_msgs::msg::dds_::JointTargets_"), std::string::npos) << targets.output();
  EXPECT_NE(states.output().find("as sensor_msgs::msg::dds_::JointState_"), std::string::npos) << states.output();

  const auto t = lines_starting(targets.output(), "joint_targets ");
  ASSERT_EQ(t.size(), 2u) << targets.output();
  for (const auto& s : t) {
    EXPECT_EQ(field(s, "frame_id"), "conbe") << s;
    EXPECT_EQ(field(s, "name"), "shoulder_roll,wrist_pitch_with_a_long_name_32c") << s;  // 32 = the bound
    EXPECT_EQ(field(s, "position_rad"), "-0.75,1") << s;
    EXPECT_EQ(field(s, "velocity_rad_s"), "0.5,3") << s;
    EXPECT_EQ(field(s, "torque_limit_ratio"), "0.125,0.5") << s;
  }
  EXPECT_LT(std::stol(field(t[0], "seq")), std::stol(field(t[1], "seq"))) << targets.output();

  const auto j = lines_starting(states.output(), "joint_states ");
  ASSERT_EQ(j.size(), 2u) << states.output();
  for (const auto& s : j) {
    EXPECT_EQ(field(s, "frame_id"), "conbe_base") << s;
    EXPECT_EQ(field(s, "name"), "neck,a_name_longer_than_every_bound_of_the_conbe_msgs_types") << s;
    EXPECT_EQ(field(s, "position"), "0.25,-2.5") << s;
    EXPECT_EQ(field(s, "velocity"), "1,0") << s;
    EXPECT_EQ(field(s, "effort"), "-0.5,0.75") << s;
    EXPECT_EQ(field(s, "stamp").substr(field(s, "stamp").find('.')), ".500000000") << s;
  }
}

TEST(Interop, ConbeReadsCycloneJointTargetsAndJointState) {
  Process targets_writer = cyclone("publish", "joint_targets", 0, 60);
  Process states_writer = cyclone("publish", "joint_states", 0, 60);
  ASSERT_TRUE(targets_writer.wait_for_output("cyclone publish joint_targets", 10s)) << targets_writer.output();
  ASSERT_TRUE(states_writer.wait_for_output("cyclone publish joint_states", 10s)) << states_writer.output();
  Process targets = monitor_echo("joint_targets/arm", 2);
  Process states = monitor_echo("joint_states", 2);
  ASSERT_EQ(targets.wait(40s), 0) << targets.output() << "\n--- cyclone:\n" << targets_writer.output();
  ASSERT_EQ(states.wait(40s), 0) << states.output() << "\n--- cyclone:\n" << states_writer.output();

  const auto t = json_lines(targets.output());
  ASSERT_EQ(t.size(), 2u) << targets.output();
  for (const auto& s : t) {
    EXPECT_EQ(s["frame"]["header"]["frame_id"], "cyclone") << s;
    EXPECT_EQ(s["name"], json::parse(R"(["shoulder_pitch", "elbow_yaw_with_a_long_name_32chr"])")) << s;
    EXPECT_EQ(s["position_rad"], json::parse("[0.5, -1.25]")) << s;
    EXPECT_EQ(s["velocity_rad_s"], json::parse("[1.5, 2]")) << s;
    EXPECT_EQ(s["torque_limit_ratio"], json::parse("[0.25, 1]")) << s;
  }
  EXPECT_LT(t[0]["frame"]["seq"].get<uint64_t>(), t[1]["frame"]["seq"].get<uint64_t>()) << targets.output();

  const auto j = json_lines(states.output());
  ASSERT_EQ(j.size(), 2u) << states.output();
  for (const auto& s : j) {
    EXPECT_EQ(s["header"]["frame_id"], "cyclone") << s;
    EXPECT_EQ(s["name"], json::parse(R"(["head_pan", "head_tilt", "a_joint_name_longer_than_any_bound_of_conbe_msgs_types"])"))
        << s;
    EXPECT_EQ(s["position"], json::parse("[0.125, -0.5, 3]")) << s;
    EXPECT_EQ(s["velocity"], json::parse("[0, 1, -2]")) << s;
    EXPECT_EQ(s["effort"], json::parse("[0.75, -0.75, 0]")) << s;
    EXPECT_GE(s["header"]["stamp"]["sec"].get<int>(), 200) << s;
  }
}
