// The whole robot (bringup/sim.yaml) under faults (issue 13). What is asserted comes from the
// simulator's register dump and from the processes themselves, never from timing:
//   - SIGKILL of conbe-launch: every child gets SIGTERM (PR_SET_PDEATHSIG) and shuts down in its own
//     order; hw_dynamixel turns every servo's torque off although its log is a pipe nobody reads any
//     more (SIGPIPE would kill it), and the simulator answers until the bus is quiet.
//   - SIGKILL of motion (everything on the bus comes from it) while the dataset plays: sim.yaml's
//     restart policy brings it back and goals derived from frames newer than any before the kill
//     reach the bus again (hw_dynamixel's latency log: one row per frame written to the servos).
//     (Not for the components upstream: the head camera's path to motion goes on without them, so
//     the bus alone cannot tell that they rejoined.)
#include "conbe/testing/process.hpp"
#include "conbe/testing/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <regex>
#include <string>
#include <thread>

namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

const std::string kSource = CONBE_SOURCE_DIR;
const std::string kBuild = CONBE_BUILD_DIR;

/// joint -> torque_enable register, from the simulator's dump; nullopt while it is missing.
std::optional<std::map<std::string, int>> torque_by_joint(const fs::path& dump) {
  std::ifstream in(dump);
  if (!in) return std::nullopt;
  try {
    const auto j = nlohmann::json::parse(in);
    std::map<std::string, int> out;
    for (const auto& servo : j.at("servos")) out[servo.at("joint").get<std::string>()] = servo.at("torque_enable").get<int>();
    return out;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

bool all_torque(const std::map<std::string, int>& t, int value) {
  if (t.empty()) return false;
  for (const auto& [joint, v] : t)
    if (v != value) return false;
  return true;
}

std::string describe(const std::map<std::string, int>& t) {
  std::string s;
  for (const auto& [joint, v] : t) s += " " + joint + "=" + std::to_string(v);
  return s;
}

bool alive(pid_t pid) { return ::kill(pid, 0) == 0; }

/// The largest frame_seq in hw_dynamixel's latency log (frame_seq,source_publish_time_ns,write_time_ns).
std::optional<uint64_t> newest_frame_on_bus(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::optional<uint64_t> newest;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    const auto comma = line.find(',');
    if (comma == std::string::npos || line.find(',', comma + 1) == std::string::npos) continue;  // being written
    try {
      const uint64_t seq = std::stoull(line.substr(0, comma));
      newest = newest ? std::max(*newest, seq) : seq;
    } catch (const std::exception&) {
    }
  }
  return newest;
}

/// A topic as conbe-stall-detector's last progress line saw it: samples, newest frame seq, its stamp.
struct TopicSeen {
  uint64_t count = 0;
  std::optional<uint64_t> seq;
  int64_t stamp_ns = 0;
};

/// topic -> what the stall detector's last "progress topic=count:seq:stamp_ns ..." line says.
std::map<std::string, TopicSeen> last_progress(const std::string& output) {
  std::map<std::string, TopicSeen> out;
  const auto at = output.rfind("progress features/");
  if (at == std::string::npos) return out;
  const std::string line = output.substr(at, output.find('\n', at) - at);
  static const std::regex item(R"((\S+)=(\d+):(\d+|-):(-?\d+))");
  for (auto it = std::sregex_iterator(line.begin(), line.end(), item); it != std::sregex_iterator(); ++it) {
    TopicSeen t;
    t.count = std::stoull((*it)[2].str());
    if ((*it)[3].str() != "-") t.seq = std::stoull((*it)[3].str());
    t.stamp_ns = std::stoll((*it)[4].str());
    out[(*it)[1].str()] = t;
  }
  return out;
}

/// The whole robot in real time on a looped dataset, with the stall detector reporting the progress
/// of every stage (read all the time: each restarted component's topic is its evidence of rejoining).
conbe::testing::Process launch_robot(const fs::path& run_dir, const fs::path& latency_csv) {
  return conbe::testing::Process(
      {conbe::testing::bin("conbe-launch"), kSource + "/bringup/sim.yaml", "--run-dir", run_dir.string(),
       "dataset:=" + kBuild + "/datasets/condition1", "replay.loop:=true", "bridge.bind_port:=0",
       "hw_dynamixel.latency_log:=" + latency_csv.string(),
       "stall_detector.report_period_s:=0.25", "stall_detector.watch_stages_always:=true",
       "stall_detector.live_topics:=[joint_targets/arm, joint_targets/head, eyes/image]"});
}

/// What shows that a restarted component is back in the graph: the topic it publishes carries a
/// frame that entered the chain after its kill (it hears its inputs again, and its readers hear it).
/// eyes: its image carries the stamp of the newest input it heard. hw_dynamixel: the bus only
/// (its latency log, one row per frame written to the servos). And for every one, the robot
/// resumes: frames newer than any before the kill reach the bus.
struct RejoinEvidence {
  std::string component;
  std::string topic;     // "" for hw_dynamixel (the bus only)
  bool by_stamp = false; // eyes/image carries no frame seq
};

/// Whether `now` carries a frame that entered the chain (features/*) after `at_kill` was reported,
/// with half a second of frames for the report's own lag (0.25 s).
bool newer_than_any_frame_before(const TopicSeen& now, const std::map<std::string, TopicSeen>& at_kill,
                                 const RejoinEvidence& e) {
  uint64_t entry_seq = 0;
  int64_t entry_stamp_ns = 0;
  for (const char* entry : {"features/head", "features/hand"})
    if (const auto it = at_kill.find(entry); it != at_kill.end() && it->second.seq) {
      entry_seq = std::max(entry_seq, *it->second.seq);
      entry_stamp_ns = std::max(entry_stamp_ns, it->second.stamp_ns);
    }
  if (e.by_stamp) return now.stamp_ns > entry_stamp_ns + 500'000'000;
  return now.seq && *now.seq > entry_seq + 15;
}

/// SIGKILLs `e.component` of a running robot; asserts it is restarted, rejoins, and the bus gets
/// frames newer than any before the kill. Prints the times (not asserted: no timing in tests).
void kill_and_expect_rejoin(conbe::testing::Process& launch, const fs::path& csv, const RejoinEvidence& e, int nth) {
  SCOPED_TRACE(e.component);
  const std::string component = e.component;
  const auto pids = conbe::testing::started_pids(launch.output());
  ASSERT_TRUE(pids.count(component)) << launch.output();
  const size_t output_at_kill = launch.output().size();
  const auto killed_at = std::chrono::steady_clock::now();
  const auto topic_at_kill = last_progress(launch.output());
  const std::optional<uint64_t> bus_at_kill = newest_frame_on_bus(csv);
  ASSERT_TRUE(bus_at_kill) << "no frame on the bus before the kill";
  ASSERT_EQ(::kill(pids.at(component), SIGKILL), 0);
  ASSERT_TRUE(launch.wait_for_output(component + " was killed by signal Killed: restart " + std::to_string(nth) + " of", 30s))
      << launch.output();
  bool restarted = false, rejoined = e.topic.empty(), on_bus = false;
  // first_on_bus_at: the first frame newer than any before the kill written to the servos (printed
  // only: a restarted replay's frames continue the stream's seqs, so the "30 frames newer" evidence
  // of on_bus adds a second of playing to its time).
  std::optional<std::chrono::steady_clock::time_point> restarted_at, rejoined_at, on_bus_at, first_on_bus_at;
  for (auto deadline = std::chrono::steady_clock::now() + 90s;
       std::chrono::steady_clock::now() < deadline && !(restarted && rejoined && on_bus);) {
    const std::string out = launch.output();
    const auto now = std::chrono::steady_clock::now();
    if (!restarted && out.find("started " + component + " (pid", output_at_kill) != std::string::npos) {
      restarted = true;
      restarted_at = now;
    }
    if (restarted && !rejoined) {
      const auto seen = last_progress(out.substr(output_at_kill));
      if (seen.count(e.topic) && newer_than_any_frame_before(seen.at(e.topic), topic_at_kill, e)) {
        rejoined = true;
        rejoined_at = now;
      }
    }
    // hw_dynamixel's restart starts a new latency log; the others append to it.
    const auto bus = newest_frame_on_bus(csv);
    if (restarted && !first_on_bus_at && bus && *bus > *bus_at_kill) first_on_bus_at = now;
    if (restarted && !on_bus && bus && *bus > *bus_at_kill + 30) {
      on_bus = true;
      on_bus_at = now;
    }
    if (!(restarted && rejoined && on_bus)) std::this_thread::sleep_for(50ms);
  }
  auto since_kill_s = [&](const auto& t) { return t ? std::chrono::duration<double>(*t - killed_at).count() : -1.0; };
  std::cout << component << ": SIGKILL -> restarted " << since_kill_s(restarted_at) << " s, -> newer frames on "
            << (e.topic.empty() ? "the bus" : e.topic) << " " << since_kill_s(e.topic.empty() ? on_bus_at : rejoined_at)
            << " s, -> newer frames on the bus " << since_kill_s(on_bus_at) << " s (the first "
            << since_kill_s(first_on_bus_at) << " s)" << std::endl;
  EXPECT_TRUE(restarted) << launch.output();
  EXPECT_TRUE(rejoined) << e.topic << " got no newer frame after the restart\n" << launch.output().substr(output_at_kill);
  EXPECT_TRUE(on_bus) << "newest frame on the bus before the kill " << *bus_at_kill << ", now "
                      << newest_frame_on_bus(csv).value_or(0) << "\n" << launch.output().substr(output_at_kill);
  EXPECT_TRUE(launch.running()) << launch.output();
}

void run_robot_until_frames_reach_the_bus(conbe::testing::Process& launch, const fs::path& csv) {
  ASSERT_TRUE(launch.wait_for_output("in realtime", 180s)) << launch.output();
  std::optional<uint64_t> first;
  for (auto deadline = std::chrono::steady_clock::now() + 60s; std::chrono::steady_clock::now() < deadline && !first;)
    if (!(first = newest_frame_on_bus(csv))) std::this_thread::sleep_for(100ms);
  ASSERT_TRUE(first) << "no frame reached the bus\n" << launch.output();
}

}  // namespace

