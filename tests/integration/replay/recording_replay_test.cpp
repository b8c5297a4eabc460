// conbe-replay playing an MCAP recording (docs/recording.md), against a small recording written here:
// --all at a speed gives every message in order; step mode plays one hand-camera frame (and what
// was recorded before it) per line on stdin; --inputs in lockstep keeps at most `window` frames in
// flight against the terminal topic (the test answers each hand frame with a motivation, as the
// chain would) and ends once the last frame came out; bad input is a clear error.
#include "conbe/mcap/writer.hpp"
#include "conbe/runtime/schema_registry.hpp"
#include "conbe/testing/process.hpp"
#include "conbe/testing/temp_dir.hpp"
#include "test_node.hpp"

#include <FeaturesPubSubTypes.h>
#include <Motivation.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <fstream>
#include <numeric>
#include <thread>

using namespace std::chrono_literals;
using conbe::testing::bin;
using conbe::testing::Process;
using conbe_msgs::msg::Features;

namespace {

constexpr int kFrames = 12;

std::vector<uint8_t> cdr_of(Features& f) {
  conbe_msgs::msg::FeaturesPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&f)());
  EXPECT_TRUE(type.serialize(&f, &payload));
  return {payload.data, payload.data + payload.length};
}

/// features/head and features/hand, kFrames each (head first at each stamp), 10 ms apart in log
/// time, plus an emotion channel that --inputs must not play.
void write_recording(const std::string& path) {
  conbe::mcap::Writer w(path, {});
  const auto* schema = conbe::rt::find_schema("conbe_msgs/msg/Features");
  ASSERT_NE(schema, nullptr);
  const uint16_t s = w.add_schema(schema->ros_name, "ros2msg", schema->text);
  const std::string reliable = "- history: unknown\n  depth: 0\n  reliability: reliable\n  durability: volatile\n";
  const uint16_t head = w.add_channel(s, "/conbe/features/head", "cdr", {{"offered_qos_profiles", reliable}});
  const uint16_t hand = w.add_channel(s, "/conbe/features/hand", "cdr", {{"offered_qos_profiles", reliable}});
  uint64_t log_ns = 1'700'000'000'000'000'000ull;
  for (int k = 0; k < kFrames; ++k)
    for (const auto& [channel, camera] : {std::pair{head, "head"}, std::pair{hand, "hand"}}) {
      Features f;
      f.camera(camera);
      f.frame().header().frame_id(std::string(camera) + "_camera");
      f.frame().header().stamp().sec(100 + k);
      f.frame().seq(static_cast<uint64_t>(k));
      f.frame().source_publish_time_ns(42);
      w.write_message({channel, static_cast<uint32_t>(k), log_ns, log_ns}, cdr_of(f));
      log_ns += 10'000'000;
    }
}

struct RecordingReplay : ::testing::Test {
  conbe::testing::TempDir dir;
  std::string file;
  void SetUp() override {
    setenv("ROS_DOMAIN_ID", std::to_string(conbe::testing::unique_domain_id()).c_str(), 1);
    file = dir.file("run.mcap");
    write_recording(file);
  }
};

std::vector<uint64_t> seqs(const std::vector<Features>& v) {
  std::vector<uint64_t> out;
  for (const auto& f : v) out.push_back(f.frame().seq());
  return out;
}

/// Waits until `t` collected every recorded frame of both cameras, and checks they came in order.
void expect_every_frame_in_order(conbe::testing::TestNode& t, const std::vector<Features>& head, const std::vector<Features>& hand) {
  ASSERT_TRUE(t.wait(5s, [&] { return hand.size() == kFrames && head.size() == kFrames; })) << hand.size() << " " << head.size();
  std::lock_guard lock(t.mutex());
  std::vector<uint64_t> all(kFrames);
  std::iota(all.begin(), all.end(), 0);
  EXPECT_EQ(seqs(hand), all);
  EXPECT_EQ(seqs(head), all);
}

}  // namespace

