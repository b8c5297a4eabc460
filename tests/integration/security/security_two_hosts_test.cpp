// DDS Security across two hosts (network namespaces joined by a veth pair, multicast discovery,
// shared memory off so that everything crosses the link; conbe/testing/two_hosts.hpp). The robot
// host runs conbe-hw-dynamixel on conbe-dxl-sim and a stand-in for motion (conbe-test-targets
// motion), both secured with their enclaves; the laptop host runs the others. Asserted from the
// simulator's register dump and the hardware's counts: intruders on the laptop (no certificates,
// even one that calls itself motion; a valid certificate with the monitor's permissions) never move
// the arm; the monitor on the laptop, with its enclave, lists every topic, sees who authenticated,
// and echoes each topic. Needs root (ip netns).
#include "../hardware/bus_rig.hpp"
#include "conbe/testing/two_hosts.hpp"
#include "secured.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <iostream>

#include <unistd.h>

using namespace std::chrono_literals;
using conbe::testing::bin;
using conbe::testing::BusRig;
using conbe::testing::kTickRad;
using conbe::testing::Process;
using conbe::testing::secured;
using conbe::testing::summary_value;
using conbe::testing::TempDir;
using conbe::testing::TwoHosts;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

std::map<std::string, std::string> with(std::map<std::string, std::string> a, const std::map<std::string, std::string>& b) {
  a.insert(b.begin(), b.end());
  return a;
}

bool goal_near(const nlohmann::json& dump, const std::string& joint, double rad) {
  for (const auto& s : dump["servos"])
    if (s["joint"] == joint && std::abs(s["goal_joint_rad"].get<double>() - rad) < kTickRad) return true;
  return false;
}

class SecurityTwoHosts : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (geteuid() != 0) return;
    dir_ = std::make_unique<TempDir>();
    conbe::testing::make_keystore(keystore(), {"hw_dynamixel", "motion", "monitor", "emotion"});
  }
  static void TearDownTestSuite() { dir_.reset(); }
  void SetUp() override {
    if (geteuid() != 0) GTEST_SKIP() << "network namespaces need root";
    hosts_ = std::make_unique<TwoHosts>(true);
    dds_ = dir_->write("multicast.yaml", "shared_memory: false\ndiscovery: multicast\n");
  }

  static std::string keystore() { return dir_->file("keystore"); }
  std::map<std::string, std::string> robot_env() const { return with(secured(keystore()), TwoHosts::network()); }

  /// The robot host: the secured bus, with motion's stand-in holding arm_joint1 at 0.2 rad.
  void start_robot(BusRig& rig) {
    rig.start_hw({"--dds", dds_, "watchdog_timeout_s:=1000"}, true,
                 [this](std::vector<std::string> argv) { return hosts_->on_robot(std::move(argv)); }, robot_env());
    motion_ = std::make_unique<Process>(
        hosts_->on_robot(conbe::testing::targets_command(
            "motion", {"--dds", dds_, "wait_for_subscriber_s:=30", "positions_rad:=[0.2]", "rate_hz:=20"})),
        robot_env());
    ASSERT_TRUE(rig.wait_dump([](const nlohmann::json& d) { return goal_near(d, "arm_joint1", 0.2); }, 30s))
        << rig.servo("arm_joint1") << rig.hw().output() << motion_->output();
  }
  Process on_laptop(std::vector<std::string> argv, const std::map<std::string, std::string>& env = {}) const {
    return Process(hosts_->on_laptop(std::move(argv)), with(env, TwoHosts::network()));
  }

  static inline std::unique_ptr<TempDir> dir_;
  std::unique_ptr<TwoHosts> hosts_;
  std::string dds_;
  std::unique_ptr<Process> motion_;
};

}  // namespace

