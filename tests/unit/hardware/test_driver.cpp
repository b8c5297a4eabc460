// The driver's logic against an in-memory simulated bus: start-up checks, soft start, clamping,
// rejected targets, the next free slot, watchdog, faults, vanish, latency, torque off. Every test of
// the driver's behaviour runs on both protocols (HwDriver/Protocol1: DX-117 and RX-64; Protocol2: the
// X series), through the same control-table layout the driver uses; what only one protocol has
// (1.0 wheel mode and echo, 2.0 operating mode and hardware error status) is in HwDriverV1/V2.
#include "conbe/hw_dynamixel/driver.hpp"
#include "conbe/hw_dynamixel/error_bits.hpp"
#include "conbe/hw_dynamixel/status_error2.hpp"
#include "sim_transport.hpp"

#include <gtest/gtest.h>

#include <thread>

#include <algorithm>

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

using namespace conbe::hw;
using namespace std::chrono_literals;

namespace {

/// The same chain on either protocol: two arm joints (one reversed and offset) and the head's yaw,
/// the latter narrowed by the bus config.
std::vector<ServoConfig> chain(Protocol p) {
  const std::string yaml = p == Protocol::V1 ? R"(
servos:
  - {joint: arm_joint1, id: 1, model: DX-117}
  - {joint: arm_joint2, id: 2, model: DX-117, direction: -1, offset_rad: 0.1}
  - {joint: head_yaw, id: 8, model: RX-64, max_rad: 1.0}
)"
                                             : R"(
servos:
  - {joint: arm_joint1, id: 1, model: XM430-W350}
  - {joint: arm_joint2, id: 2, model: XM430-W350, direction: -1, offset_rad: 0.1}
  - {joint: head_yaw, id: 8, model: XM540-W270, max_rad: 1.0}
)";
  return parse_servos(conbe::rt::ConfigNode::load_string(yaml, "test.yaml").child("servos"));
}

std::map<std::string, JointLimits> limits() {
  return {{"arm_joint1", {-1.5, 1.5, 1.0, 0.2}}, {"arm_joint2", {-1.0, 1.2, 1.0, -0.3}}, {"head_yaw", {-1.4, 1.4, 2.0, 0.0}}};
}

std::string fixed3(double v) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(3);
  o << v;
  return o.str();
}

/// The simulated chain, the bus and the driver on one simulated clock: nothing here sleeps or
/// depends on how fast the machine is.
struct Rig {
  explicit Rig(Protocol p, sim::SimConfig cfg = {}, DriverOptions o = {})
      : protocol(p), sim(chain(p), with_no_timing(cfg, p), clock.now()), port(sim, clock),
        bus(port, BusOptions{false, 0.0, 2}, clock, p), driver(bus, chain(p), limits(), o, [this] { return wall_ns; }) {}
  static sim::SimConfig with_no_timing(sim::SimConfig c, Protocol p) {
    c.wire_timing = false;
    if (p == Protocol::V2) c.physics.supply_v = 12.0;  // the X series' recommended supply
    return c;
  }
  sim::SimServo& servo(uint8_t id) {
    for (size_t i = 0; i < sim.size(); ++i)
      if (sim.servo(i).id() == id) return sim.servo(i);
    throw std::runtime_error("no servo");
  }
  const ControlTableLayout& L() const { return layout_for(protocol); }
  const ServoModel& model(uint8_t id) { return servo(id).model(); }
  std::string name(uint8_t id) { return std::string(model(id).name); }
  const ControlTable& table(uint8_t id) { return servo(id).table(); }
  uint32_t reg(uint8_t id, Register r) { return read_register(table(id), r); }
  uint32_t goal(uint8_t id) { return reg(id, L().goal_position); }
  uint32_t present(uint8_t id) { return reg(id, L().present_position); }
  uint32_t torque(uint8_t id) { return reg(id, L().torque_enable); }
  void start() {
    std::string m;
    ASSERT_EQ(driver.configure(m), StartResult::Ok) << m;
    ASSERT_EQ(driver.activate(clock.now(), m), StartResult::Ok) << m;
  }
  /// One cycle at simulated time `t` (the clock moves there first).
  CycleResult cycle_at(Clock::time_point t) {
    clock.sleep_until(t);
    return driver.cycle(clock.now());
  }
  /// Simulated time passes, with a bus cycle every `period` (100 Hz by default).
  void run_for(Clock::duration d, Clock::duration period = std::chrono::milliseconds(10)) {
    const auto until = clock.now() + d;
    while (clock.now() < until) {
      clock.advance(period);
      (void)driver.cycle(clock.now());
    }
  }
  /// A request's id and instruction, where each protocol has them.
  uint8_t request_id(std::span<const uint8_t> req) const { return protocol == Protocol::V1 ? req[2] : req[4]; }
  uint8_t request_code(std::span<const uint8_t> req) const { return protocol == Protocol::V1 ? req[4] : req[7]; }
  Protocol protocol;
  ManualClock clock;
  sim::SimBus sim;
  conbe::hw::testing::SimTransport port;
  Bus bus;
  int64_t wall_ns = 1'000'000'000;
  Driver driver;
};

class HwDriver : public ::testing::TestWithParam<Protocol> {};

TargetCommand cmd(std::vector<std::string> names, std::vector<double> pos, uint64_t seq = 1, int64_t t_ns = 0) {
  TargetCommand c;
  c.names = std::move(names);
  c.position_rad = std::move(pos);
  c.frame_seq = seq;
  c.source_publish_time_ns = t_ns;
  return c;
}

}  // namespace

INSTANTIATE_TEST_SUITE_P(Protocols, HwDriver, ::testing::Values(Protocol::V1, Protocol::V2),
                         [](const ::testing::TestParamInfo<Protocol>& i) {
                           return "Protocol" + std::to_string(protocol_number(i.param));
                         });

/// A port that returns every byte it is sent (a loopback, a terminal, a half-duplex adapter without
/// echo cancellation) and nothing else.
class EchoTransport final : public Transport {
 public:
  IoResult write_all(std::span<const uint8_t> bytes, Clock::time_point) override {
    pending_.insert(pending_.end(), bytes.begin(), bytes.end());
    return IoResult::Ok;
  }
  IoResult read_some(std::span<uint8_t> buffer, size_t& received, Clock::time_point) override {
    received = std::min(buffer.size(), pending_.size());
    std::copy_n(pending_.begin(), received, buffer.begin());
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(received));
    return received > 0 ? IoResult::Ok : IoResult::Timeout;
  }
  void discard_input() override { pending_.clear(); }
  double baud_bps() const override { return 1e6; }

 private:
  std::vector<uint8_t> pending_;
};

