// The whole robot (bringup/sim.yaml on condition 1) recorded by conbe-record, as a user would:
//   every channel's count is what was published: the replay's frames (its "done: N frames published"),
//   one dopamine and one motivation per hand-camera frame; each stamped message's publish time is its
//   frame stamp; the metadata holds the launch file, the components' parameters, host and version;
//   a second recorder, SIGKILLed while the robot runs, is rewritten by `conbe-record --recover` into a
//   complete file whose messages on each topic are a contiguous run of the first recorder's.
// Then `conbe-replay --all` plays that recording back (1x) to a third recorder: every message of every
// reliable volatile topic comes back byte for byte, in order (but for what the recorder counted as
// skipped: keep-last /diagnostics under load); on latched (transient-local, keep-last 1)
// and best-effort topics what comes back is an ordered subset (their QoS may replace or lose samples).
// Last, the robot recomputes the run: sim.yaml with `replay.recording:=` (the recorded camera inputs,
// features/*, in lockstep) and `record:=true`: every emotion, behavior and joint target equals the
// recorded one bit for bit (the chain computes from its inputs' stamps only, and motion applies its
// inputs in one order whatever their arrival, input_order.hpp). Joint targets are compared without
// motion's resends (a wall-clock timer repeats the last target, whose count depends on the run's
// length): the messages whose position or speed differ from the one before, FrameRef included.
// The recordings stay in build/recordings for tests/js (Foxglove's reader). Nothing depends on timing.
#include "conbe/mcap/reader.hpp"
#include "conbe/record/frame_stamp.hpp"
#include "conbe/testing/proc_stats.hpp"
#include "conbe/testing/process.hpp"
#include "conbe/testing/temp_dir.hpp"

#include <JointTargetsPubSubTypes.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <fstream>
#include <iostream>
#include <sstream>
#include <filesystem>
#include <map>
#include <regex>
#include <thread>

namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

const std::string kSource = CONBE_SOURCE_DIR;
const std::string kBuild = CONBE_BUILD_DIR;

struct Recorded {
  conbe::mcap::ScanResult scan;
  std::map<std::string, std::vector<std::vector<uint8_t>>> data;  // topic -> messages in file order
  std::map<std::string, std::vector<conbe::mcap::MessageHeader>> headers;
};

Recorded read_all(const std::string& file) {
  Recorded r;
  const auto reader = conbe::mcap::Reader::open(file);
  r.scan = reader.scan([&](const conbe::mcap::MessageView& m) {
    r.data[m.channel.topic].emplace_back(m.data.begin(), m.data.end());
    r.headers[m.channel.topic].push_back(m.header);
  });
  return r;
}

/// A process's last "samples:" line (what each reader received, lost and skipped), for a failure's
/// message: `who` is its log prefix ("[record]"), "" for a process's own log.
std::string samples_line(const std::string& log, const std::string& who = "") {
  const auto at = log.rfind(who + " INFO  samples:");
  if (at == std::string::npos) return "(no samples line of " + who + ")";
  return log.substr(at, log.find('\n', at) - at);
}

uint64_t count(const Recorded& r, const std::string& topic) {
  const auto it = r.data.find(topic);
  return it == r.data.end() ? 0 : it->second.size();
}

}  // namespace

