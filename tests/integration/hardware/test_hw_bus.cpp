// conbe-hw-dynamixel against conbe-dxl-sim over a real pty (issue 7): start-up checks, clamping,
// NaN, watchdog, faults, torque off on shutdown, all proved by the simulator's registers. Every test
// runs on both shipped chains (HwBus/Protocol1: hw_dynamixel.yaml, DX-117 and RX-64; Protocol2:
// hw_dynamixel_x.yaml, the X series); HwBusV2 holds what only Protocol 2.0 has.
#include "bus_rig.hpp"
#include "conbe/hw_dynamixel/bus.hpp"
#include "conbe/hw_dynamixel/bus_config.hpp"
#include "conbe/hw_dynamixel/serial_port.hpp"

#include <csignal>
#include <iostream>
#include <cstdio>
#include <mutex>
#include <limits>

using namespace conbe::testing;
using namespace std::chrono_literals;

namespace hw = conbe::hw;

class HwBus : public ::testing::TestWithParam<hw::Protocol> {
 protected:
  bool v1() const { return GetParam() == hw::Protocol::V1; }
  /// The model of a servo of the shipped chain, by joint.
  std::string model(const std::string& joint) const {
    for (const hw::ServoConfig& s : hw::load_servos(
             source(v1() ? "bringup/config/hw_dynamixel.yaml" : "bringup/config/hw_dynamixel_x.yaml")))
      if (s.joint == joint) return std::string(s.model->name);
    ADD_FAILURE() << "no joint " << joint;
    return "";
  }
  /// Starts the hardware expecting its start-up to fail: its output, once it has exited non-zero.
  static std::string failed_start_up(BusRig& rig) {
    Process& hw = rig.start_hw({}, false);
    const auto code = hw.wait(std::chrono::seconds(30));
    EXPECT_TRUE(code.has_value()) << hw.output();
    EXPECT_NE(code.value_or(0), 0) << hw.output();
    return hw.output();
  }
};

INSTANTIATE_TEST_SUITE_P(Protocols, HwBus, ::testing::Values(hw::Protocol::V1, hw::Protocol::V2),
                         [](const ::testing::TestParamInfo<hw::Protocol>& i) {
                           return "Protocol" + std::to_string(hw::protocol_number(i.param));
                         });

namespace {
const std::vector<std::string> kJoints = {"arm_joint1", "arm_joint2", "arm_joint3", "arm_joint4", "arm_joint5",
                                          "arm_joint6", "arm_joint7", "head_yaw",   "head_pitch"};
}

TEST_P(HwBus, StartUpRefusesAWrongModelWithAClearMessage) {
  BusRig rig(GetParam(), v1() ? "model_number_overrides: [{id: 3, model_number: 64}]"
                              : "model_number_overrides: [{id: 3, model_number: 1060}]");
  const std::string output = failed_start_up(rig);
  EXPECT_NE(output.find(v1() ? "servo id 3 (arm_joint3) reports model number 64 (RX-64), but the config says "
                                    "DX-117 (model number 117): refusing to drive it"
                                  : "servo id 3 (arm_joint3) reports model number 1060 (XL430-W250), but the config "
                                    "says XM430-W350 (model number 1020): refusing to drive it"),
            std::string::npos)
      << output;
  // Nothing was powered: no servo has its torque on.
  for (const auto& s : rig.servos()) EXPECT_EQ(s["torque_enable"], 0) << s["id"];
}

TEST_P(HwBus, StartUpRefusesAMissingServo) {
  BusRig rig(GetParam(), "faults: {vanish_id: 9, vanish_at_s: 0}");
  const std::string output = failed_start_up(rig);
  EXPECT_NE(output.find("servo id 9 (head_pitch, " + model("head_pitch") + ") does not answer PING"), std::string::npos)
      << output;
}

TEST_P(HwBus, StartUpRefusesAServoOutsideItsJointsLimitsNamingItsPositionAndLimits) {
  // joints.yaml: arm_joint1 in [-1.57, 1.57]; it rests at 1.9 rad. Today's default is to refuse.
  BusRig rig(GetParam(), "initial_rad: [{id: 1, rad: 1.9}]");
  Process& hw = rig.start_hw({}, false);
  const auto code = hw.wait(20s);
  ASSERT_TRUE(code.has_value()) << hw.output();
  EXPECT_NE(*code, 0);
  // 1.9 rad in ticks: 1.899 on 1.0, 1.901 on 2.0.
  EXPECT_NE(hw.output().find(v1() ? "arm_joint1 (servo id 1) is at 1.899 rad" : "arm_joint1 (servo id 1) is at 1.901 rad"),
            std::string::npos)
      << hw.output();
  EXPECT_NE(hw.output().find("outside its limits [-1.570, 1.570] rad: refusing to start"), std::string::npos)
      << hw.output();
  for (const auto& s : rig.servos()) {
    EXPECT_EQ(s["torque_enable"], 0) << s["id"];
    EXPECT_EQ(s["goal_position_min_ever"], s["goal_position_max_ever"]) << s["id"];  // no goal written
  }
}