TEST(HwDriverV1, APortThatEchoesEverythingIsRefusedAsSuch) {
  // Issue 13: the echoed READ (0, 2) was taken for a reply, "model number 512".
  EchoTransport port;
  ManualClock clock;
  Bus bus(port, BusOptions{false, 0.0, 2}, clock);
  Driver driver(bus, chain(Protocol::V1), limits(), DriverOptions{}, [] { return int64_t{0}; });
  std::string m;
  EXPECT_EQ(driver.configure(m), StartResult::BusError);
  EXPECT_NE(m.find("the port echoes what it is sent"), std::string::npos) << m;
  EXPECT_EQ(m.find("512"), std::string::npos) << m;
  EXPECT_GT(bus.totals().echoed_requests, 0u);
}

TEST(HwDriverV2, APortThatEchoesEverythingIsNoServo) {
  // A 2.0 instruction can never pass for a status (its code is not 0x55): no reply at all.
  EchoTransport port;
  ManualClock clock;
  Bus bus(port, BusOptions{false, 0.0, 2}, clock, Protocol::V2);
  Driver driver(bus, chain(Protocol::V2), limits(), DriverOptions{}, [] { return int64_t{0}; });
  std::string m;
  EXPECT_EQ(driver.configure(m), StartResult::NoReply);
  EXPECT_NE(m.find("does not answer PING"), std::string::npos) << m;
  EXPECT_EQ(bus.totals().echoed_requests, 0u);
}

TEST_P(HwDriver, ConfigureSetsReturnDelayAndActivateHoldsWhereTheServosAre) {
  sim::SimConfig c;
  c.initial_rad = {{1, 0.4}};
  Rig rig(GetParam(), c);
  rig.start();
  EXPECT_EQ(rig.reg(1, rig.L().return_delay), 0u);
  EXPECT_DOUBLE_EQ(rig.bus.return_delay_s(1), 0.0);
  for (uint8_t id : {1, 2, 8}) {
    EXPECT_EQ(rig.torque(id), 1) << int(id);
    EXPECT_NEAR(rig.goal(id), rig.present(id), 1) << int(id);
  }
  EXPECT_NEAR(rig.model(1).position_rad(rig.goal(1)), 0.4, rig.model(1).rad_per_tick());
}

TEST_P(HwDriver, ConfigureRefusesAWrongModel) {
  // Servo 8 reports servo 1's model number.
  const Protocol p = GetParam();
  const std::string first = p == Protocol::V1 ? "117 (DX-117)" : "1020 (XM430-W350)";
  const std::string configured = p == Protocol::V1 ? "RX-64 (model number 64)" : "XM540-W270 (model number 1120)";
  sim::SimConfig c;
  c.model_number_overrides = {{8, p == Protocol::V1 ? 117 : 1020}};
  Rig rig(p, c);
  std::string m;
  EXPECT_EQ(rig.driver.configure(m), StartResult::WrongModel);
  EXPECT_EQ(m, "servo id 8 (head_yaw) reports model number " + first + ", but the config says " + configured +
                   ": refusing to drive it");
}

TEST(HwDriverV1, ConfigureRefusesWheelMode) {
  Rig rig(Protocol::V1);
  write_register(rig.sim.servo(0).table(), reg::kCcwAngleLimit, 0);
  std::string m;
  EXPECT_EQ(rig.driver.configure(m), StartResult::BadLimits);
  EXPECT_NE(m.find("wheel mode"), std::string::npos) << m;
}

TEST_P(HwDriver, ConfigureNarrowsToTheServosAngleLimits) {
  Rig rig(GetParam());
  const uint16_t limit = rig.model(1).position_ticks(0.45);  // 1.0: CCW angle limit; 2.0: max position limit
  write_register(rig.sim.servo(0).table(), rig.L().max_position_limit, limit);
  rig.start();
  EXPECT_TRUE(accepted(rig.driver.set_targets(cmd({"arm_joint1"}, {1.4}), rig.clock.now())));
  (void)rig.driver.cycle(rig.clock.now());
  EXPECT_EQ(rig.goal(1), limit);
}

TEST(HwDriverV2, ConfigureRefusesAServoNotInAPositionModeByName) {
  Rig rig(Protocol::V2);
  rig.servo(2).table()[xreg::kOperatingMode.address] = 1;  // velocity
  std::string m;
  EXPECT_EQ(rig.driver.configure(m), StartResult::WrongMode);
  EXPECT_EQ(m, "servo id 2 (arm_joint2, XM430-W350) is in operating mode 1 (velocity): refusing to drive it as a "
               "joint; set Operating Mode (11) to 3 (position) or 4 (extended position) with its torque off");
  // Extended position mode is a joint too: its position limit registers do not apply, joints.yaml does.
  Rig extended(Protocol::V2);
  extended.servo(2).table()[xreg::kOperatingMode.address] = xreg::kExtendedPositionMode;
  write_register(extended.servo(2).table(), xreg::kMaxPositionLimit, 2100);  // ignored in this mode
  extended.start();
  EXPECT_TRUE(accepted(extended.driver.set_targets(cmd({"arm_joint2"}, {-1.0}), extended.clock.now())));
  (void)extended.driver.cycle(extended.clock.now());
  EXPECT_EQ(extended.goal(2), extended.model(2).position_ticks(1.1));  // servo = 0.1 - joint
}

TEST(HwDriverV2, ConfigureRefusesAServoReportingAHardwareErrorNamingTheBits) {
  Rig rig(Protocol::V2);
  rig.servo(8).inject_hardware_error(0x24);  // overheating | overload, latched since its last run
  std::string m;
  EXPECT_EQ(rig.driver.configure(m), StartResult::HardwareError);
  EXPECT_EQ(m, "servo id 8 (head_yaw, XM540-W270) reports a hardware error: overheating|overload (Hardware Error "
               "Status 0x24): refusing to drive it; find the cause, then reboot it (REBOOT instruction or power cycle)");
  for (uint8_t id : {1, 2, 8}) EXPECT_EQ(rig.torque(id), 0u) << int(id);
}

TEST(HwDriverV2, ABusOfTheOtherProtocolIsRefusedAtConfigure) {
  // X-series servos on a bus set up for Protocol 1.0 (protocol: 1): refused by name, nothing sent.
  ManualClock clock;
  sim::SimBus sim(chain(Protocol::V2), Rig::with_no_timing({}, Protocol::V2), clock.now());
  conbe::hw::testing::SimTransport port(sim, clock);
  Bus bus(port, BusOptions{false, 0.0, 2}, clock, Protocol::V1);
  Driver driver(bus, chain(Protocol::V2), limits(), DriverOptions{}, [] { return int64_t{0}; });
  std::string m;
  EXPECT_EQ(driver.configure(m), StartResult::WrongModel);
  EXPECT_EQ(m, "servo id 1 (arm_joint1, XM430-W350) speaks Protocol 2, but the bus is configured for Protocol 1 "
               "(protocol: in hw_dynamixel.yaml): refusing to drive it");
  EXPECT_EQ(port.writes(), 0u);
}

