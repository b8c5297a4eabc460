// conbe-dxl-sim answers like the firmware (issue 16, item 8), and the bus's error paths meet it:
// an undefined instruction and a broken checksum are answered with their error bits (not silence),
// address 44 is read-only, and the angle-limit alarm shutdown drops the torque limit to 0.
#include "conbe/hw_dynamixel/bus.hpp"
#include "conbe/hw_dynamixel/error_bits.hpp"
#include "conbe/hw_dynamixel/status_error2.hpp"
#include "sim_bus.hpp"
#include "sim_transport.hpp"

#include <gtest/gtest.h>

using namespace conbe::hw;

namespace {

std::vector<ServoConfig> two_servos() {
  return parse_servos(conbe::rt::ConfigNode::load_string(R"(
servos:
  - {joint: a, id: 1, model: DX-117}
  - {joint: b, id: 2, model: RX-64}
)",
                                                         "test.yaml")
                          .child("servos"));
}

struct Chain {
  Chain() : sim(two_servos(), config(), clock.now()) {}
  static sim::SimConfig config() {
    sim::SimConfig c;
    c.wire_timing = false;
    return c;
  }
  /// The status frames the chain sends back for `request`.
  std::vector<Frame> ask(const Bytes& request) {
    FrameParser parser;
    for (const sim::Outgoing& o : sim.receive(request, clock.now())) parser.push(o.bytes);
    std::vector<Frame> frames;
    Frame f;
    while (parser.next(f) == ParseResult::Frame) frames.push_back(f);
    return frames;
  }
  ControlTable& table(uint8_t id) { return sim.servo(id == 1 ? 0 : 1).table(); }
  ManualClock clock;
  sim::SimBus sim;
};

/// Any instruction code, encoded as a host would (encode_instruction takes only known ones).
Bytes frame(uint8_t id, uint8_t code, const Bytes& params) {
  Bytes out;
  out.reserve(params.size() + kStatusOverheadBytes);
  for (uint8_t b : {uint8_t{0xFF}, uint8_t{0xFF}, id, static_cast<uint8_t>(params.size() + 2), code}) out.push_back(b);
  for (uint8_t b : params) out.push_back(b);
  out.push_back(checksum(std::span<const uint8_t>(out).subspan(2)));
  return out;
}

}  // namespace

TEST(DxlSimFirmware, AnUndefinedInstructionIsAnsweredWithTheInstructionErrorBit) {
  Chain chain;
  for (uint8_t code : {0x07, 0x08, 0x20}) {
    const auto replies = chain.ask(frame(2, code, {}));
    ASSERT_EQ(replies.size(), 1u) << int(code);
    EXPECT_EQ(replies[0].id, 2);
    EXPECT_EQ(replies[0].code, static_cast<uint8_t>(ErrorBit::Instruction)) << int(code);
    EXPECT_TRUE(replies[0].params.empty());
  }
  EXPECT_TRUE(chain.ask(frame(kBroadcastId, 0x07, {})).empty());  // a broadcast is never answered
}

TEST(DxlSimFirmware, ABrokenChecksumIsAnsweredWithTheChecksumErrorBitAndChangesNothing) {
  Chain chain;
  Bytes write;
  const uint8_t on[] = {1};
  ASSERT_EQ(encode_write(1, reg::kTorqueEnable.address, on, write), EncodeResult::Ok);
  write.back() ^= 0xFF;
  const auto replies = chain.ask(write);
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(replies[0].id, 1);
  EXPECT_EQ(replies[0].code, static_cast<uint8_t>(ErrorBit::Checksum));
  EXPECT_EQ(chain.table(1)[reg::kTorqueEnable.address], 0);
  EXPECT_EQ(chain.sim.dump(chain.clock.now())["instruction_checksum_errors"], 1);
}

TEST(DxlSimFirmware, TheBusRetriesAChecksumErrorReplyAndTheRetryTakesEffect) {
  // conbe's checksum-error retry, exercised against the simulator at last: the first WRITE reaches
  // the servo broken, the servo says so (bit 4), the bus sends it again.
  Chain chain;
  conbe::hw::testing::SimTransport port(chain.sim, chain.clock);
  Bus bus(port, BusOptions{false, 0.0, 2}, chain.clock);
  Reply reply;
  port.corrupt_next_requests(1);
  ASSERT_EQ(bus.write_byte(1, reg::kTorqueEnable.address, 1, reply), TxResult::Ok);
  EXPECT_EQ(reply.error, 0);
  EXPECT_EQ(chain.table(1)[reg::kTorqueEnable.address], 1);
  EXPECT_EQ(bus.counters(1).retries, 1u);
  EXPECT_EQ(bus.counters(1).error_replies, 1u);
  // Broken every time: bounded by max_retries, reported as the servo's error, nothing written.
  port.corrupt_next_requests(3);
  EXPECT_EQ(bus.write_byte(1, reg::kTorqueEnable.address, 0, reply), TxResult::ServoError);
  EXPECT_EQ(chain.table(1)[reg::kTorqueEnable.address], 1);
  EXPECT_EQ(bus.counters(1).retries, 3u);
}