TEST_P(HwBus, StartUpSetsReturnDelayAndTorqueOnSoftlyAtThePresentPosition) {
  BusRig rig(GetParam(), "initial_rad: [{id: 1, rad: 0.5}, {id: 8, rad: -0.4}]");
  rig.start_hw();
  ASSERT_TRUE(rig.wait_dump([](const nlohmann::json& d) {
    for (const auto& s : d["servos"]) if (s["torque_enable"] != 1) return false;
    return true;
  }, 5s));
  for (const auto& s : rig.servos()) {
    EXPECT_EQ(s["return_delay"], 0) << s["id"];  // return_delay_us: 0 written at start-up
    // The first goal is where the servo was: no jump at power-up.
    EXPECT_LE(std::abs(s["goal_position"].get<int>() - s["present_position"].get<int>()), 1) << s["id"];
    EXPECT_EQ(s["goal_position_min_ever"], s["goal_position_max_ever"]) << s["id"];
  }
  EXPECT_NEAR(rig.servo("arm_joint1")["goal_joint_rad"].get<double>(), 0.5, kTickRad);
  EXPECT_NEAR(rig.servo("head_yaw")["goal_joint_rad"].get<double>(), -0.4, kTickRad);
}

TEST_P(HwBus, TargetsBeyondTheLimitsNeverReachTheBus) {
  BusRig rig(GetParam());
  rig.start_hw({"watchdog_timeout_s:=1000"});  // one target per joint here: no watchdog hold
  // joints.yaml: arm_joint1 in [-1.57, 1.57], head_pitch in [-0.50, 0.60], arm_joint7 in [0, 1].
  rig.publish("arm", {"arm_joint1", "arm_joint7"}, {3.0, -2.0}, 1);
  rig.publish("head", {"head_pitch"}, {2.5}, 1);
  ASSERT_TRUE(rig.wait_dump([](const nlohmann::json& d) {
    for (const auto& s : d["servos"])
      if (s["joint"] == "arm_joint1" && std::abs(s["present_joint_rad"].get<double>() - 1.57) < 3 * kTickRad) return true;
    return false;
  }, 10s)) << rig.servo("arm_joint1");
  rig.publish("arm", {"arm_joint1"}, {-9.0}, 2);
  ASSERT_TRUE(rig.wait_dump([](const nlohmann::json& d) {
    for (const auto& s : d["servos"])
      if (s["joint"] == "arm_joint1" && s["goal_joint_rad"].get<double>() < 0) return true;
    return false;
  }, 5s));
  const auto d = rig.dump();
  for (const auto& s : d["servos"]) {
    if (s["joint"] == "arm_joint1") {
      EXPECT_NEAR(s["goal_joint_rad"].get<double>(), -1.57, kTickRad);
      EXPECT_GE(s["goal_joint_rad_min_ever"].get<double>(), -1.57 - kTickRad / 2);
      EXPECT_LE(s["goal_joint_rad_max_ever"].get<double>(), 1.57 + kTickRad / 2);
    }
    if (s["joint"] == "arm_joint7") {
      EXPECT_GE(s["goal_joint_rad_min_ever"].get<double>(), 0.0 - kTickRad / 2);
    }
    if (s["joint"] == "head_pitch") {
      EXPECT_NEAR(s["goal_joint_rad"].get<double>(), 0.60, kTickRad);
      EXPECT_LE(s["goal_joint_rad_max_ever"].get<double>(), 0.60 + kTickRad / 2);
    }
  }
}

TEST_P(HwBus, NanTargetsAreRejectedWhole) {
  BusRig rig(GetParam());
  Process& hw = rig.start_hw();
  rig.publish("arm", {"arm_joint2", "arm_joint3"}, {0.3, 0.2}, 1);
  ASSERT_TRUE(rig.wait_dump([](const nlohmann::json& d) {
    for (const auto& s : d["servos"])
      if (s["joint"] == "arm_joint3" && std::abs(s["goal_joint_rad"].get<double>() - 0.2) < kTickRad) return true;
    return false;
  }, 5s));
  // One at a time: a target that a newer one supersedes before hw_dynamixel takes it is skipped, not
  // judged (a full run once took frame 3 only: targets_rejected=1, skipped=1). The log holds back a
  // repeat of the same rejection (ThrottledLog), so frame 3's shows in the final count only.
  rig.publish("arm", {"arm_joint2", "arm_joint3"}, {std::numeric_limits<double>::quiet_NaN(), 0.9}, 2);
  ASSERT_TRUE(hw.wait_for_output("frame 2: rejected: a value is NaN or infinite", 5s)) << hw.output();
  rig.publish("arm", {"arm_joint2", "arm_joint3"}, {0.1, std::numeric_limits<double>::infinity()}, 3);
  std::this_thread::sleep_for(300ms);
  EXPECT_NEAR(rig.servo("arm_joint2")["goal_joint_rad"].get<double>(), 0.3, kTickRad);
  EXPECT_NEAR(rig.servo("arm_joint3")["goal_joint_rad"].get<double>(), 0.2, kTickRad);
  EXPECT_EQ(hw.stop(), 0);
  EXPECT_EQ(summary_value(hw.output(), "targets_rejected"), 2) << hw.output();
}