TEST(RecordReplay, Condition1RecordedWholeAndAKilledRecorderRecovered) {
  const fs::path out = fs::path(kBuild) / "recordings";
  fs::create_directories(out);
  const std::string full = (out / "condition1.mcap").string(), killed = (out / "condition1_killed.mcap").string(),
                    recovered = (out / "condition1_recovered.mcap").string();
  for (const auto& f : {full, killed, recovered}) fs::remove(f);

  conbe::testing::Process recorder({conbe::testing::bin("conbe-record"), "-o", full, "launch_file:=" + kSource + "/bringup/sim.yaml",
                                    "progress_period_s:=2"});
  conbe::testing::Process victim({conbe::testing::bin("conbe-record"), "-o", killed, "chunk_interval_s:=0.2", "--topics",
                                  "features/*", "dopamine", "emotion"});
  ASSERT_TRUE(recorder.wait_for_output("recording to", 60s)) << recorder.output();
  ASSERT_TRUE(victim.wait_for_output("recording to", 60s)) << victim.output();

  const conbe::testing::TempDir dir;
  conbe::testing::Process launch({conbe::testing::bin("conbe-launch"), kSource + "/bringup/sim.yaml", "--run-dir",
                                  dir.file("run"), "dataset:=" + kBuild + "/datasets/condition1", "bridge.bind_port:=0",
                                  // No input given up by motion on a loaded machine: the recompute test needs
                                  // every one (sim.yaml ends the run once the last frame reached behavior).
                                  "motion.input_wait_s:=5"});
  // The victim dies as a SIGKILL leaves it: mid-run, once some chunks are on disk.
  const auto deadline = std::chrono::steady_clock::now() + 300s;
  while (launch.running() && std::chrono::steady_clock::now() < deadline) {
    if (victim.running() && fs::exists(killed) && fs::file_size(killed) > 40'000) victim.signal(SIGKILL);
    std::this_thread::sleep_for(50ms);
  }
  if (victim.running()) victim.signal(SIGKILL);
  ASSERT_FALSE(launch.running()) << "the robot did not finish the dataset";
  ASSERT_EQ(launch.wait(10s), 0) << launch.output();
  std::this_thread::sleep_for(1s);  // the last samples on the wire reach the recorder
  std::cout << "recorder CPU: " << conbe::testing::cpu_seconds(recorder.pid()) << " s (user + system) over the run\n";  // reported, not asserted
  ASSERT_EQ(recorder.stop(), 0) << recorder.output();
  EXPECT_EQ(victim.wait(10s), 128 + SIGKILL);

  // What the replay says it published.
  std::smatch done;
  const std::string log = launch.output();
  ASSERT_TRUE(std::regex_search(log, done, std::regex("done: ([0-9]+) frames published"))) << log;
  const uint64_t frames = std::stoull(done[1]);

  const Recorded r = read_all(full);
  ASSERT_TRUE(r.scan.complete);
  EXPECT_EQ(r.scan.header.profile, "ros2");
  EXPECT_NE(recorder.output().find(" 0 dropped"), std::string::npos) << recorder.output();
  // The progress line, in the log without a terminal: messages, MB, drops, while it runs and at the end.
  const std::regex progress("recording " + full + ": [0-9]+ messages, [0-9.]+ MB \\(file [0-9.]+ MB\\), [0-9]+ topics, [0-9]+ dropped");
  const std::string rec_log = recorder.output();
  EXPECT_GE(std::distance(std::sregex_iterator(rec_log.begin(), rec_log.end(), progress), std::sregex_iterator()), 3) << rec_log;
  const uint64_t hand = count(r, "/conbe/features/hand");
  EXPECT_EQ(count(r, "/conbe/features/head") + hand, frames) << samples_line(rec_log);
  EXPECT_EQ(count(r, "/conbe/dopamine"), hand) << samples_line(rec_log);
  EXPECT_EQ(count(r, "/conbe/motivation"), hand) << samples_line(rec_log);
  for (const char* t : {"/conbe/emotion", "/conbe/behavior", "/conbe/joint_targets/arm", "/conbe/joint_targets/head",
                        "/conbe/factors", "/diagnostics"})
    EXPECT_GT(count(r, t), 0u) << t;
  // The summary agrees with the messages.
  const auto summary = conbe::mcap::Reader::open(full).read_summary();
  ASSERT_TRUE(summary);
  EXPECT_EQ(summary->statistics->message_count, r.scan.counted.message_count);
  EXPECT_EQ(summary->statistics->channel_message_counts, r.scan.counted.channel_message_counts);
  for (const auto& [id, ch] : summary->channels) {
    EXPECT_EQ(ch.message_encoding, "cdr");
    EXPECT_EQ(summary->schemas.at(ch.schema_id).encoding, "ros2msg");
    EXPECT_NE(ch.metadata.at("offered_qos_profiles").find("reliability:"), std::string::npos);
  }
  // Publish time: the frame stamp (dataset time), log time: when it came in (wall clock).
  const auto& d = r.headers.at("/conbe/dopamine");
  for (size_t i = 0; i < d.size(); ++i) {
    EXPECT_EQ(d[i].publish_time_ns, conbe::record::leading_stamp_ns(r.data.at("/conbe/dopamine")[i]).value()) << i;
    EXPECT_NE(d[i].publish_time_ns, d[i].log_time_ns) << i;
    if (i > 0) {
      EXPECT_GE(d[i].log_time_ns, d[i - 1].log_time_ns) << i;
    }
  }
  // Metadata: what ran, where, which build.
  std::map<std::string, conbe::mcap::Metadata> md;
  for (const auto& m : r.scan.metadata) md[m.name] = m;
  ASSERT_EQ(md.count("conbe") + md.count("launch") + md.count("parameters"), 3u);
  EXPECT_FALSE(md["conbe"].metadata.at("host").empty());
  EXPECT_NE(md["conbe"].metadata.at("version").find("commit"), std::string::npos);
  EXPECT_NE(md["launch"].metadata.at("text").find("conbe-replay"), std::string::npos);
  EXPECT_NE(md["parameters"].metadata.at("motion").find("config/motion.yaml"), std::string::npos);

  // The SIGKILLed recording: no summary, not even a footer; --recover makes it whole.
  EXPECT_THROW((void)conbe::mcap::Reader::open(killed).read_summary(), conbe::mcap::McapError);
  conbe::testing::Process recover({conbe::testing::bin("conbe-record"), "--recover", killed, "-o", recovered});
  ASSERT_EQ(recover.wait(60s), 0) << recover.output();
  EXPECT_NE(recover.output().find("recovered "), std::string::npos) << recover.output();
  const Recorded k = read_all(recovered);
  ASSERT_TRUE(k.scan.complete);
  ASSERT_GT(k.scan.counted.message_count, 0u);
  ASSERT_TRUE(conbe::mcap::Reader::open(recovered).read_summary());
  for (const auto& [topic, messages] : k.data) {
    // A contiguous run of what the full recorder got on that topic (both subscribed before the first frame).
    const auto& all = r.data.at(topic);
    const auto start = std::find(all.begin(), all.end(), messages.front());
    ASSERT_NE(start, all.end()) << topic;
    ASSERT_LE(static_cast<size_t>(all.end() - start), all.size());
    ASSERT_LE(messages.size(), static_cast<size_t>(all.end() - start)) << topic;
    for (size_t i = 0; i < messages.size(); ++i) ASSERT_EQ(messages[i], *(start + static_cast<long>(i))) << topic << " " << i;
  }
  EXPECT_LT(k.scan.counted.message_count, r.scan.counted.message_count);
}

namespace {

/// The samples a process's reader of `topic` never took, from its last log line ("received
/// rt/diagnostics=N lost=L skipped=S"): gaps in its writers' sequence numbers.
uint64_t skipped_by(const std::string& log, const std::string& topic) {
  const std::regex counts("received rt" + topic + R"(=\d+ lost=\d+ skipped=(\d+))");
  std::smatch m;
  return std::regex_search(log, m, counts) ? std::stoull(m[1].str()) : 0;
}

}  // namespace

TEST(RecordReplay, PlayingTheRecordingBackGivesItsMessagesAgain) {
  const fs::path out = fs::path(kBuild) / "recordings";
  const std::string full = (out / "condition1.mcap").string(), replayed = (out / "condition1_played.mcap").string();
  ASSERT_TRUE(fs::exists(full)) << "the test above writes it";
  fs::remove(replayed);
  conbe::testing::Process recorder({conbe::testing::bin("conbe-record"), "-o", replayed});
  ASSERT_TRUE(recorder.wait_for_output("recording to", 60s)) << recorder.output();
  // The recorder subscribes to the player's ~20 topics only once discovery shows it their writers:
  // the player holds its first message until the recorder's readers of them all matched (the
  // recorder announces what it records; settle_s alone, 1 s, lost the first ~20 messages of each
  // topic at load average 6 on 2 cores before it did).
  // At 1x: faster, a recorder descheduled on a loaded machine falls 32 samples behind a burst and
  // loses some (Pipeline QoS, as live); x4 lost 87 of 600 features/head under a load average of 18.
  conbe::testing::Process play({conbe::testing::bin("conbe-replay"), "--all", full});
  ASSERT_EQ(play.wait(300s), 0) << play.output();
  EXPECT_NE(play.output().find("recorded messages published"), std::string::npos) << play.output();
  std::this_thread::sleep_for(1s);  // the last samples on the wire reach the recorder
  ASSERT_EQ(recorder.stop(), 0) << recorder.output();

  const Recorded original = read_all(full), again = read_all(replayed);
  const auto summary = conbe::mcap::Reader::open(full).read_summary();
  size_t exact = 0;
  for (const auto& [id, ch] : summary->channels) {
    if (!original.data.count(ch.topic)) continue;  // a channel the recording has no message of
    const auto& before = original.data.at(ch.topic);
    const auto it = again.data.find(ch.topic);
    ASSERT_NE(it, again.data.end()) << ch.topic << " was not played";
    auto after = it->second;
    if (ch.topic == "/conbe/parameters") {
      // Every process publishes its own parameters there, the player and this second recorder too:
      // theirs are not the recording's.
      std::erase_if(after, [&](const auto& m) { return std::find(before.begin(), before.end(), m) == before.end(); });
    }
    const std::string& qos = ch.metadata.at("offered_qos_profiles");
    auto expect_ordered_subset = [&] {
      size_t j = 0;
      for (size_t i = 0; i < before.size() && j < after.size(); ++i)
        if (before[i] == after[j]) ++j;
      EXPECT_EQ(j, after.size()) << ch.topic << ": a played message is not in the recording, or out of order";
      EXPECT_GT(after.size(), 0u) << ch.topic;
    };
    if (qos.find("reliability: reliable") != std::string::npos && qos.find("durability: volatile") != std::string::npos) {
      // Keep-last 10 (/diagnostics) replaces a sample a recorder descheduled under load has not taken
      // yet: allowed only as the recorder counted it (a gap in the player's sequence numbers).
      if (const uint64_t skipped = skipped_by(recorder.output(), ch.topic); skipped > 0) {
        expect_ordered_subset();
        EXPECT_EQ(after.size() + skipped, before.size()) << ch.topic << ": lost more than the recorder counted";
      } else {
        const auto differ = std::mismatch(after.begin(), after.end(), before.begin(), before.end());
        EXPECT_TRUE(after == before) << ch.topic << ": " << after.size() << " of " << before.size()
                                     << " messages, the first difference at message " << (differ.first - after.begin())
                                     << "; " << samples_line(recorder.output());
      }
      ++exact;
    } else {
      expect_ordered_subset();
    }
  }
  EXPECT_GE(exact, 6u);  // features, dopamine, motivation, factors, ... are reliable and volatile
}

namespace {

conbe_msgs::msg::JointTargets joint_targets(const std::vector<uint8_t>& cdr) {
  conbe_msgs::msg::JointTargetsPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(cdr.size()));
  std::copy(cdr.begin(), cdr.end(), payload.data);
  payload.length = static_cast<uint32_t>(cdr.size());
  conbe_msgs::msg::JointTargets t;
  EXPECT_TRUE(type.deserialize(&payload, &t));
  return t;
}

/// What motion computed: its messages without the resends (a resend repeats the position and speed
/// of the message before it; a change never does).
std::vector<std::vector<uint8_t>> without_resends(const std::vector<std::vector<uint8_t>>& messages) {
  std::vector<std::vector<uint8_t>> out;
  std::optional<conbe_msgs::msg::JointTargets> last;
  for (const auto& m : messages) {
    const auto t = joint_targets(m);
    if (!last || t.position_rad() != last->position_rad() || t.velocity_rad_s() != last->velocity_rad_s()) out.push_back(m);
    last = t;
  }
  return out;
}

}  // namespace