TEST_F(RecordingReplay, AllPlaysEveryMessageInOrderAsRecorded) {
  conbe::testing::TestNode t("replay_all_listener");
  std::vector<Features> head, hand;
  t.collect("features/head", conbe::rt::Qos::Pipeline, head);
  t.collect("features/hand", conbe::rt::Qos::Pipeline, hand);
  t.start();
  // Played as soon as this listener's readers are there: without graph_topics, --all waits only
  // settle_s, and under load one run in a few lost its first message before discovery had shown them.
  Process replay({bin("conbe-replay"), "--all", file, "mode:=scaled", "speed:=10", "graph_topics:=[features/head, features/hand]"});
  ASSERT_EQ(replay.wait(60s), 0) << replay.output();
  EXPECT_NE(replay.output().find("done: 24 recorded messages published"), std::string::npos) << replay.output();
  EXPECT_NE(replay.output().find("waiting for the pipeline (2 topics)"), std::string::npos) << replay.output();
  expect_every_frame_in_order(t, head, hand);
  std::lock_guard lock(t.mutex());
  ASSERT_GT(hand.size(), 3u);
  EXPECT_EQ(hand[3].frame().source_publish_time_ns(), 42) << "the recorded bytes, not a new publish time";
}

// A recorder subscribes to a topic only once discovery shows it a writer of it, so a replay that
// played at once would play its first frames before the readers of a recorder started first were
// there (RecordReplay lost a late-matched recorder's first 11 frames of each camera that way). The
// recorder announces what it records (NodeOptions::records): replay holds its first frame until
// the recorder's readers of its topics matched. This recorder subscribes only once replay says it
// is waiting for it; then it gets every frame.
TEST_F(RecordingReplay, HoldsItsFirstFrameUntilARecorderOfItsTopicsHasSubscribed) {
  conbe::rt::NodeOptions options;
  options.records = [](const conbe::rt::Parameters&) { return conbe::rt::TopicFilter({"features/*"}); };
  conbe::testing::TestNode recorder("slow_recorder", options);
  Process replay({bin("conbe-replay"), "--all", file, "mode:=scaled", "speed:=10"});
  ASSERT_TRUE(replay.wait_for_output("waiting before the first sample: slow_recorder", 60s)) << replay.output();
  EXPECT_EQ(replay.output().find("playing"), std::string::npos) << replay.output();
  std::vector<Features> head, hand;
  recorder.collect("features/head", conbe::rt::Qos::Pipeline, head);
  recorder.collect("features/hand", conbe::rt::Qos::Pipeline, hand);
  recorder.start();
  ASSERT_EQ(replay.wait(60s), 0) << replay.output();
  EXPECT_NE(replay.output().find("done: 24 recorded messages published"), std::string::npos) << replay.output();
  expect_every_frame_in_order(recorder, head, hand);
}

// A component that discovery shows but that never paired with replay would miss every frame
// (issue 13: Fast DDS left such a pair stalled): replay plays none until it paired, and, restarted
// on failure, leaves to come back as a new participant (pairing_watch.hpp). The peer here is the
// mute participant, which never pairs.
TEST_F(RecordingReplay, PlaysNoFrameIntoAPairThatIsNotThere) {
  Process mute({bin("conbe-test-mute-participant")});
  ASSERT_TRUE(mute.wait_for_output("mute participant up", 20s)) << mute.output();
  conbe::testing::TestNode t("replay_pairing_listener");
  std::vector<Features> hand;
  t.collect("features/hand", conbe::rt::Qos::Pipeline, hand);
  t.start();
  Process replay({bin("conbe-replay"), "--all", file, "mode:=scaled", "speed:=10"},
                 {{"CONBE_RESTARTABLE", "1"}, {"CONBE_PAIRING_TIMEOUT_S", "2"}});
  EXPECT_EQ(replay.wait(60s), 4) << replay.output();
  EXPECT_NE(replay.output().find("participant 'mute'"), std::string::npos) << replay.output();
  EXPECT_EQ(replay.output().find("playing"), std::string::npos) << replay.output();
  std::lock_guard lock(t.mutex());
  EXPECT_TRUE(hand.empty()) << hand.size() << " frames played into the unpaired graph";
}