TEST_P(HwBus, WatchdogTorqueOffWhenTargetsStop) {
  BusRig rig(GetParam());
  Process& hw = rig.start_hw({"watchdog_action:=torque_off", "watchdog_timeout_s:=0.5"});
  // Head targets keep coming; arm targets stop after one message.
  rig.publish("arm", {"arm_joint1"}, {0.2}, 1);
  const auto until = std::chrono::steady_clock::now() + 2s;
  for (uint64_t seq = 1; std::chrono::steady_clock::now() < until; ++seq) {
    rig.publish("head", {"head_yaw", "head_pitch"}, {0.1, 0.1}, seq);
    std::this_thread::sleep_for(50ms);
  }
  ASSERT_TRUE(hw.wait_for_output("arm_joint1: no target for", 1s)) << hw.output();
  const auto d = rig.dump();
  for (const auto& s : d["servos"]) {
    const std::string j = s["joint"];
    const int expected = j.rfind("arm_", 0) == 0 ? 0 : 1;
    EXPECT_EQ(s["torque_enable"], expected) << j;
  }
  // Targets again: torque comes back.
  rig.publish("arm", {"arm_joint1"}, {0.3}, 2);
  EXPECT_TRUE(rig.wait_dump([](const nlohmann::json& d) {
    for (const auto& s : d["servos"]) if (s["joint"] == "arm_joint1") return s["torque_enable"] == 1;
    return false;
  }, 3s));
}

TEST_P(HwBus, WatchdogHoldStopsWhereItIs) {
  BusRig rig(GetParam());
  Process& hw = rig.start_hw({"watchdog_action:=hold", "watchdog_timeout_s:=0.3"});
  rig.publish("arm", {"arm_joint4"}, {2.0}, 1);  // a long move at 1 rad/s (joints.yaml)
  ASSERT_TRUE(hw.wait_for_output("arm_joint4: no target for", 3s)) << hw.output();
  std::this_thread::sleep_for(300ms);
  const auto s = rig.servo("arm_joint4");
  EXPECT_EQ(s["torque_enable"], 1);
  EXPECT_LT(s["goal_joint_rad"].get<double>(), 1.9);  // it did not carry on to 2.0
  EXPECT_NEAR(s["goal_joint_rad"].get<double>(), s["present_joint_rad"].get<double>(), 0.1);
}

TEST_P(HwBus, TorqueOffOnShutdown) {
  BusRig rig(GetParam());
  Process& hw = rig.start_hw();
  rig.publish("arm", {"arm_joint1"}, {0.4}, 1);
  ASSERT_TRUE(rig.wait_dump([](const nlohmann::json& d) {
    for (const auto& s : d["servos"]) if (s["torque_enable"] != 1) return false;
    return true;
  }, 5s));
  hw.signal(SIGTERM);
  const auto code = hw.wait(10s);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 0) << hw.output();
  EXPECT_NE(hw.output().find("torque off: 9 of 9 servos confirmed"), std::string::npos) << hw.output();
  std::this_thread::sleep_for(200ms);
  for (const auto& s : rig.servos()) EXPECT_EQ(s["torque_enable"], 0) << s["id"];
}

TEST_P(HwBus, ParkThenTorqueOffOnSigint) {
  BusRig rig(GetParam(), "initial_rad: [{id: 4, rad: 0.0}]");
  Process& hw = rig.start_hw({"shutdown_action:=park"});
  hw.signal(SIGINT);
  const auto code = hw.wait(15s);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 0) << hw.output();
  EXPECT_NE(hw.output().find("parked"), std::string::npos) << hw.output();
  std::this_thread::sleep_for(200ms);
  const double home_rad = conbe::hw::load_joint_limits(source("bringup/config/joints.yaml")).at("arm_joint4").home_rad;
  const auto s = rig.servo("arm_joint4");
  EXPECT_NEAR(s["present_joint_rad"].get<double>(), home_rad, 0.06) << s << "\n" << hw.output();
  EXPECT_EQ(s["torque_enable"], 0);
}

TEST_P(HwBus, OverheatingTurnsThatServoOffAndTheRestGoOn) {
  BusRig rig(GetParam(), "faults: {overheat_id: 4, overheat_at_s: 2.0}");
  Process& hw = rig.start_hw();
  ASSERT_TRUE(hw.wait_for_output("reports overheating", 10s)) << hw.output();
  EXPECT_NE(hw.output().find("torque off"), std::string::npos);
  rig.publish("arm", {"arm_joint1", "arm_joint4"}, {0.5, 1.0}, 1);
  ASSERT_TRUE(rig.wait_dump([](const nlohmann::json& d) {
    for (const auto& s : d["servos"])
      if (s["joint"] == "arm_joint1") return std::abs(s["goal_joint_rad"].get<double>() - 0.5) < kTickRad;
    return false;
  }, 5s));
  const auto s4 = rig.servo("arm_joint4");
  EXPECT_EQ(s4["torque_enable"], 0);
  EXPECT_NEAR(s4["goal_joint_rad"].get<double>(), 0.0, 0.05);  // the new target never reached it
  EXPECT_EQ(rig.servo("arm_joint1")["torque_enable"], 1);
  EXPECT_TRUE(hw.running());
}