TEST(RecordReplay, TheRobotRecomputesTheRecordedEmotionsBehaviorsAndJointTargetsBitForBit) {
  const fs::path out = fs::path(kBuild) / "recordings";
  const std::string full = (out / "condition1.mcap").string(), recomputed = (out / "condition1_recomputed.mcap").string();
  ASSERT_TRUE(fs::exists(full)) << "the first test writes it";
  fs::remove(recomputed);
  const conbe::testing::TempDir dir;
  // The recorder by the launch file's own switch; the replay plays the recorded inputs in lockstep.
  conbe::testing::Process launch({conbe::testing::bin("conbe-launch"), kSource + "/bringup/sim.yaml", "--run-dir",
                                  dir.file("run"), "bridge.bind_port:=0", "record:=true", "record.output:=" + recomputed,
                                  "record.topics:=[emotion, behavior, joint_targets/*, features/*]",
                                  "replay.recording:=" + full, "replay.mode:=lockstep",
                                  "motion.input_wait_s:=5"});
  ASSERT_EQ(launch.wait(300s), 0) << launch.output();
  EXPECT_NE(launch.output().find("recorded messages published"), std::string::npos) << launch.output();

  const Recorded original = read_all(full), again = read_all(recomputed);
  ASSERT_TRUE(again.scan.complete) << "the launch's recorder wrote its summary when it stopped";
  const std::string recorder_counts = samples_line(launch.output(), "[record]");
  for (const char* topic : {"/conbe/features/hand", "/conbe/features/head", "/conbe/emotion", "/conbe/behavior"}) {
    ASSERT_EQ(again.data.count(topic), 1u) << topic;
    EXPECT_EQ(again.data.at(topic).size(), original.data.at(topic).size()) << topic << "; " << recorder_counts;
    EXPECT_TRUE(again.data.at(topic) == original.data.at(topic)) << topic << " differs from the recording";
  }
  for (const char* topic : {"/conbe/joint_targets/arm", "/conbe/joint_targets/head"}) {
    ASSERT_EQ(again.data.count(topic), 1u) << topic;
    const auto a = without_resends(original.data.at(topic)), b = without_resends(again.data.at(topic));
    size_t same = 0;
    for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) same += a[i] == b[i];
    std::cout << topic << ": " << b.size() << " recomputed, " << a.size() << " recorded (" << original.data.at(topic).size()
              << " with resends), " << same << " equal at the same index\n";
    EXPECT_GT(a.size(), 10u) << topic;
    // Both: before motion closed the lockstep window (motion/applied), the recompute ran ahead of
    // motion, whose readers lost 57-110 samples of each input, and the head's targets got a tail
    // (149 and 174 against 123 recorded) and the arm's differed.
    EXPECT_EQ(b.size(), a.size()) << topic << "; " << recorder_counts;
    EXPECT_TRUE(a == b) << topic << ": " << same << " of " << a.size() << " equal; " << recorder_counts;
  }
}
