// The whole robot (bringup/sim.yaml) under faults (issue 13). What is asserted comes from the
// simulator's register dump and from the processes themselves, never from timing:
//   - SIGKILL of conbe-launch: every child gets SIGTERM (PR_SET_PDEATHSIG) and shuts down in its own
//     order; hw_dynamixel turns every servo's torque off although its log is a pipe nobody reads any
//     more (SIGPIPE would kill it), and the simulator answers until the bus is quiet.
#include "conbe/testing/process.hpp"
#include "conbe/testing/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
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

/// name -> pid of every "started NAME (pid N)" line of the launcher.
std::map<std::string, pid_t> started_pids(const std::string& output) {
  static const std::regex started(R"(started (\S+) \(pid (\d+)\))");
  std::map<std::string, pid_t> out;
  for (auto it = std::sregex_iterator(output.begin(), output.end(), started); it != std::sregex_iterator(); ++it)
    out[(*it)[1].str()] = static_cast<pid_t>(std::stol((*it)[2].str()));
  return out;
}

bool alive(pid_t pid) { return ::kill(pid, 0) == 0; }

}  // namespace

TEST(RobotFaults, SigkillOfTheLauncherLeavesEveryServoWithTorqueOff) {
  const conbe::testing::TempDir dir;
  const fs::path run_dir = dir.file("run");
  const fs::path dump = run_dir / "dxl_registers.json";
  conbe::testing::Process launch({conbe::testing::bin("conbe-launch"), kSource + "/bringup/sim.yaml", "--run-dir",
                                  run_dir.string(), "dataset:=" + kBuild + "/datasets/condition1",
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
  const auto pids = started_pids(launch.output());
  ASSERT_EQ(pids.size(), 10u) << launch.output();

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