// Issue 13, item 4: restart semantics for every component of sim.yaml (its restart policies). Each
// one in turn is SIGKILLed while the dataset plays (looped, in real time): the launcher restarts it,
// it rejoins the graph (its topic carries newer frames than before the kill), and the robot resumes
// (frames newer than any before the kill reach the bus). The replay comes last: its restart continues
// the stream's time (replay's state_file), without which motion would ignore its frames and
// hw_dynamixel refuse them as stale. (dxl_sim is the simulated hardware, not a component; the stall
// detector is never restarted by design.)
TEST(RobotFaults, EveryComponentSigkilledWhileTheDatasetPlaysIsRestartedRejoinsAndTheRobotResumes) {
  const conbe::testing::TempDir dir;
  const fs::path csv = dir.file("latency.csv");
  conbe::testing::Process launch = launch_robot(dir.file("run"), csv);
  ASSERT_NO_FATAL_FAILURE(run_robot_until_frames_reach_the_bus(launch, csv));
  const std::vector<RejoinEvidence> order = {
      {"motion", "joint_targets/head"}, {"dopamine", "dopamine"}, {"motivation", "motivation"},
      {"cognition", "factors"},          {"emotion", "emotion"},   {"behavior", "behavior"},
      {"eyes", "eyes/image", true},      {"hw_dynamixel", ""},     {"replay", "features/hand"}};
  for (const auto& e : order) {
    kill_and_expect_rejoin(launch, csv, e, 1);
    if (::testing::Test::HasFatalFailure()) break;
  }
  // Nothing was stuck meanwhile (the stall detector would have failed the launch).
  EXPECT_EQ(launch.output().find("stall:"), std::string::npos) << launch.output();
  EXPECT_NE(launch.output().find("replay | ") , std::string::npos);
  EXPECT_NE(launch.output().find("continuing the stream of"), std::string::npos) << launch.output();
  launch.stop(60s);
}