TEST_P(HwBus, AVanishedServoIsReportedAndHeldWhileTheRestGoOn) {
  BusRig rig(GetParam(), "faults: {vanish_id: 5, vanish_at_s: 3.0, vanish_for_s: 3.0}");
  Process& hw = rig.start_hw();
  ASSERT_TRUE(hw.wait_for_output("servo id 5 (arm_joint5, " + model("arm_joint5") + ") stopped answering", 10s))
      << hw.output();
  rig.publish("arm", {"arm_joint1", "arm_joint5"}, {0.5, 1.0}, 1);
  ASSERT_TRUE(rig.wait_dump([](const nlohmann::json& d) {
    for (const auto& s : d["servos"])
      if (s["joint"] == "arm_joint1") return std::abs(s["present_joint_rad"].get<double>() - 0.5) < 3 * kTickRad;
    return false;
  }, 5s));
  EXPECT_NEAR(rig.servo("arm_joint5")["goal_joint_rad"].get<double>(), 0.0, kTickRad);  // held
  ASSERT_TRUE(hw.wait_for_output("servo id 5 (arm_joint5, " + model("arm_joint5") + ") answers again", 10s))
      << hw.output();
  EXPECT_TRUE(hw.running());
}

// Issue 16, item 4: the USB adapter unplugged and plugged in again (the simulator closes its pty on
// SIGUSR1 and opens a new one on the same link --unplug-for seconds later).
TEST_P(HwBus, AnAdapterUnpluggedAndPluggedInAgainIsReopenedAndTheBusGoesOn) {
  BusRig rig(GetParam(), "", {"--unplug-for", "1.0"});
  Process& hw = rig.start_hw({"reopen_wait_s:=0.4", "reopen_attempts:=20", "watchdog_timeout_s:=1000"});
  rig.publish("arm", {"arm_joint1"}, {0.3}, 1);
  ASSERT_TRUE(rig.wait_dump([](const nlohmann::json& d) {
    for (const auto& s : d["servos"])
      if (s["joint"] == "arm_joint1") return std::abs(s["goal_joint_rad"].get<double>() - 0.3) < kTickRad;
    return false;
  }, 5s));
  rig.sim().signal(SIGUSR1);
  ASSERT_TRUE(rig.sim().wait_for_output("unplugged", 5s)) << rig.sim().output();
  ASSERT_TRUE(hw.wait_for_output("failed: reopening it, attempt 1 of 20", 10s)) << hw.output();
  ASSERT_TRUE(hw.wait_for_output("bus back on", 20s)) << hw.output() << rig.sim().output();
  EXPECT_TRUE(hw.running());
  // It drives again, and every servo has its torque on (holding where it was: no jump).
  rig.publish("arm", {"arm_joint1"}, {-0.2}, 2);
  ASSERT_TRUE(rig.wait_dump([](const nlohmann::json& d) {
    for (const auto& s : d["servos"])
      if (s["joint"] == "arm_joint1") return std::abs(s["goal_joint_rad"].get<double>() + 0.2) < kTickRad;
    return false;
  }, 5s)) << hw.output();
  for (const auto& s : rig.servos()) EXPECT_EQ(s["torque_enable"], 1) << s["id"];
  EXPECT_EQ(hw.stop(), 0) << hw.output();
  ASSERT_TRUE(rig.wait_dump([](const nlohmann::json& d) {
    for (const auto& s : d["servos"]) if (s["torque_enable"] != 0) return false;
    return true;
  }, 5s));
}

TEST_P(HwBus, AnAdapterThatDoesNotComeBackEndsTheComponentWithAnErrorAfterItsAttempts) {
  BusRig rig(GetParam(), "", {"--unplug-for", "1000"});
  Process& hw = rig.start_hw({"reopen_wait_s:=0.2", "reopen_attempts:=2"});
  rig.sim().signal(SIGUSR1);
  const auto code = hw.wait(30s);
  ASSERT_TRUE(code.has_value()) << hw.output();
  EXPECT_NE(*code, 0);
  EXPECT_NE(hw.output().find("attempt 2 of 2"), std::string::npos) << hw.output();
  EXPECT_NE(hw.output().find("did not come back after 2 attempt(s): torque off what still answers"), std::string::npos)
      << hw.output();
}