TEST_F(SecurityTwoHosts, IntrudersOnAnotherHostNeverMoveTheArm) {
  BusRig rig(conbe::hw::Protocol::V1);
  start_robot(rig);
  // In-limit targets (clamping would not stop them) at 50 Hz for 4 s: one intruder without
  // certificates, one that also calls itself motion (the name alone is no proof), and one with a
  // valid certificate but the monitor's permissions (refused when it makes its writer).
  const std::vector<std::string> flood = {"--dds", dds_, "positions_rad:=[1.2]", "rate_hz:=50", "count:=200"};
  auto intruder = [&](const std::string& name, const std::map<std::string, std::string>& env, std::vector<std::string> extra) {
    extra.insert(extra.end(), flood.begin(), flood.end());
    return on_laptop(conbe::testing::targets_command(name, extra), env);
  };
  Process plain = intruder("intruder", {}, {});
  Process named_motion = intruder("motion", {}, {});
  Process monitor_enclave = intruder("intruder", secured(keystore()), {"--enclave", "monitor"});
  EXPECT_EQ(plain.wait(60s), 0) << plain.output();
  EXPECT_EQ(named_motion.wait(60s), 0) << named_motion.output();
  EXPECT_EQ(monitor_enclave.wait(60s), 2) << monitor_enclave.output();
  EXPECT_THAT(monitor_enclave.output(), HasSubstr("cannot create a writer on rt/conbe/joint_targets/arm: refused for enclave 'monitor'"));
  EXPECT_THAT(plain.output(), HasSubstr("published 200 targets"));

  EXPECT_EQ(motion_->stop(), 0) << motion_->output();
  Process& hw = rig.hw();
  EXPECT_EQ(hw.stop(), 0) << hw.output();
  const auto servo = rig.servo("arm_joint1");
  // No goal but motion's 0.2 (and the start-up's hold at the present position, 0) ever reached the bus.
  EXPECT_LE(servo["goal_joint_rad_max_ever"].get<double>(), 0.2 + kTickRad) << servo;
  EXPECT_NEAR(servo["goal_joint_rad"].get<double>(), 0.2, kTickRad) << servo;
  // The intruders' samples never even arrived: authentication stopped them before the gate.
  EXPECT_EQ(summary_value(hw.output(), "targets_refused_foreign"), 0) << hw.output();
  EXPECT_GT(summary_value(hw.output(), "targets_accepted"), 0) << hw.output();
}

TEST_F(SecurityTwoHosts, TheMonitorOnAnotherHostListsAndEchoesEveryTopic) {
  BusRig rig(conbe::hw::Protocol::V1);
  start_robot(rig);
  Process talker(hosts_->on_robot({bin("conbe-test-talker"), "--enclave", "emotion", "--dds", dds_}), robot_env());

  auto list_once = [&] {
    Process list = on_laptop({bin("conbe-monitor"), "--dds", dds_, "list", "--wait", "6"}, secured(keystore()));
    EXPECT_EQ(list.wait(60s), 0) << list.output();
    return list.output();
  };
  // A handshake that never finished (the monitor waited 10 s more for it) is Fast DDS 2.9.1's, in one
  // of two known ways (docs/architecture.md, docs/security.md): a newcomer's builtin endpoints matched
  // while a second copy of a peer's announcement was being read (a data race fixed upstream in
  // 2.13.1; about 4 pairs in 55 at a loaded secured start-up), or a peer dropped after its lease and
  // found again. A new monitor is a new participant, with new handshakes; a user would run it again
  // too. Up to three monitors, so that two bad starts in a row (seen once in CI) are not a failure.
  std::string listed = list_once();
  for (int attempt = 2; attempt <= 3 && listed.find("NOT authenticated") != std::string::npos; ++attempt) {
    std::cout << "a handshake did not finish; listing again:\n" << listed << std::endl;
    listed = list_once();
  }
  const std::vector<std::string> topics = {"/conbe/joint_states", "/conbe/servo_states", "/conbe/joint_targets/arm",
                                           "/conbe/emotion", "/diagnostics"};
  for (const auto& t : topics) EXPECT_THAT(listed, HasSubstr(t + "  [")) << t;
  EXPECT_THAT(listed, HasSubstr("publisher   hw_dynamixel @ "));
  EXPECT_THAT(listed, HasSubstr("publisher   motion @ "));
  EXPECT_THAT(listed, HasSubstr("  authenticated as CN=hw_dynamixel\n"));
  EXPECT_THAT(listed, HasSubstr("  authenticated as CN=motion\n"));
  EXPECT_THAT(listed, HasSubstr("  authenticated as CN=emotion\n"));

  for (const auto& t : topics) {
    Process echo = on_laptop({bin("conbe-monitor"), "--dds", dds_, "echo", t, "--json", "--count", "1", "--wait", "20"},
                             secured(keystore()));
    ASSERT_EQ(echo.wait(60s), 0) << t << "\n" << echo.output();
    EXPECT_THAT(echo.output(), HasSubstr("{")) << t;
  }

  // Without certificates the same laptop lists none of the robot's topics.
  Process plain = on_laptop({bin("conbe-monitor"), "--dds", dds_, "list", "--wait", "4"});
  ASSERT_EQ(plain.wait(60s), 0) << plain.output();
  for (const auto& t : topics) EXPECT_THAT(plain.output(), Not(HasSubstr(t + "  ["))) << t;
}