// The torque ratio is a fraction of the servo's own PWM limit (36), read at start-up: with its owner's
// 600 (not the factory's 885) a ratio of 1 is goal PWM 600 and 0.5 is 300; a goal PWM above the
// limit would be refused by the servo (data limit error), so none is ever sent.
TEST(HwDriverV2, TheGoalPwmIsAFractionOfTheServosOwnPwmLimit) {
  sim::SimConfig c;
  c.register_overrides = {{1, xreg::kPwmLimit, 600}};
  Rig rig(Protocol::V2, c);
  rig.start();
  EXPECT_EQ(rig.reg(1, xreg::kGoalPwm), 600u);  // torque_limit_ratio 1 at start-up
  EXPECT_EQ(rig.reg(2, xreg::kGoalPwm), 885u);  // its neighbour keeps the factory limit
  TargetCommand half = cmd({"arm_joint1", "arm_joint2"}, {0.3, 0.3});
  half.torque_limit_ratio = {0.5, 0.5};
  ASSERT_TRUE(accepted(rig.driver.set_targets(half, rig.clock.now())));
  ASSERT_EQ(rig.driver.cycle(rig.clock.now()), CycleResult::Ok);
  EXPECT_EQ(rig.reg(1, xreg::kGoalPwm), 300u);
  EXPECT_EQ(rig.reg(2, xreg::kGoalPwm), 443u);
  EXPECT_EQ(rig.servo(1).table()[xreg::kHardwareErrorStatus.address], 0);
  for (const std::string& e : rig.driver.take_events()) EXPECT_EQ(e.find("data limit"), std::string::npos) << e;
}

TEST(HwDriverV2, ConfigureRefusesAServoWhosePwmLimitIsZero) {
  sim::SimConfig c;
  c.register_overrides = {{2, xreg::kPwmLimit, 0}};
  Rig rig(Protocol::V2, c);
  std::string m;
  EXPECT_EQ(rig.driver.configure(m), StartResult::BadLimits);
  EXPECT_EQ(m, "servo id 2 (arm_joint2, XM430-W350): PWM limit (36) is 0: refusing to drive it (0 gives no torque; "
               "the range is 1..885)");
}

TEST_P(HwDriver, TargetsAreClampedToTheIntersectionOfAllLimits) {
  Rig rig(GetParam());
  rig.start();
  // arm_joint1: joints.yaml [-1.5, 1.5]; head_yaw: bus config max_rad 1.0 narrows joints.yaml's 1.4.
  EXPECT_EQ(rig.driver.set_targets(cmd({"arm_joint1", "head_yaw"}, {9.0, 3.0}), rig.clock.now()), TargetResult::Clamped);
  ASSERT_EQ(rig.driver.cycle(rig.clock.now()), CycleResult::Ok);
  EXPECT_EQ(rig.goal(1), rig.model(1).position_ticks(1.5));
  EXPECT_EQ(rig.goal(8), rig.model(8).position_ticks(1.0));
  // Direction -1 and offset 0.1: servo = 0.1 - joint; joint limit -1.0 -> servo +1.1.
  EXPECT_EQ(rig.driver.set_targets(cmd({"arm_joint2"}, {-5.0}), rig.clock.now()), TargetResult::Clamped);
  ASSERT_EQ(rig.driver.cycle(rig.clock.now()), CycleResult::Ok);
  EXPECT_EQ(rig.goal(2), rig.model(1).position_ticks(1.1));
  for (const JointReading& r : rig.driver.readings()) {
    EXPECT_GE(r.goal_rad, r.min_rad - rig.model(1).rad_per_tick());
    EXPECT_LE(r.goal_rad, r.max_rad + rig.model(1).rad_per_tick());
  }
  EXPECT_EQ(rig.driver.stats().targets_clamped, 2u);
}

TEST_P(HwDriver, SpeedAndTorqueAreClampedToo) {
  Rig rig(GetParam());
  rig.start();
  TargetCommand c = cmd({"arm_joint1"}, {0.5});
  c.velocity_rad_s = {50.0};
  c.torque_limit_ratio = {0.5};
  EXPECT_EQ(rig.driver.set_targets(c, rig.clock.now()), TargetResult::Clamped);
  (void)rig.driver.cycle(rig.clock.now());
  EXPECT_EQ(rig.reg(1, rig.L().moving_speed), rig.model(1).moving_speed_units(1.0));
  EXPECT_EQ(rig.reg(1, rig.L().torque_limit), rig.model(1).torque_units(0.5));  // 1.0: 512 of 1023; 2.0: 443 of 885
}

