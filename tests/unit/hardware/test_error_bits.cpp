// Every bit of the status error byte.
#include "conbe/hw_dynamixel/error_bits.hpp"
#include "conbe/hw_dynamixel/frame_parser.hpp"

#include <gtest/gtest.h>

using namespace conbe::hw;

TEST(HwErrorBits, EveryBitHasItsName) {
  const char* names[] = {"input_voltage", "angle_limit", "overheating", "range", "checksum", "overload",
                         "instruction"};
  for (unsigned b = 0; b < 7; ++b) {
    const auto byte = static_cast<uint8_t>(1u << b);
    const auto decoded = decode_error_bits(byte);
    ASSERT_EQ(decoded.size(), 1u) << b;
    EXPECT_EQ(decoded[0], names[b]);
    EXPECT_EQ(describe_error_bits(byte), names[b]);
  }
  EXPECT_EQ(describe_error_bits(0), "none");
  EXPECT_EQ(describe_error_bits(0x7F),
            "input_voltage|angle_limit|overheating|range|checksum|overload|instruction");
  EXPECT_EQ(describe_error_bits(0x80), "bit7");
}

TEST(HwErrorBits, Policy) {
  EXPECT_TRUE(needs_torque_off(0x04));
  EXPECT_TRUE(needs_torque_off(0x20));
  EXPECT_FALSE(needs_torque_off(0x01 | 0x02 | 0x08 | 0x10 | 0x40));
  EXPECT_TRUE(worth_retry(0x10));
  EXPECT_TRUE(worth_retry(0x40));
  EXPECT_FALSE(worth_retry(0x01 | 0x02 | 0x04 | 0x08 | 0x20));
}

TEST(HwErrorBits, EveryErrorByteSurvivesTheParser) {
  for (unsigned err = 0; err <= 0x7F; ++err) {
    Bytes s;
    ASSERT_EQ(encode_status(1, static_cast<uint8_t>(err), {}, s), EncodeResult::Ok);
    FrameParser p;
    p.push(s);
    Frame f;
    ASSERT_EQ(p.next(f), ParseResult::Frame) << err;
    EXPECT_EQ(f.code, err);
    for (unsigned b = 0; b < 7; ++b)
      EXPECT_EQ(has(f.code, static_cast<ErrorBit>(1u << b)), ((err >> b) & 1u) != 0);
  }
}