// Every pair of components on the host, not only replay's own (pairing_gate.hpp): "aloof" has paired
// with replay (its heartbeat is heard) but says it has paired with nobody. No frame is played while
// it says so; once it is gone (as a restarted side of a stalled pair goes), replay plays.
TEST_F(RecordingReplay, PlaysNoFrameWhileAnotherPairOnTheHostHasNotPaired) {
  Process aloof({bin("conbe-test-mute-participant"), "--reports-no-pairs"});
  ASSERT_TRUE(aloof.wait_for_output("aloof participant up", 20s)) << aloof.output();
  conbe::testing::TestNode t("replay_gate_listener");
  std::vector<Features> hand;
  t.collect("features/hand", conbe::rt::Qos::Pipeline, hand);
  t.start();
  // No chain to wait for (terminal_topics empty): only the pairs.
  Process replay({bin("conbe-replay"), "--inputs", file, "mode:=scaled", "speed:=10", "terminal_topics:=[]"});
  ASSERT_TRUE(replay.wait_for_output(
      "waiting before the first frame: aloof (pid " + std::to_string(aloof.pid()) + ") has not paired with", 60s))
      << replay.output();
  {
    std::lock_guard lock(t.mutex());
    EXPECT_TRUE(hand.empty()) << hand.size() << " frames played while a pair was not paired";
  }
  EXPECT_EQ(aloof.stop(), 0) << aloof.output();
  ASSERT_EQ(replay.wait(60s), 0) << replay.output();
  EXPECT_EQ(replay.output().find("playing anyway"), std::string::npos) << replay.output();
  EXPECT_TRUE(t.wait(5s, [&] { return hand.size() == kFrames; })) << hand.size();
}

// The stall detector reads the same heartbeats (pairing_gate.hpp): frames that stop while a pair of
// components on its host has not paired are held, since the pairing watch heals that pair after
// longer than stall_after_s; once no pair is left unpaired, the stall fails the run as before.
TEST_F(RecordingReplay, TheStallDetectorHoldsAStallWhileAPairOnTheHostHasNotPaired) {
  Process aloof({bin("conbe-test-mute-participant"), "--reports-no-pairs"});
  ASSERT_TRUE(aloof.wait_for_output("aloof participant up", 20s)) << aloof.output();
  conbe::testing::TestNode t("stall_hold_camera");
  auto hand = t.node().publisher<Features>("features/hand", conbe::rt::Qos::Pipeline);
  t.start();
  Process detector({bin("conbe-stall-detector"), "stall_after_s:=1", "live_topics:=[]"});
  // Hand frames enter at 30 fps; none ever reaches behavior.
  std::atomic<bool> done{false};
  std::thread camera([&] {
    for (uint32_t k = 0; !done; ++k) {
      Features f;
      f.camera("hand");
      f.frame().header().frame_id("hand_camera");
      f.frame().header().stamp().sec(100 + static_cast<int32_t>(k / 30));
      f.frame().header().stamp().nanosec((k % 30) * 33'333'333u);
      f.frame().seq(k);
      hand.publish(f);
      std::this_thread::sleep_for(33ms);
    }
  });
  EXPECT_TRUE(detector.wait_for_output("held while aloof (pid " + std::to_string(aloof.pid()) + ") has not paired with", 60s))
      << detector.output();
  std::this_thread::sleep_for(2s);
  EXPECT_TRUE(detector.running()) << detector.output();
  EXPECT_EQ(aloof.stop(), 0) << aloof.output();
  EXPECT_EQ(detector.wait(60s), 1) << detector.output();
  EXPECT_NE(detector.output().find("stall: no new hand_camera frame reached behavior"), std::string::npos) << detector.output();
  done = true;
  camera.join();
}