TEST(DxlSimFirmware, RegisteredInstructionAddress44IsReadOnly) {
  Chain chain;
  const auto replies = chain.ask(frame(1, 0x03, {reg::kRegistered.address, 1}));
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(replies[0].code, static_cast<uint8_t>(ErrorBit::Range));
  EXPECT_EQ(chain.table(1)[reg::kRegistered.address], 0);
  // REG_WRITE still sets it, ACTION clears it.
  ASSERT_EQ(chain.ask(frame(1, 0x04, {reg::kLed.address, 1})).size(), 1u);
  EXPECT_EQ(chain.table(1)[reg::kRegistered.address], 1);
  ASSERT_EQ(chain.ask(frame(1, 0x05, {})).size(), 1u);
  EXPECT_EQ(chain.table(1)[reg::kRegistered.address], 0);
  EXPECT_EQ(chain.table(1)[reg::kLed.address], 1);
}

TEST(DxlSimFirmware, AnOutOfLimitGoalWithTheAngleLimitAlarmShutdownDropsTheTorqueLimitToZero) {
  Chain chain;
  write_register(chain.table(1), reg::kCwAngleLimit, 200);
  write_register(chain.table(1), reg::kCcwAngleLimit, 800);
  // Without the angle-limit bit in the alarm shutdown register (factory 36): clamped, torque kept.
  auto replies = chain.ask(frame(1, 0x03, {reg::kGoalPosition.address, lo_byte(900), hi_byte(900)}));
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(replies[0].code, static_cast<uint8_t>(ErrorBit::AngleLimit));
  EXPECT_EQ(read_register(chain.table(1), reg::kGoalPosition), 800);
  EXPECT_EQ(read_register(chain.table(1), reg::kTorqueLimit), 1023);
  // With it: the firmware's alarm shutdown.
  chain.table(1)[reg::kAlarmShutdown.address] |= static_cast<uint8_t>(ErrorBit::AngleLimit);
  replies = chain.ask(frame(1, 0x03, {reg::kGoalPosition.address, lo_byte(900), hi_byte(900)}));
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(replies[0].code, static_cast<uint8_t>(ErrorBit::AngleLimit));
  EXPECT_EQ(read_register(chain.table(1), reg::kTorqueLimit), 0);
  // An in-limit goal is no alarm.
  write_register(chain.table(2), reg::kTorqueLimit, 1023);
  chain.table(2)[reg::kAlarmShutdown.address] |= static_cast<uint8_t>(ErrorBit::AngleLimit);
  replies = chain.ask(frame(2, 0x03, {reg::kGoalPosition.address, lo_byte(600), hi_byte(600)}));
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(replies[0].code, 0);
  EXPECT_EQ(read_register(chain.table(2), reg::kTorqueLimit), 1023);
}

// Protocol 2.0: a broken CRC is answered with error number 3 (CRC) and changes nothing; the bus
// retries it and the retry takes effect.
TEST(DxlSimFirmwareV2, ABrokenCrcIsAnsweredWithTheCrcErrorAndTheBusRetryTakesEffect) {
  ManualClock clock;
  const auto servos = parse_servos(
      conbe::rt::ConfigNode::load_string("servos:\n  - {joint: a, id: 1, model: XM430-W350}\n", "test.yaml").child("servos"));
  sim::SimConfig c;
  c.wire_timing = false;
  c.physics.supply_v = 12.0;
  sim::SimBus sim(servos, c, clock.now());
  Bytes write;
  const uint8_t on[] = {1};
  ASSERT_EQ(p2::encode_write(1, xreg::kLed.address, on, write), EncodeResult::Ok);
  write.back() ^= 0xFF;
  p2::FrameParser2 parser;
  for (const sim::Outgoing& o : sim.receive(write, clock.now())) parser.push(o.bytes);
  Frame f;
  ASSERT_EQ(parser.next(f), ParseResult::Frame);
  EXPECT_EQ(f.id, 1);
  EXPECT_EQ(f.code, static_cast<uint8_t>(p2::StatusError::Crc));
  EXPECT_EQ(sim.servo(0).table()[xreg::kLed.address], 0);

  conbe::hw::testing::SimTransport port(sim, clock);
  Bus bus(port, BusOptions{false, 0.0, 2}, clock, Protocol::V2);
  port.corrupt_next_requests(1);
  Reply reply;
  ASSERT_EQ(bus.write_byte(1, xreg::kLed.address, 1, reply), TxResult::Ok);
  EXPECT_EQ(reply.error, 0);
  EXPECT_EQ(bus.counters(1).retries, 1u);
  EXPECT_EQ(sim.servo(0).table()[xreg::kLed.address], 1);
}