// The same for motion twice in a row (a second restart waits twice as long: backoff doubles). Its
// second restart once never rejoined in a full run (ctest -j2): /dev/shm is the machine's, and a
// launcher of a test running in parallel removed the dead motion's port, which its live peers still
// wrote into, before the restart took that port number again (the launcher's cleanup now keeps a
// port a live process maps, and ZombiePortGuard keeps new participants off such numbers;
// Launch.AComponentKilledInTheMiddleOfACallbackHearsItsPeersAgainWhenAnotherLauncherCleanedSharedMemory).
TEST(RobotFaults, ASigkilledMotionIsRestartedTwiceAndTheRobotResumes) {
  const conbe::testing::TempDir dir;
  const fs::path csv = dir.file("latency.csv");
  conbe::testing::Process launch = launch_robot(dir.file("run"), csv);
  ASSERT_NO_FATAL_FAILURE(run_robot_until_frames_reach_the_bus(launch, csv));
  ASSERT_NO_FATAL_FAILURE(kill_and_expect_rejoin(launch, csv, {"motion", "joint_targets/head"}, 1));
  ASSERT_NO_FATAL_FAILURE(kill_and_expect_rejoin(launch, csv, {"motion", "joint_targets/arm"}, 2));
  launch.stop(60s);
}