TEST_F(RecordingReplay, StepPlaysOneHandFramePerLineThenEndsWithStdin) {
  conbe::testing::TestNode t("replay_step_listener");
  std::vector<Features> head, hand;
  t.collect("features/head", conbe::rt::Qos::Pipeline, head);
  t.collect("features/hand", conbe::rt::Qos::Pipeline, hand);
  t.start();
  // Three steps; stdin stays open until the test has seen them (then the replay's own count says
  // that nothing more was published), then it closes.
  const std::string stop = dir.file("stop");
  Process replay({"/bin/sh", "-c", "{ printf '\\n\\n\\n'; while [ ! -e " + stop + " ]; do sleep 0.05; done; } | " +
                                       bin("conbe-replay") + " --all " + file + " mode:=step"});
  EXPECT_TRUE(t.wait(60s, [&] { return hand.size() >= 3 && head.size() >= 4; })) << replay.output();
  std::ofstream(stop).put('\n');
  ASSERT_EQ(replay.wait(60s), 0) << replay.output();
  EXPECT_NE(replay.output().find("stdin closed: done stepping (7 published)"), std::string::npos) << replay.output();
  std::lock_guard lock(t.mutex());
  EXPECT_EQ(seqs(hand), (std::vector<uint64_t>{0, 1, 2}));
  EXPECT_EQ(seqs(head), (std::vector<uint64_t>{0, 1, 2, 3})) << "what was recorded before the 4th hand frame";
}

TEST_F(RecordingReplay, InputsInLockstepWaitForEachFrameToComeOutOfTheChain) {
  conbe::testing::TestNode t("replay_chain");
  auto motivation = t.node().publisher<conbe_msgs::msg::Motivation>("motivation", conbe::rt::Qos::Pipeline);
  std::vector<Features> hand;
  uint64_t most_in_flight = 0;
  size_t answered = 0;
  // The chain: every hand frame comes out as a motivation (with its FrameRef), after a while.
  t.node().subscribe<Features>("features/hand", conbe::rt::Qos::Pipeline, [&](const Features& f) {
    std::lock_guard lock(t.mutex());
    hand.push_back(f);
  });
  t.node().every(20ms, [&] {
    std::optional<Features> next;
    {
      std::lock_guard lock(t.mutex());
      most_in_flight = std::max<uint64_t>(most_in_flight, hand.size() - answered);
      if (answered < hand.size()) next = hand[answered++];
    }
    if (next) {
      conbe_msgs::msg::Motivation m;
      m.frame(next->frame());
      motivation.publish(m);
    }
  });
  t.start();
  Process replay({bin("conbe-replay"), "--inputs", file, "mode:=lockstep", "window:=2", "wait_timeout_s:=30"});
  ASSERT_EQ(replay.wait(60s), 0) << replay.output();
  EXPECT_NE(replay.output().find("done: 24 recorded messages published"), std::string::npos) << replay.output();
  std::lock_guard lock(t.mutex());
  EXPECT_EQ(hand.size(), static_cast<size_t>(kFrames));
  EXPECT_LE(most_in_flight, 2u) << "never more than the window in flight";
  EXPECT_GE(most_in_flight, 1u);
}

TEST_F(RecordingReplay, BadInputIsAClearError) {
  Process missing({bin("conbe-replay"), "--inputs", dir.file("missing.mcap")});
  EXPECT_NE(missing.wait(30s), 0);
  EXPECT_NE(missing.output().find("missing.mcap"), std::string::npos) << missing.output();
  Process lockstep_all({bin("conbe-replay"), "--all", file, "mode:=lockstep"});
  EXPECT_EQ(lockstep_all.wait(30s), 2) << lockstep_all.output();
  EXPECT_NE(lockstep_all.output().find("--all plays every topic"), std::string::npos) << lockstep_all.output();
  Process no_inputs({bin("conbe-replay"), "--inputs", file, "--topics", "/nothing/*"});
  EXPECT_EQ(no_inputs.wait(30s), 2) << no_inputs.output();
  EXPECT_NE(no_inputs.output().find("no recorded topic matches /nothing/*"), std::string::npos) << no_inputs.output();
}