// Issue 16, item 4: the adapter comes back, but the start-up fails on it (a servo has gone meanwhile):
// after its attempts the component turns the torque off of every servo that still answers, then
// exits non-zero.
TEST_P(HwBus, AFailedReopenTurnsTheTorqueOffOfWhatStillAnswers) {
  BusRig rig(GetParam(), "faults: {vanish_id: 9, vanish_at_s: 4.0}", {"--unplug-for", "0.3"});
  Process& hw = rig.start_hw({"reopen_wait_s:=0.5", "reopen_attempts:=2", "watchdog_timeout_s:=1000"});
  ASSERT_TRUE(rig.wait_dump([](const nlohmann::json& d) {
    for (const auto& s : d["servos"]) if (s["torque_enable"] != 1) return false;
    return true;
  }, 5s));
  ASSERT_TRUE(hw.wait_for_output("servo id 9 (head_pitch, " + model("head_pitch") + ") stopped answering", 20s))
      << hw.output();
  rig.sim().signal(SIGUSR1);
  const auto code = hw.wait(30s);
  ASSERT_TRUE(code.has_value()) << hw.output();
  EXPECT_NE(*code, 0);
  EXPECT_NE(hw.output().find("did not come back after 2 attempt(s): torque off what still answers"), std::string::npos)
      << hw.output();
  EXPECT_NE(hw.output().find("torque off: 8 of 9 servos confirmed"), std::string::npos) << hw.output();
  std::this_thread::sleep_for(200ms);
  for (const auto& s : rig.servos())
    if (s["joint"] != "head_pitch") {
      EXPECT_EQ(s["torque_enable"], 0) << s["joint"];
    }
}

// Issue 16, item 8: the baud rate register (1.0: 4, X series: 8) switches the servo's rate on the
// real pty. conbe-dxl-sim reads the host's rate from the pty (the speed SerialPort set): after the
// switch a host at the old rate gets no reply, one at the new rate does, and the other servos are
// the other way round.
TEST_P(HwBus, AWrittenBaudRateRegisterSwitchesTheServosRateOnThePty) {
  BusRig rig(GetParam());
  const hw::ControlTableLayout& l = hw::layout_for(GetParam());
  const uint8_t to_57600 = v1() ? 34 : 1;  // 1.0: 2 Mbps / 35 = 57142 bps (within 3 %); X series: 57600
  hw::SteadyBusClock clock;
  hw::Reply reply;
  // A deadline a loaded host meets (the simulator is a process that must be scheduled to answer):
  // with the shipped 3 ms margin the first PING timed out 2 times in 60 under 4 busy loops. A
  // longer margin only makes the expected timeouts surer.
  hw::BusOptions options;
  options.timeout_margin_s = 0.25;
  {
    hw::SerialPort port(rig.link_path(), 1e6);
    hw::Bus bus(port, options, clock, GetParam());
    ASSERT_EQ(bus.ping(3, reply), hw::TxResult::Ok);
    ASSERT_EQ(bus.write_byte(3, l.baud_rate.address, to_57600, reply), hw::TxResult::Ok);  // answered at 1 Mbps
    EXPECT_EQ(reply.error, 0);
    EXPECT_EQ(bus.ping(3, reply), hw::TxResult::Timeout);  // it no longer hears 1 Mbps
    EXPECT_EQ(bus.ping(4, reply), hw::TxResult::Ok);
  }
  {
    // One termios per pty: the port at 1 Mbps is closed before this one sets 57600 bps.
    hw::SerialPort port(rig.link_path(), 57600);
    hw::Bus bus(port, options, clock, GetParam());
    EXPECT_EQ(bus.ping(3, reply), hw::TxResult::Ok);
    EXPECT_EQ(bus.ping(4, reply), hw::TxResult::Timeout);
  }
  // The dump (every 50 ms): servo 3 at its new rate, having ignored the one PING at the old one.
  EXPECT_TRUE(rig.wait_dump([](const nlohmann::json& d) {
    for (const auto& s : d["servos"])
      if (s["id"] == 3) return s["faults"]["other_baud_ignored"] == 1 && std::abs(s["baud_bps"].get<double>() - 57600) < 0.03 * 57600;
    return false;
  }, 2s)) << rig.servo("arm_joint3");
}

// A servo set up at another rate than the bus's (here 57600 bps against 1 Mbps) is silence to the
// driver: start-up fails at once with a line naming it and saying to check the baud rate, not a hang.
TEST_P(HwBus, StartUpNamesAServoAtAnotherBaudRate) {
  BusRig rig(GetParam(), "baud_overrides: [{id: 3, baud_bps: 57600}]");
  const std::string output = failed_start_up(rig);
  EXPECT_NE(output.find("servo id 3 (arm_joint3, " + model("arm_joint3") +
                        ") does not answer PING (timeout): check power, wiring, id, baud rate and protocol"),
            std::string::npos)
      << output;
  for (const auto& s : rig.servos()) EXPECT_EQ(s["torque_enable"], 0) << s["id"];
}

TEST_P(HwBus, AdapterEchoIsDiscarded) {
  BusRig rig(GetParam(), "echo: true");
  rig.start_hw({"echo:=true"});
  rig.publish("head", {"head_yaw"}, {0.7}, 1);
  EXPECT_TRUE(rig.wait_dump([](const nlohmann::json& d) {
    for (const auto& s : d["servos"])
      if (s["joint"] == "head_yaw") return std::abs(s["present_joint_rad"].get<double>() - 0.7) < 3 * kTickRad;
    return false;
  }, 5s)) << rig.servo("head_yaw");
}