// Issue 13, item 2: a component that stops (SIGSTOP: alive, matched, silent) stalls the chain; the
// stall detector fails the run at once and names the last stage the frames reached.
TEST(RobotFaults, AStoppedComponentFailsTheRunNamingTheLastStageTheFramesReached) {
  const conbe::testing::TempDir dir;
  const fs::path csv = dir.file("latency.csv");
  conbe::testing::Process launch({conbe::testing::bin("conbe-launch"), kSource + "/bringup/sim.yaml", "--run-dir",
                                  dir.file("run"), "dataset:=" + kBuild + "/datasets/condition1", "replay.loop:=true", "bridge.bind_port:=0",
                                  "hw_dynamixel.latency_log:=" + csv.string(), "stall_detector.stall_after_s:=4"});
  ASSERT_NO_FATAL_FAILURE(run_robot_until_frames_reach_the_bus(launch, csv));
  const auto pids = conbe::testing::started_pids(launch.output());
  ASSERT_TRUE(pids.count("cognition")) << launch.output();
  ASSERT_EQ(::kill(pids.at("cognition"), SIGSTOP), 0);
  const bool failed = launch.wait_for_output("component 'stall_detector' exited with code 1", 60s);
  ::kill(pids.at("cognition"), SIGCONT);  // so that it can stop
  ASSERT_TRUE(failed) << launch.output();
  const std::string out = launch.output();
  const auto stall = out.find("stall: no new hand_camera frame reached behavior");
  ASSERT_NE(stall, std::string::npos) << out;
  const std::string line = out.substr(stall, out.find('\n', stall) - stall);
  // Cognition takes motivation and publishes factors: the newest frames got as far as motivation,
  // none further. (Under load the detector may miss a stage's sample of a frame, which it then names
  // at an earlier stage: seen once in a full run, #119 at features/hand among #120-#124 at motivation.)
  static const std::regex stages(R"(last stage reached by frame(( #\d+ (features/hand|dopamine|motivation))+);)");
  std::smatch listed;
  ASSERT_TRUE(std::regex_search(line, listed, stages)) << line;
  EXPECT_NE(listed[1].str().find(" motivation"), std::string::npos) << line;
  EXPECT_EQ(launch.wait(60s), 1) << launch.output();
}

TEST(RobotFaults, SigkillOfTheLauncherLeavesEveryServoWithTorqueOff) {
  const conbe::testing::TempDir dir;
  const fs::path run_dir = dir.file("run");
  const fs::path dump = run_dir / "dxl_registers.json";
  conbe::testing::Process launch({conbe::testing::bin("conbe-launch"), kSource + "/bringup/sim.yaml", "--run-dir",
                                  run_dir.string(), "dataset:=" + kBuild + "/datasets/condition1", "bridge.bind_port:=0",
                                  "replay.loop:=true"});
  // Running: the replay plays and every servo holds torque.
  ASSERT_TRUE(launch.wait_for_output("replay | ", 180s) && launch.wait_for_output("in realtime", 120s))
      << launch.output();
  std::optional<std::map<std::string, int>> torque;
  for (auto deadline = std::chrono::steady_clock::now() + 30s; std::chrono::steady_clock::now() < deadline;) {
    torque = torque_by_joint(dump);
    if (torque && all_torque(*torque, 1)) break;
    std::this_thread::sleep_for(50ms);
  }
  ASSERT_TRUE(torque && all_torque(*torque, 1)) << (torque ? describe(*torque) : "no dump") << "\n" << launch.output();
  const auto pids = conbe::testing::started_pids(launch.output());
  ASSERT_EQ(pids.size(), 12u) << launch.output();  // sim.yaml: ten robot components, the stall detector and conbe-bridge

  launch.signal(SIGKILL);
  ASSERT_EQ(launch.wait(10s), 128 + SIGKILL);
  // Every child ends by itself (none is ours to reap: they were the launcher's).
  for (auto deadline = std::chrono::steady_clock::now() + 60s; std::chrono::steady_clock::now() < deadline;) {
    bool any = false;
    for (const auto& [name, pid] : pids) any = any || alive(pid);
    if (!any) break;
    std::this_thread::sleep_for(50ms);
  }
  for (const auto& [name, pid] : pids) {
    EXPECT_FALSE(alive(pid)) << name << " (pid " << pid << ") outlived the launcher";
    if (alive(pid)) ::kill(pid, SIGKILL);
  }
  // The dump the simulator wrote at its exit: no servo holds torque.
  torque = torque_by_joint(dump);
  ASSERT_TRUE(torque) << "no register dump";
  EXPECT_EQ(torque->size(), 9u);
  EXPECT_TRUE(all_torque(*torque, 0)) << "torque still on:" << describe(*torque);
}