TEST_P(HwDriver, BadTargetsAreRejectedWhole) {
  Rig rig(GetParam());
  EXPECT_EQ(rig.driver.set_targets(cmd({"arm_joint1"}, {0.1}), rig.clock.now()), TargetResult::NotActive);
  rig.start();
  const uint16_t before = rig.goal(1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(rig.driver.set_targets(cmd({"arm_joint1", "head_yaw"}, {0.5, nan}), rig.clock.now()),
            TargetResult::RejectedNotFinite);
  TargetCommand inf = cmd({"arm_joint1"}, {0.5});
  inf.velocity_rad_s = {std::numeric_limits<double>::infinity()};
  EXPECT_EQ(rig.driver.set_targets(inf, rig.clock.now()), TargetResult::RejectedNotFinite);
  EXPECT_EQ(rig.driver.set_targets(cmd({"arm_joint1", "nope"}, {0.5, 0.1}), rig.clock.now()), TargetResult::RejectedUnknownJoint);
  EXPECT_EQ(rig.driver.set_targets(cmd({"arm_joint1"}, {0.5, 0.1}), rig.clock.now()), TargetResult::RejectedSizes);
  EXPECT_EQ(rig.driver.set_targets(cmd({}, {}), rig.clock.now()), TargetResult::RejectedSizes);
  TargetCommand neg = cmd({"arm_joint1"}, {0.5});
  neg.torque_limit_ratio = {-0.1};
  EXPECT_EQ(rig.driver.set_targets(neg, rig.clock.now()), TargetResult::RejectedNegative);
  (void)rig.driver.cycle(rig.clock.now());
  EXPECT_EQ(rig.goal(1), before);
  EXPECT_EQ(rig.driver.stats().targets_rejected, 7u);
}

TEST_P(HwDriver, ANewTargetTakesTheNextFreeSlotNotTheNextCycle) {
  Rig rig(GetParam());
  rig.start();
  const uint64_t syncs = rig.sim.sync_writes();
  // After the cycle's SYNC_WRITE and one READ, a target arrives.
  // 2.0 reads every state in one SYNC_READ: the target arrives during the cycle's SYNC_WRITE.
  const uint64_t during = GetParam() == Protocol::V1 ? 2 : 1;
  rig.port.on_write(during, [&rig] { (void)rig.driver.set_targets(cmd({"arm_joint1"}, {0.7}), rig.clock.now()); });
  ASSERT_EQ(rig.driver.cycle(rig.clock.now()), CycleResult::Ok);
  EXPECT_EQ(rig.sim.sync_writes(), syncs + 2);  // the cycle's own, and one before the next READ
  EXPECT_EQ(rig.goal(1), rig.model(1).position_ticks(0.7));
}

TEST_P(HwDriver, BetweenCyclesANewTargetIsWrittenAtOnceAndNothingElse) {
  Rig rig(GetParam());
  rig.start();
  ASSERT_EQ(rig.driver.cycle(rig.clock.now()), CycleResult::Ok);
  const uint64_t syncs = rig.sim.sync_writes(), writes = rig.port.writes();
  ASSERT_EQ(rig.driver.write_new_targets(rig.clock.now()), CycleResult::Ok);
  EXPECT_EQ(rig.port.writes(), writes) << "nothing pending: nothing on the bus";
  (void)rig.driver.set_targets(cmd({"arm_joint1"}, {0.7}), rig.clock.now());
  ASSERT_EQ(rig.driver.write_new_targets(rig.clock.now()), CycleResult::Ok);
  EXPECT_EQ(rig.sim.sync_writes(), syncs + 1);
  EXPECT_EQ(rig.port.writes(), writes + 1) << "one SYNC_WRITE, no READ";
  EXPECT_EQ(rig.goal(1), rig.model(1).position_ticks(0.7));
}

TEST_P(HwDriver, TheWaitBetweenCyclesEndsWhenTargetsArriveOrAtItsDeadline) {
  Rig rig(GetParam());
  rig.start();
  ASSERT_EQ(rig.driver.cycle(rig.clock.now()), CycleResult::Ok);
  EXPECT_FALSE(rig.driver.wait_for_new_targets(std::chrono::steady_clock::now() + std::chrono::milliseconds(5)));
  std::thread motion([&rig] { (void)rig.driver.set_targets(cmd({"arm_joint1"}, {0.7}), rig.clock.now()); });
  // Far later than the target could take to arrive: the wait ends when it does.
  EXPECT_TRUE(rig.driver.wait_for_new_targets(std::chrono::steady_clock::now() + std::chrono::seconds(60)));
  motion.join();
  EXPECT_TRUE(rig.driver.wait_for_new_targets(std::chrono::steady_clock::now())) << "still pending until written";
  ASSERT_EQ(rig.driver.write_new_targets(rig.clock.now()), CycleResult::Ok);
  EXPECT_FALSE(rig.driver.wait_for_new_targets(std::chrono::steady_clock::now())) << "written: none pending";
}

TEST_P(HwDriver, LatencyIsRecordedPerGoalWrite) {
  Rig rig(GetParam());
  rig.start();
  std::vector<LatencySample> seen;
  rig.driver.on_latency_sample([&seen](const LatencySample& s) { seen.push_back(s); });
  rig.wall_ns = 5'000'000'000;
  (void)rig.driver.set_targets(cmd({"arm_joint1"}, {0.1}, 42, 4'998'000'000), rig.clock.now());
  (void)rig.driver.cycle(rig.clock.now());
  (void)rig.driver.cycle(rig.clock.now());  // no new target: no sample
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].frame_seq, 42u);
  EXPECT_EQ(seen[0].write_time_ns, 5'000'000'000);
  EXPECT_NEAR(seen[0].latency_s(), 0.002, 1e-12);
  EXPECT_NEAR(rig.driver.latency().quantile_s(0.5), 0.002, 1e-12);
}

TEST_P(HwDriver, AFrameCountsOnceThoughItsTargetsAreResent) {
  Rig rig(GetParam());
  rig.start();
  std::vector<LatencySample> seen;
  rig.driver.on_latency_sample([&seen](const LatencySample& s) { seen.push_back(s); });
  rig.wall_ns = 5'000'000'000;
  (void)rig.driver.set_targets(cmd({"arm_joint1"}, {0.1}, 42, 4'998'000'000), rig.clock.now());
  (void)rig.driver.cycle(rig.clock.now());
  // Motion resends its latest targets, with the frame they came from, at its minimum rate.
  rig.wall_ns = 5'100'000'000;
  (void)rig.driver.set_targets(cmd({"arm_joint1"}, {0.1}, 42, 4'998'000'000), rig.clock.now());
  (void)rig.driver.cycle(rig.clock.now());
  // A new frame counts again.
  (void)rig.driver.set_targets(cmd({"arm_joint1"}, {0.2}, 43, 5'090'000'000), rig.clock.now());
  (void)rig.driver.cycle(rig.clock.now());
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0].frame_seq, 42u);
  EXPECT_NEAR(seen[0].latency_s(), 0.002, 1e-12);
  EXPECT_EQ(seen[1].frame_seq, 43u);
  EXPECT_NEAR(seen[1].latency_s(), 0.010, 1e-12);
}

TEST_P(HwDriver, AFrameThatChangesNoGoalIsNoLatencySample) {
  // Motion's resends carry the newest frame it derived its (unchanged) targets from: no goal moved,
  // so there is no frame-to-bus latency to count (it would be the resend period).
  Rig rig(GetParam());
  rig.start();
  std::vector<LatencySample> seen;
  rig.driver.on_latency_sample([&seen](const LatencySample& s) { seen.push_back(s); });
  rig.wall_ns = 5'000'000'000;
  (void)rig.driver.set_targets(cmd({"arm_joint1"}, {0.1}, 42, 4'998'000'000), rig.clock.now());
  (void)rig.driver.cycle(rig.clock.now());
  (void)rig.driver.set_targets(cmd({"arm_joint1"}, {0.1}, 45, 4'999'000'000), rig.clock.now());  // same goal
  (void)rig.driver.cycle(rig.clock.now());
  (void)rig.driver.set_targets(cmd({"arm_joint1"}, {0.3}, 46, 4'999'500'000), rig.clock.now());
  (void)rig.driver.cycle(rig.clock.now());
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0].frame_seq, 42u);
  EXPECT_EQ(seen[1].frame_seq, 46u);
}

TEST_P(HwDriver, AResentFrameDoesNotCountAgainAfterManyOtherFrames) {
  // Issue 13: the head's targets kept one frame while 64+ arm frames passed; its resend was counted
  // again (a false latency of seconds). Each frame counts once, however many frames pass between.
  Rig rig(GetParam());
  rig.start();
  std::vector<LatencySample> seen;
  rig.driver.on_latency_sample([&seen](const LatencySample& s) { seen.push_back(s); });
  rig.wall_ns = 5'000'000'000;
  (void)rig.driver.set_targets(cmd({"head_yaw"}, {0.1}, 7, 4'999'000'000), rig.clock.now());
  (void)rig.driver.cycle(rig.clock.now());
  for (uint64_t k = 0; k < 100; ++k) {
    (void)rig.driver.set_targets(cmd({"arm_joint1"}, {0.1 + 0.01 * static_cast<double>(k)}, 100 + k,
                                     5'000'000'000 + static_cast<int64_t>(k) * 1000), rig.clock.now());
    (void)rig.driver.cycle(rig.clock.now());
    (void)rig.driver.set_targets(cmd({"head_yaw"}, {0.1}, 7, 4'999'000'000), rig.clock.now());  // resent
    (void)rig.driver.cycle(rig.clock.now());
  }
  ASSERT_EQ(seen.size(), 101u);
  EXPECT_EQ(std::count_if(seen.begin(), seen.end(), [](const LatencySample& s) { return s.frame_seq == 7; }), 1);
}

TEST_P(HwDriver, WatchdogTorqueOffThenBackOnTargets) {
  DriverOptions o;
  o.watchdog_action = WatchdogAction::TorqueOff;
  o.watchdog_timeout_s = 0.5;
  Rig rig(GetParam(), {}, o);
  rig.start();
  const auto t0 = rig.clock.now();
  (void)rig.cycle_at(t0 + 100ms);
  EXPECT_EQ(rig.torque(1), 1);
  (void)rig.driver.set_targets(cmd({"head_yaw"}, {0.2}), rig.clock.now());
  (void)rig.cycle_at(t0 + 400ms);  // head_yaw's target refreshes its watchdog at this cycle
  (void)rig.cycle_at(t0 + 499ms);
  EXPECT_EQ(rig.torque(1), 1);  // not yet
  (void)rig.cycle_at(t0 + 600ms);
  EXPECT_EQ(rig.torque(1), 0);
  EXPECT_EQ(rig.torque(8), 1);
  EXPECT_EQ(rig.driver.stats().watchdog_trips, 2u);  // arm_joint1, arm_joint2
  (void)rig.driver.set_targets(cmd({"arm_joint1"}, {0.3}), t0 + 700ms);
  (void)rig.cycle_at(t0 + 700ms);
  EXPECT_EQ(rig.torque(1), 1);
  EXPECT_EQ(rig.goal(1), rig.model(1).position_ticks(0.3));
}

TEST_P(HwDriver, WatchdogHoldFreezesTheGoalAtThePresentPosition) {
  // arm_joint1 moves at its 1 rad/s limit toward 1.0 rad; its targets stop; after 0.5 s of
  // simulated time (cycles at 100 Hz) it is held where it is, about halfway.
  DriverOptions o;
  o.watchdog_timeout_s = 0.5;
  Rig rig(GetParam(), {}, o);
  rig.start();
  (void)rig.driver.set_targets(cmd({"arm_joint1"}, {1.0}), rig.clock.now());
  rig.run_for(700ms);
  EXPECT_EQ(rig.driver.stats().watchdog_trips, 3u);
  // The joint whose targets stopped is named alone; those that never had one since start-up, in one line.
  const auto events = rig.driver.take_events();
  auto has = [&](const std::string& text) {
    return std::any_of(events.begin(), events.end(), [&](const std::string& e) { return e.find(text) != std::string::npos; });
  };
  EXPECT_TRUE(has("arm_joint1: no target for 0.50 s, holding"));
  EXPECT_TRUE(has("no target yet 0.50 s after start-up, holding: "));
  EXPECT_FALSE(has("start-up, holding: arm_joint1"));
  const uint16_t present = rig.present(1);
  EXPECT_LT(present, rig.model(1).position_ticks(0.6));
  EXPECT_GT(present, rig.model(1).position_ticks(0.4));
  EXPECT_NEAR(rig.goal(1), present, 2);
  EXPECT_EQ(rig.torque(1), 1);
  rig.run_for(500ms);  // and it stays there
  EXPECT_NEAR(rig.present(1), present, 2);
}

TEST_P(HwDriver, OverheatingTurnsThatServoOffAndKeepsItOff) {
  Rig rig(GetParam());
  rig.start();
  rig.servo(2).set_temperature_c(95);
  EXPECT_EQ(rig.driver.cycle(rig.clock.now()), CycleResult::Degraded);
  EXPECT_EQ(rig.torque(2), 0);
  EXPECT_EQ(rig.driver.stats().faults_torque_off, 1u);
  const auto events = rig.driver.take_events();
  ASSERT_FALSE(events.empty());
  EXPECT_NE(events[0].find("servo id 2 (arm_joint2, " + rig.name(2) + ") reports overheating at 95"), std::string::npos)
      << events[0];
  (void)rig.driver.set_targets(cmd({"arm_joint1", "arm_joint2"}, {0.2, 0.2}), rig.clock.now());
  (void)rig.driver.cycle(rig.clock.now());
  EXPECT_EQ(rig.torque(2), 0);
  EXPECT_EQ(rig.goal(1), rig.model(1).position_ticks(0.2));
}

TEST_P(HwDriver, AVanishedServoIsHeldAndProbedWhileTheRestGoOn) {
  // On simulated time: it vanishes 1 s after the simulator's start, for 1 s, whatever the machine's load.
  sim::SimConfig c;
  c.faults.vanish_id = 8;
  c.faults.vanish_at_s = 1.0;
  c.faults.vanish_for_s = 1.0;
  DriverOptions o;
  o.vanish_after_timeouts = 3;
  o.vanished_probe_period = 4;
  o.watchdog_timeout_s = 100;
  Rig rig(GetParam(), c, o);
  const auto t0 = rig.clock.now();
  rig.start();
  for (int i = 0; i < 3; ++i) (void)rig.driver.cycle(rig.clock.now());
  auto head = [&rig] { return rig.driver.readings()[2]; };
  EXPECT_TRUE(head().responding);  // before its vanishing
  rig.clock.sleep_until(t0 + 1100ms);
  for (int i = 0; i < 3; ++i) (void)rig.driver.cycle(rig.clock.now());
  EXPECT_FALSE(head().responding);
  const auto events = rig.driver.take_events();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_NE(events[0].find("servo id 8 (head_yaw, " + rig.name(8) + ") stopped answering (3 timeouts in a row)"),
            std::string::npos);
  const uint16_t held = head().goal_ticks;
  (void)rig.driver.set_targets(cmd({"arm_joint1", "head_yaw"}, {0.5, 0.5}), rig.clock.now());
  EXPECT_EQ(rig.driver.cycle(rig.clock.now()), CycleResult::Degraded);
  EXPECT_EQ(rig.goal(1), rig.model(1).position_ticks(0.5));  // the rest go on
  EXPECT_EQ(head().goal_ticks, held);                // its joint is held
  // Probed once every 4 cycles, not every cycle.
  const uint32_t before = rig.bus.counters(8).requests;
  for (int i = 0; i < 8; ++i) (void)rig.driver.cycle(rig.clock.now());
  EXPECT_EQ(rig.bus.counters(8).requests - before, 2u);
  EXPECT_FALSE(head().responding);
  rig.clock.sleep_until(t0 + 2100ms);  // it comes back
  for (int i = 0; i < 5; ++i) (void)rig.driver.cycle(rig.clock.now());
  EXPECT_TRUE(head().responding);
  EXPECT_NE(rig.driver.take_events().back().find("answers again"), std::string::npos);
}

TEST_P(HwDriver, LateRepliesOnALoadedHostAreNotAVanishedServo) {
  // Issue 13: under load, up to 9 servos were declared "stopped answering" at once. Timeouts in a
  // row are a vanish only if a PING with the start-up margin goes unanswered too.
  DriverOptions o;
  o.vanish_after_timeouts = 3;
  o.watchdog_timeout_s = 100;
  Rig rig(GetParam(), {}, o);
  rig.start();
  // Every READ of servo 8 is answered after its deadline; its PINGs are answered in time.
  // (2.0: its part of each SYNC_READ, and its READs.)
  rig.port.late_replies_when([&rig](std::span<const uint8_t> req, std::span<const uint8_t> reply) {
    return rig.request_id(reply) == 8 && rig.request_code(req) != 0x01;
  });
  for (int i = 0; i < 7; ++i) (void)rig.driver.cycle(rig.clock.now());
  EXPECT_TRUE(rig.driver.readings()[2].responding);
  EXPECT_GE(rig.driver.stats().late_answers, 2u);
  EXPECT_EQ(rig.driver.stats().vanish_events, 0u);
  for (const auto& e : rig.driver.take_events()) EXPECT_EQ(e.find("stopped answering"), std::string::npos) << e;
  // Gone for real: the PING is not answered either.
  rig.port.late_replies_when(
      [&rig](std::span<const uint8_t>, std::span<const uint8_t> reply) { return rig.request_id(reply) == 8; });
  for (int i = 0; i < 3; ++i) (void)rig.driver.cycle(rig.clock.now());
  EXPECT_FALSE(rig.driver.readings()[2].responding);
  EXPECT_EQ(rig.driver.stats().vanish_events, 1u);
}

TEST_P(HwDriver, DeactivateTurnsEveryTorqueOff) {
  Rig rig(GetParam());
  rig.start();
  EXPECT_EQ(rig.driver.deactivate(), 3u);
  for (uint8_t id : {1, 2, 8}) EXPECT_EQ(rig.torque(id), 0);
  EXPECT_EQ(rig.driver.set_targets(cmd({"arm_joint1"}, {0.1}), rig.clock.now()), TargetResult::NotActive);
}

namespace {

TargetCommand framed(std::vector<std::string> names, std::vector<double> pos, uint64_t seq, int64_t stamp_ns,
                     int64_t publish_ns = 0, const std::string& frame_id = "hand_camera") {
  TargetCommand c = cmd(std::move(names), std::move(pos), seq, publish_ns);
  c.frame_id = frame_id;
  c.stamp_ns = stamp_ns;
  return c;
}

}  // namespace

TEST_P(HwDriver, ATargetFromAFrameOlderThanTheWatchdogTimeoutInTheStreamMovesNothing) {
  // Issue 13: no goal derived from a frame older than the watchdog timeout reaches the bus. The
  // stream's own time decides (replay at any speed): 1.5 s behind the newest hand frame is stale.
  DriverOptions o;
  o.watchdog_timeout_s = 1.0;
  Rig rig(GetParam(), {}, o);
  rig.start();
  EXPECT_EQ(rig.driver.set_targets(framed({"arm_joint1"}, {0.5}, 100, 10'000'000'000), rig.clock.now()), TargetResult::Accepted);
  (void)rig.driver.cycle(rig.clock.now());
  EXPECT_EQ(rig.goal(1), rig.model(1).position_ticks(0.5));
  // A new goal from a frame 1.5 s older: refused, counted, nothing written.
  EXPECT_EQ(rig.driver.set_targets(framed({"arm_joint1"}, {-0.5}, 55, 8'500'000'000), rig.clock.now()), TargetResult::RejectedStale);
  (void)rig.driver.cycle(rig.clock.now());
  EXPECT_EQ(rig.goal(1), rig.model(1).position_ticks(0.5));
  EXPECT_EQ(rig.driver.stats().targets_stale, 1u);
  EXPECT_EQ(rig.driver.stats().targets_rejected, 1u);
  // 0.9 s behind is not stale; the other camera's time is its own.
  EXPECT_EQ(rig.driver.set_targets(framed({"arm_joint1"}, {0.2}, 97, 9'100'000'000), rig.clock.now()), TargetResult::Accepted);
  EXPECT_EQ(rig.driver.set_targets(framed({"head_yaw"}, {0.3}, 3, 1'000'000, 0, "head_camera"), rig.clock.now()), TargetResult::Accepted);
  (void)rig.driver.cycle(rig.clock.now());
  EXPECT_EQ(rig.goal(1), rig.model(1).position_ticks(0.2));
}

TEST_P(HwDriver, ATargetWhoseFrameWasPublishedLongerAgoThanTheWatchdogTimeoutMovesNothing) {
  DriverOptions o;
  o.watchdog_timeout_s = 1.0;
  Rig rig(GetParam(), {}, o);
  rig.start();
  rig.wall_ns = 20'000'000'000;
  // Published 2 s ago (a restarted motion acting on a latched sample, a queue that drained late).
  EXPECT_EQ(rig.driver.set_targets(framed({"arm_joint1"}, {0.5}, 1, 1'000'000'000, 18'000'000'000), rig.clock.now()),
            TargetResult::RejectedStale);
  (void)rig.driver.cycle(rig.clock.now());
  EXPECT_NE(rig.goal(1), rig.model(1).position_ticks(0.5));
  EXPECT_EQ(rig.driver.set_targets(framed({"arm_joint1"}, {0.5}, 2, 1'033'000'000, 19'990'000'000), rig.clock.now()),
            TargetResult::Accepted);
  (void)rig.driver.cycle(rig.clock.now());
  EXPECT_EQ(rig.goal(1), rig.model(1).position_ticks(0.5));
  EXPECT_EQ(rig.driver.stats().targets_stale, 1u);

  // Hosts whose clocks are not in step: the wall-clock check can be switched off (the stream's stays).
  o.stale_by_publish_time = false;
  Rig unsynced(GetParam(), {}, o);
  unsynced.start();
  unsynced.wall_ns = 20'000'000'000;
  EXPECT_EQ(unsynced.driver.set_targets(framed({"arm_joint1"}, {0.5}, 1, 1'000'000'000, 18'000'000'000), unsynced.clock.now()),
            TargetResult::Accepted);
}

TEST_P(HwDriver, AStaleResendOfTheHeldGoalKeepsItUntilTheWatchdogButNeverMovesAJoint) {
  // Motion resends its latest targets with the frame they came from when nothing changes (a ball at
  // rest): they keep the goal the joint has, so an arm that waits for the next sighting is not held
  // short of it. They never set a goal once the watchdog has held the joint.
  DriverOptions o;
  o.watchdog_timeout_s = 0.5;
  Rig rig(GetParam(), {}, o);
  rig.start();
  const auto t0 = rig.clock.now();
  rig.wall_ns = 10'000'000'000;
  EXPECT_EQ(rig.driver.set_targets(framed({"arm_joint1"}, {0.5}, 1, 1'000'000'000, 10'000'000'000), t0), TargetResult::Accepted);
  (void)rig.driver.cycle(t0);
  rig.wall_ns = 10'800'000'000;  // 0.8 s later: the frame is stale, the goal the same
  EXPECT_EQ(rig.driver.set_targets(framed({"arm_joint1"}, {0.5}, 1, 1'000'000'000, 10'000'000'000), t0 + 400ms),
            TargetResult::Accepted);
  EXPECT_EQ(rig.driver.set_targets(framed({"arm_joint1"}, {0.6}, 1, 1'000'000'000, 10'000'000'000), t0 + 450ms),
            TargetResult::RejectedStale);  // the same stale frame cannot move it
  (void)rig.driver.cycle(t0 + 450ms);
  EXPECT_EQ(rig.goal(1), rig.model(1).position_ticks(0.5));
  // No target for longer than the timeout: the watchdog holds; the old goal is not taken up again.
  (void)rig.driver.cycle(t0 + 1000ms);
  EXPECT_EQ(rig.driver.stats().watchdog_trips, 3u);  // every joint
  EXPECT_EQ(rig.driver.set_targets(framed({"arm_joint1"}, {0.5}, 1, 1'000'000'000, 10'000'000'000), t0 + 1100ms),
            TargetResult::RejectedStale);
  EXPECT_EQ(rig.driver.stats().targets_stale, 2u);
}

// Start-up never jumps (issue 16, item 3). arm_joint1's limits are [-1.5, 1.5] rad; it rests at 1.81.
TEST_P(HwDriver, AServoOutsideItsJointsLimitsAtStartUpIsRefusedByName) {
  sim::SimConfig c;
  c.initial_rad = {{1, 1.81}};
  Rig rig(GetParam(), c);
  std::string m;
  ASSERT_EQ(rig.driver.configure(m), StartResult::Ok) << m;
  EXPECT_EQ(rig.driver.activate(rig.clock.now(), m), StartResult::OutsideLimits);
  EXPECT_EQ(m.rfind("arm_joint1 (servo id 1) is at 1.81", 0), 0u) << m;
  EXPECT_NE(m.find("rad, outside its limits [-1.500, 1.500] rad: refusing to start"), std::string::npos) << m;
  // Nothing was powered, nothing was written as a goal.
  for (uint8_t id : {1, 2, 8}) EXPECT_EQ(rig.torque(id), 0) << int(id);
  EXPECT_EQ(rig.sim.sync_writes(), 0u);
  EXPECT_EQ(rig.driver.set_targets(cmd({"arm_joint1"}, {0.0}), rig.clock.now()), TargetResult::NotActive);
}

TEST_P(HwDriver, AServoAtItsLimitIsNotOutsideIt) {
  // One tick of reading resolution is not "outside": a servo resting on its limit starts.
  sim::SimConfig c;
  c.initial_rad = {{1, 1.5}};
  Rig rig(GetParam(), c);
  rig.start();
  EXPECT_FALSE(rig.driver.readings()[0].creeping);
}

TEST_P(HwDriver, StartOutsideLimitsCreepBringsItInAtTheCreepSpeedThenTargetsAtTheirOwn) {
  sim::SimConfig c;
  c.initial_rad = {{1, 1.81}};
  DriverOptions o;
  o.start_outside_limits = StartOutsideLimits::Creep;
  o.creep_speed_rad_s = 0.1;
  o.watchdog_timeout_s = 100;
  Rig rig(GetParam(), c, o);
  rig.start();
  const uint16_t creep_units = rig.model(1).moving_speed_units(0.1);
  EXPECT_EQ(rig.goal(1), rig.model(1).position_ticks(1.5));  // the nearest limit, never beyond
  EXPECT_EQ(rig.reg(1, rig.L().moving_speed), creep_units);
  EXPECT_TRUE(rig.driver.readings()[0].creeping);
  auto events = rig.driver.take_events();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].rfind("arm_joint1 is at 1.81", 0), 0u) << events[0];
  EXPECT_NE(events[0].find("outside its limits [-1.500, 1.500] rad: bringing it in at " +
                           fixed3(rig.model(1).moving_speed_rad_s(creep_units))),
            std::string::npos)
      << events[0];
  // A target meanwhile keeps the creep speed (and its position is clamped as always).
  EXPECT_EQ(rig.driver.set_targets(cmd({"arm_joint1", "head_yaw"}, {0.0, 0.5}), rig.clock.now()), TargetResult::Accepted);
  rig.run_for(1s);
  EXPECT_EQ(rig.reg(1, rig.L().moving_speed), creep_units);
  EXPECT_NE(rig.reg(8, rig.L().moving_speed), rig.model(8).moving_speed_units(0.1));
  const double after_1s = rig.model(1).position_rad(rig.present(1));
  EXPECT_GT(after_1s, 1.81 - 0.11 - 2 * rig.model(1).rad_per_tick());  // at most ~0.1 rad in 1 s
  EXPECT_LT(after_1s, 1.81 - 0.05);                                     // but it does move
  // Inside after about 3 s: the creep is over, the target's own speed takes over.
  rig.run_for(3s);
  EXPECT_FALSE(rig.driver.readings()[0].creeping);
  events = rig.driver.take_events();
  ASSERT_FALSE(events.empty());
  EXPECT_NE(events.back().find("arm_joint1 is inside its limits: the creep is over"), std::string::npos) << events.back();
  EXPECT_EQ(rig.reg(1, rig.L().moving_speed), rig.model(1).moving_speed_units(1.0));
  rig.run_for(2s);
  EXPECT_NEAR(rig.model(1).position_rad(rig.present(1)), 0.0, 2 * rig.model(1).rad_per_tick());
  EXPECT_LE(rig.servo(1).goal_max_ever(), rig.model(1).position_ticks(1.5));  // no goal beyond the limit, ever
}

TEST_P(HwDriver, ParkMovesHomeOnSimulatedTimeAndGivesUpAtItsTimeout) {
  DriverOptions o;
  o.watchdog_timeout_s = 100;
  o.park_timeout_s = 5.0;
  Rig rig(GetParam(), {}, o);
  rig.start();
  const auto t0 = rig.clock.now();
  EXPECT_TRUE(rig.driver.park(rig.clock.now()));
  // home_rad: arm_joint1 0.2, arm_joint2 -0.3 (direction -1, offset 0.1: servo 0.4), head_yaw 0.
  EXPECT_NEAR(rig.model(1).position_rad(rig.present(1)), 0.2, o.park_tolerance_rad);
  EXPECT_NEAR(rig.model(1).position_rad(rig.present(2)), 0.4, o.park_tolerance_rad);
  const double took_s = std::chrono::duration<double>(rig.clock.now() - t0).count();
  EXPECT_GT(took_s, 0.2);  // 0.4 rad at 1 rad/s: simulated time passed, it did not jump
  EXPECT_LT(took_s, 5.0);
  // A servo that cannot move (its torque limit 0, as after an alarm shutdown) never arrives: park
  // gives up after park_timeout_s of simulated time.
  Rig stuck(GetParam(), {}, o);
  stuck.start();
  stuck.servo(1).table()[stuck.L().torque_enable.address] = 0;
  const auto s0 = stuck.clock.now();
  EXPECT_FALSE(stuck.driver.park(stuck.clock.now()));
  EXPECT_GE(stuck.clock.now() - s0, 5s);
  EXPECT_LT(stuck.clock.now() - s0, 5s + 100ms);
}

TEST_P(HwDriver, OneCycleIsOneSyncWriteThenAReadPerServoOn1AndOneSyncReadOn2) {
  Rig rig(GetParam());
  rig.start();
  (void)rig.driver.set_targets(cmd({"arm_joint1", "head_yaw"}, {0.3, -0.2}), rig.clock.now());
  const uint64_t writes = rig.port.writes(), syncs = rig.sim.sync_writes();
  ASSERT_EQ(rig.driver.cycle(rig.clock.now()), CycleResult::Ok);
  EXPECT_EQ(rig.sim.sync_writes(), syncs + 1);
  if (GetParam() == Protocol::V1) {
    EXPECT_EQ(rig.port.writes() - writes, 1u + 3u);
  } else {
    EXPECT_EQ(rig.port.writes() - writes, 2u);
    EXPECT_EQ(rig.sim.sync_reads(), 1u);
    EXPECT_EQ(rig.driver.stats().sync_reads, 1u);
  }
  for (const JointReading& r : rig.driver.readings()) EXPECT_TRUE(r.have_state) << r.name;
  EXPECT_EQ(rig.goal(1), rig.model(1).position_ticks(0.3));
  EXPECT_EQ(rig.goal(8), rig.model(8).position_ticks(-0.2));
}

struct HardwareFault {
  uint8_t bits;
  TorqueOffReason reason;
  const char* name;
};

class HwDriverV2Fault : public ::testing::TestWithParam<HardwareFault> {};

INSTANTIATE_TEST_SUITE_P(Bits, HwDriverV2Fault,
                         ::testing::Values(HardwareFault{0x10, TorqueOffReason::ElectricalShock, "electrical_shock"},
                                           HardwareFault{0x20, TorqueOffReason::Overload, "overload"},
                                           HardwareFault{0x04, TorqueOffReason::Overheating, "overheating"},
                                           HardwareFault{0x08, TorqueOffReason::HardwareError, "motor_encoder"}),
                         [](const ::testing::TestParamInfo<HardwareFault>& i) { return std::string(i.param.name); });

TEST_P(HwDriverV2Fault, AHardwareErrorTurnsThatServoOffByNameAndTheRestGoOn) {
  const HardwareFault f = GetParam();
  sim::SimConfig c;
  c.faults.hardware_error_id = 2;
  c.faults.hardware_error_bits = f.bits;
  c.faults.hardware_error_at_s = 0.5;
  DriverOptions o;
  o.watchdog_timeout_s = 100;
  Rig rig(Protocol::V2, c, o);
  const auto t0 = rig.clock.now();
  rig.start();
  EXPECT_EQ(rig.cycle_at(t0 + 100ms), CycleResult::Ok);
  EXPECT_EQ(rig.cycle_at(t0 + 600ms), CycleResult::Degraded);
  const JointReading r = rig.driver.readings()[1];
  EXPECT_FALSE(r.torque_enabled);
  EXPECT_EQ(r.torque_off_reason, f.reason);
  EXPECT_EQ(r.hardware_error, f.bits);
  EXPECT_TRUE(p2::alert(r.error_bits));
  const auto events = rig.driver.take_events();
  ASSERT_FALSE(events.empty());
  EXPECT_NE(events[0].find("servo id 2 (arm_joint2, XM430-W350) reports " + std::string(f.name) + " at"),
            std::string::npos)
      << events[0];
  char status[64];
  std::snprintf(status, sizeof status, "(Hardware Error Status 0x%02X): torque off", f.bits);
  EXPECT_NE(events[0].find(status), std::string::npos) << events[0];
  EXPECT_EQ(rig.torque(2), 0u);
  // Targets for it are ignored; the others move; a reopen-style activation does not revive it.
  (void)rig.driver.set_targets(cmd({"arm_joint1", "arm_joint2"}, {0.4, 0.4}), rig.clock.now());
  (void)rig.cycle_at(t0 + 700ms);
  EXPECT_EQ(rig.goal(1), rig.model(1).position_ticks(0.4));
  EXPECT_NE(rig.goal(2), rig.model(2).position_ticks(0.1 - 0.4));
  std::string m;
  EXPECT_EQ(rig.driver.activate(rig.clock.now(), m), StartResult::Ok) << m;
  EXPECT_EQ(rig.torque(2), 0u);
  EXPECT_EQ(rig.torque(1), 1u);
  // The hardware error status was read once for the alert, not every cycle.
  const uint32_t before = rig.bus.counters(2).requests;
  for (int i = 0; i < 5; ++i) (void)rig.cycle_at(t0 + 800ms + i * 10ms);
  EXPECT_EQ(rig.bus.counters(2).requests - before, 5u);
}

TEST_P(HwDriver, ALostFirstGoalWriteIsRepairedBeforeTheTorqueGoesOn) {
  // Servo 1 rests at 0.4 rad, its goal register still 1.0 rad (a goal from an earlier run; the arm
  // was moved by hand since). The SYNC_WRITE of the first goals is broken on the line: enabling the
  // torque now would jump to 1.0. The goal is read back, found wrong, written again, and only then
  // the torque goes on: the servo stays where it is.
  sim::SimConfig c;
  c.initial_rad = {{1, 0.4}};
  Rig rig(GetParam(), c);
  write_register(rig.servo(1).table(), rig.L().goal_position, rig.model(1).position_ticks(1.0));
  std::string m;
  ASSERT_EQ(rig.driver.configure(m), StartResult::Ok) << m;
  // activate: 3 READs of the present state, (2.0: the goal PWM's SYNC_WRITE,) the goals' SYNC_WRITE.
  rig.port.on_write(GetParam() == Protocol::V1 ? 3 : 4, [&rig] { rig.port.corrupt_next_requests(1); });
  ASSERT_EQ(rig.driver.activate(rig.clock.now(), m), StartResult::Ok) << m;
  EXPECT_EQ(rig.sim.dump(rig.clock.now())["instruction_checksum_errors"], 1);
  EXPECT_EQ(rig.torque(1), 1u);
  EXPECT_NEAR(rig.goal(1), rig.present(1), 1);
  rig.run_for(500ms);
  EXPECT_NEAR(rig.model(1).position_rad(rig.present(1)), 0.4, 2 * rig.model(1).rad_per_tick());
}

TEST_P(HwDriver, AStartUpReadWhoseReplyIsLostIsAskedAgain) {
  // Only PING was retried: one lost reply to any READ after it failed the start-up (issue 16: the
  // 5 % fault-injection bus test was flaky at its start). Every second READ reply of servo 2 is lost.
  Rig rig(GetParam());
  int reads = 0;
  rig.port.late_replies_when([&rig, &reads](std::span<const uint8_t> req, std::span<const uint8_t>) {
    return rig.request_id(req) == 2 && rig.request_code(req) == 0x02 && ++reads % 2 == 1;
  });
  rig.start();
  EXPECT_GE(reads, 8);
  EXPECT_EQ(rig.torque(2), 1u);
  EXPECT_GE(rig.bus.counters(2).timeouts, 4u);
}