// 5 % of the replies faulty (a third dropped, a third with a flipped byte, a third with a spurious
// error bit), seeded. Shortened from "a minute of cycles" to 20 s (about 2000 cycles, 18000 READs at
// 100 Hz) to keep the suite short; CONBE_HW_FAULT_SECONDS=60 runs the full minute.
TEST_P(HwBus, FivePercentInjectedFaultsNoCrashEveryFaultCounted) {
  const char* env = std::getenv("CONBE_HW_FAULT_SECONDS");
  const int seconds = env ? std::atoi(env) : 20;
  BusRig rig(GetParam(), "", {"--fault-ratio", "0.05", "--seed", "7"});
  Process& hw = rig.start_hw({"watchdog_timeout_s:=1000"});
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  uint64_t seq = 0;
  while (std::chrono::steady_clock::now() < until) {
    const double a = 0.5 * std::sin(0.5 * static_cast<double>(seq) * 0.05);
    rig.publish("arm", {"arm_joint1", "arm_joint2", "arm_joint3"}, {a, -a, a}, seq);
    rig.publish("head", {"head_yaw", "head_pitch"}, {a, 0.5 * a}, seq);
    ++seq;
    std::this_thread::sleep_for(50ms);
    ASSERT_TRUE(hw.running()) << hw.output();
  }
  hw.signal(SIGTERM);
  const auto code = hw.wait(15s);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 0) << hw.output();
  std::this_thread::sleep_for(200ms);
  const auto d = rig.dump();
  const double dropped = d["faults"]["dropped"], corrupted = d["faults"]["corrupted"], error_bits = d["faults"]["error_bits"];
  const std::string out = hw.output();
  const double cycles = summary_value(out, "cycles"), requests = summary_value(out, "requests");
  const double timeouts = summary_value(out, "timeouts"), checksum = summary_value(out, "checksum_errors");
  const double error_replies = summary_value(out, "error_replies");
  std::cout << "[ faults   ] " << seconds << " s, " << cycles << " cycles, " << requests << " requests; injected: "
            << dropped << " dropped, " << corrupted << " corrupted, " << error_bits << " error bits; counted: "
            << timeouts << " timeouts, " << checksum << " checksum errors, " << error_replies << " error replies, "
            << summary_value(out, "retries") << " retries, " << summary_value(out, "stray_replies") << " stray\n";
  EXPECT_GT(cycles, 0.0);  // how many is the machine's speed: conbe-bench-hw-bus measures it
  const double injected = dropped + corrupted + error_bits;
  EXPECT_GT(injected, 0.03 * requests);
  // Every injected fault is seen: a dropped reply is a timeout; a flipped byte a checksum error (or a
  // timeout when it hit the header); a spurious error bit an error reply (or, when the loaded machine
  // made that reply late and it was flushed, a timeout). Timeouts of a loaded machine may come on
  // top, never fewer.
  EXPECT_GE(timeouts, dropped);
  EXPECT_GE(timeouts + checksum, dropped + corrupted);
  EXPECT_GE(timeouts + checksum + error_replies, injected);
  EXPECT_GE(error_replies, 0.8 * error_bits);
  for (const auto& s : d["servos"]) EXPECT_EQ(s["torque_enable"], 0) << s["id"];
}

TEST_P(HwBus, PublishesJointStatesServoStatesAndLogsFrameToBusLatency) {
  BusRig rig(GetParam(), "initial_rad: [{id: 8, rad: 0.25}]");
  conbe::testing::TempDir out;
  Process& hw = rig.start_hw({"latency_log:=" + out.file("latency.csv"), "watchdog_timeout_s:=1000"});
  std::mutex m;
  sensor_msgs::msg::JointState last_js;
  conbe_msgs::msg::ServoStates last_ss;
  int js_count = 0;
  rig.node().subscribe<sensor_msgs::msg::JointState>("joint_states", conbe::rt::Qos::State,
                                                      [&](const sensor_msgs::msg::JointState& js) {
                                                        std::lock_guard l(m);
                                                        last_js = js;
                                                        ++js_count;
                                                      });
  rig.node().subscribe<conbe_msgs::msg::ServoStates>("servo_states", conbe::rt::Qos::State,
                                                      [&](const conbe_msgs::msg::ServoStates& ss) {
                                                        std::lock_guard l(m);
                                                        last_ss = ss;
                                                      });
  rig.spin_in_background();
  for (uint64_t seq = 10; seq < 20; ++seq) {
    rig.publish("arm", {"arm_joint1"}, {0.05 * static_cast<double>(seq - 10)}, seq);
    std::this_thread::sleep_for(30ms);
  }
  std::this_thread::sleep_for(1s);
  {
    std::lock_guard l(m);
    EXPECT_GT(js_count, 0);
    ASSERT_EQ(last_js.name().size(), 9u);
    EXPECT_EQ(last_js.name()[7], "head_yaw");
    EXPECT_NEAR(last_js.position()[7], 0.25, 2 * kTickRad);
    EXPECT_NEAR(last_js.position()[0], 0.45, 3 * kTickRad);
    ASSERT_EQ(last_ss.servos().size(), 9u);
    EXPECT_EQ(last_ss.servos()[7].model_number(), v1() ? 64 : 1020);
    EXPECT_EQ(last_ss.servos()[8].model_number(), v1() ? 117 : 1020);
    EXPECT_TRUE(last_ss.servos()[0].torque_enabled());
    EXPECT_TRUE(last_ss.servos()[0].responding());
    EXPECT_NEAR(last_ss.servos()[0].voltage_v(), v1() ? 14.8 : 12.0, 0.5);
    EXPECT_GT(last_ss.cycles(), 0u);
  }
  rig.stop_node();
  EXPECT_EQ(hw.stop(), 0);
  std::ifstream csv(out.file("latency.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "frame_seq,source_publish_time_ns,write_time_ns");
  // One row per target frame that reached the bus. Targets are newest-only (Qos::Command), so on a
  // loaded machine two of the ten may arrive within one bus cycle and only the newer is written
  // (9 rows, once in a full run): every row is one of ours, in order, and the last always arrives.
  int rows = 0;
  unsigned long long last_seq = 0;
  while (std::getline(csv, line)) {
    unsigned long long seq = 0;
    long long pub = 0, wr = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%llu,%lld,%lld", &seq, &pub, &wr), 3) << line;
    EXPECT_GE(seq, 10u);
    EXPECT_LE(seq, 19u);
    if (rows > 0) {
      EXPECT_GT(seq, last_seq);
    }
    EXPECT_GT(wr, pub);  // how long is measured (latency_p50_ms, docs/hardware.md), not asserted
    last_seq = seq;
    ++rows;
  }
  EXPECT_GE(rows, 1);
  EXPECT_LE(rows, 10);
  EXPECT_EQ(last_seq, 19u) << "the newest target never reached the bus";
  EXPECT_GE(summary_value(hw.output(), "latency_samples"), rows);
}

// Protocol 2.0 only: a hardware error the physics does not produce (an electrical shock on the
// supply of one servo) is latched by its firmware, reported by bit through the alert and Hardware
// Error Status, and that servo stays off while the rest go on.
TEST(HwBusV2, AnElectricalShockTurnsThatServoOffByBitAndTheRestGoOn) {
  BusRig rig(hw::Protocol::V2, "faults: {hardware_error_id: 6, hardware_error_bits: 16, hardware_error_at_s: 2.0}");
  Process& hw = rig.start_hw({"watchdog_timeout_s:=1000"});
  ASSERT_TRUE(hw.wait_for_output("servo id 6 (arm_joint6, XH430-W350) reports electrical_shock", 10s)) << hw.output();
  EXPECT_NE(hw.output().find("(Hardware Error Status 0x10): torque off"), std::string::npos) << hw.output();
  rig.publish("arm", {"arm_joint1", "arm_joint6"}, {0.4, 0.8}, 1);
  ASSERT_TRUE(rig.wait_dump([](const nlohmann::json& d) {
    for (const auto& s : d["servos"])
      if (s["joint"] == "arm_joint1") return std::abs(s["goal_joint_rad"].get<double>() - 0.4) < kTickRad;
    return false;
  }, 5s));
  const auto s6 = rig.servo("arm_joint6");
  EXPECT_EQ(s6["torque_enable"], 0);
  EXPECT_EQ(s6["hardware_error_status"], 16);
  EXPECT_NEAR(s6["goal_joint_rad"].get<double>(), 0.0, 0.05);  // the new target never reached it
  for (const auto& s : rig.servos())
    if (s["joint"] != "arm_joint6") {
      EXPECT_EQ(s["torque_enable"], 1) << s["joint"];
    }
  EXPECT_TRUE(hw.running());
  EXPECT_GT(rig.dump()["sync_reads"].get<double>(), 0.0);
}

// Issue 17: hw_dynamixel takes joint targets only from writers of target_participants (motion;
// BusRig's own node is named so) and at most max_targets_per_s from each (target_gate.hpp). Both
// asserted from the simulator's registers and the component's counts, never from timing.
namespace {
Process targets_writer(const std::string& name, std::vector<std::string> overrides) {
  overrides.push_back("wait_for_subscriber_s:=30");
  return Process(targets_command(name, overrides));
}
}  // namespace

TEST(HwBusWriters, TargetsOfAForeignWriterNeverReachTheBus) {
  BusRig rig(hw::Protocol::V1);
  Process& hw = rig.start_hw({"watchdog_timeout_s:=1000"});
  rig.publish("arm", {"arm_joint1"}, {0.2}, 1);  // motion's
  ASSERT_TRUE(rig.wait_dump([](const nlohmann::json& d) {
    for (const auto& s : d["servos"])
      if (s["joint"] == "arm_joint1" && std::abs(s["goal_joint_rad"].get<double>() - 0.2) < kTickRad) return true;
    return false;
  }, 10s)) << rig.servo("arm_joint1");
  // An in-limit target (clamping would not stop it), at 50 Hz, from a participant not named motion.
  Process intruder = targets_writer("intruder", {"positions_rad:=[1.2]", "rate_hz:=50", "count:=100"});
  ASSERT_EQ(intruder.wait(60s), 0) << intruder.output();
  rig.publish("arm", {"arm_joint1"}, {0.25}, 2);  // motion is still obeyed
  ASSERT_TRUE(rig.wait_dump([](const nlohmann::json& d) {
    for (const auto& s : d["servos"])
      if (s["joint"] == "arm_joint1" && std::abs(s["goal_joint_rad"].get<double>() - 0.25) < kTickRad) return true;
    return false;
  }, 10s)) << rig.servo("arm_joint1");
  EXPECT_EQ(hw.stop(), 0) << hw.output();
  const auto servo = rig.servo("arm_joint1");
  EXPECT_LE(servo["goal_joint_rad_max_ever"].get<double>(), 0.25 + kTickRad) << servo;
  // Every intruder sample that arrived was refused and counted (it matched before sending its 100).
  EXPECT_GT(summary_value(hw.output(), "targets_refused_foreign"), 0) << hw.output();
  EXPECT_LE(summary_value(hw.output(), "targets_refused_foreign"), 100) << hw.output();
  EXPECT_EQ(summary_value(hw.output(), "targets_accepted"), 2) << hw.output();
  EXPECT_NE(hw.output().find("joint_targets/arm from participant 'intruder'"), std::string::npos) << hw.output();
  EXPECT_NE(hw.output().find("refused: not a writer of the expected participants"), std::string::npos) << hw.output();
}

TEST(HwBusWriters, TargetParticipantsNamesWhoMayCommand) {
  // The same writer is obeyed once its participant is listed.
  BusRig rig(hw::Protocol::V1);
  Process& hw = rig.start_hw({"watchdog_timeout_s:=1000", "target_participants:=[motion, teleop]"});
  Process teleop = targets_writer("teleop", {"positions_rad:=[0.4]", "rate_hz:=50", "count:=50"});
  ASSERT_EQ(teleop.wait(60s), 0) << teleop.output();
  ASSERT_TRUE(rig.wait_dump([](const nlohmann::json& d) {
    for (const auto& s : d["servos"])
      if (s["joint"] == "arm_joint1" && std::abs(s["goal_joint_rad"].get<double>() - 0.4) < kTickRad) return true;
    return false;
  }, 10s)) << rig.servo("arm_joint1");
  EXPECT_EQ(hw.stop(), 0) << hw.output();
  EXPECT_EQ(summary_value(hw.output(), "targets_refused_foreign"), 0) << hw.output();
}

TEST(HwBusWriters, AFloodFromMotionIsRateLimitedAndItsNewestTargetsStillArrive) {
  BusRig rig(hw::Protocol::V1);
  // 10000 in-limit targets at 10 kHz (the flood) for a second, against a limit of 500 a
  // second with a burst of 50: most are refused by the gate before they reach the driver. Not all at
  // once: the writer sees the hw's reader matched a moment before that reader has matched the writer,
  // and what comes in that moment is dropped. A flood of 20000 as fast as the writer could went by
  // within it once, and only 64 targets reached the gate (12 refused, 52 accepted).
  Process& hw = rig.start_hw({"watchdog_timeout_s:=1000"});
  Process flood = targets_writer("motion", {"positions_rad:=[0.3]", "rate_hz:=10000", "count:=10000"});
  ASSERT_EQ(flood.wait(120s), 0) << flood.output();
  // Then motion at its own pace: its targets are taken (the flood's refusals do not block the writer).
  Process paced = targets_writer("motion", {"positions_rad:=[0.35]", "rate_hz:=30", "count:=60"});
  ASSERT_EQ(paced.wait(60s), 0) << paced.output();
  ASSERT_TRUE(rig.wait_dump([](const nlohmann::json& d) {
    for (const auto& s : d["servos"])
      if (s["joint"] == "arm_joint1" && std::abs(s["goal_joint_rad"].get<double>() - 0.35) < kTickRad) return true;
    return false;
  }, 10s)) << rig.servo("arm_joint1");
  EXPECT_EQ(hw.stop(), 0) << hw.output();
  const double accepted = summary_value(hw.output(), "targets_accepted");
  const double refused = summary_value(hw.output(), "targets_refused_rate");
  std::cout << "flood: accepted " << accepted << ", refused by rate " << refused << "\n";
  EXPECT_GT(refused, accepted) << hw.output();
  EXPECT_GT(accepted, 0) << hw.output();
  EXPECT_EQ(summary_value(hw.output(), "targets_refused_foreign"), 0) << hw.output();
  EXPECT_NE(hw.output().find("refused: the writer's rate limit"), std::string::npos) << hw.output();
  EXPECT_NE(hw.output().find("target writers: motion "), std::string::npos) << hw.output();
}
