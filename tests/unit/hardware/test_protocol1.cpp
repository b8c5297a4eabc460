// Protocol 1.0 instruction packets against the manual (shared/reference/dynamixel.md).
#include "conbe/hw_dynamixel/protocol1.hpp"

#include <gtest/gtest.h>

using namespace conbe::hw;

TEST(HwProtocol1, WriteOneByte) {
  Bytes out;
  const uint8_t data[] = {0x64};
  ASSERT_EQ(encode_write(1, 0x0C, data, out), EncodeResult::Ok);
  EXPECT_EQ(out, (Bytes{0xFF, 0xFF, 0x01, 0x04, 0x03, 0x0C, 0x64, 0x87}));
}

// The manual's example "FF FF 01 05 03 0C 64 AA DC": LEN 05 means three parameters, so it is a WRITE
// to id 1 of the two bytes 0x64 0xAA at address 0x0C (shared/reference/dynamixel.md calls it "value
// 0x64", which alone would give LEN 04), and DC = ~(01+05+03+0C+64+AA) & FF.
TEST(HwProtocol1, ManualExampleBytesFfFf0105030C64AaDc) {
  Bytes out;
  const uint8_t data[] = {0x64, 0xAA};
  ASSERT_EQ(encode_write(1, 0x0C, data, out), EncodeResult::Ok);
  EXPECT_EQ(out, (Bytes{0xFF, 0xFF, 0x01, 0x05, 0x03, 0x0C, 0x64, 0xAA, 0xDC}));
  const uint8_t body[] = {0x01, 0x05, 0x03, 0x0C, 0x64, 0xAA};
  EXPECT_EQ(checksum(body), 0xDC);
}

TEST(HwProtocol1, Ping) {
  Bytes out;
  ASSERT_EQ(encode_ping(1, out), EncodeResult::Ok);
  EXPECT_EQ(out, (Bytes{0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB}));  // manual's PING example
}

TEST(HwProtocol1, ReadPresentPosition) {
  Bytes out;
  ASSERT_EQ(encode_read(1, 0x24, 2, out), EncodeResult::Ok);  // manual: FF FF 01 04 02 24 02 D2
  EXPECT_EQ(out, (Bytes{0xFF, 0xFF, 0x01, 0x04, 0x02, 0x24, 0x02, 0xD2}));
  EXPECT_EQ(encode_read(1, 0x24, 0, out), EncodeResult::BadLength);
  EXPECT_EQ(encode_read(kBroadcastId, 0x24, 2, out), EncodeResult::BadId);
}

TEST(HwProtocol1, RegWriteAndAction) {
  Bytes out;
  const uint8_t data[] = {0x00, 0x02};
  ASSERT_EQ(encode_reg_write(1, 0x1E, data, out), EncodeResult::Ok);
  EXPECT_EQ(out, (Bytes{0xFF, 0xFF, 0x01, 0x05, 0x04, 0x1E, 0x00, 0x02, 0xD5}));
  ASSERT_EQ(encode_action(kBroadcastId, out), EncodeResult::Ok);
  EXPECT_EQ(out, (Bytes{0xFF, 0xFF, 0xFE, 0x02, 0x05, 0xFA}));  // manual's ACTION example
}

TEST(HwProtocol1, Reset) {
  Bytes out;
  ASSERT_EQ(encode_reset(0, out), EncodeResult::Ok);
  EXPECT_EQ(out, (Bytes{0xFF, 0xFF, 0x00, 0x02, 0x06, 0xF7}));
}

TEST(HwProtocol1, SyncWriteManualExample) {
  // Manual: four servos, goal position + moving speed (address 0x1E, 4 bytes each).
  std::vector<SyncWriteEntry> e = {
      {0, {0x10, 0x00, 0x50, 0x01}},
      {1, {0x20, 0x02, 0x60, 0x03}},
      {2, {0x30, 0x00, 0x70, 0x01}},
      {3, {0x20, 0x02, 0x80, 0x03}},
  };
  Bytes out;
  ASSERT_EQ(encode_sync_write(0x1E, 4, e, out), EncodeResult::Ok);
  const Bytes expected = {0xFF, 0xFF, 0xFE, 0x18, 0x83, 0x1E, 0x04, 0x00, 0x10, 0x00, 0x50, 0x01, 0x01,
                          0x20, 0x02, 0x60, 0x03, 0x02, 0x30, 0x00, 0x70, 0x01, 0x03, 0x20, 0x02, 0x80,
                          0x03, 0x12};
  EXPECT_EQ(out, expected);
  EXPECT_EQ(out[3], (4 + 1) * 4 + 4);  // LEN = (L + 1) * N + 4
}

TEST(HwProtocol1, SyncWriteNineGoalPositionsIs35Bytes) {
  std::vector<SyncWriteEntry> e;
  for (uint8_t id = 1; id <= 9; ++id) e.push_back({id, {0x00, 0x02}});
  Bytes out;
  ASSERT_EQ(encode_sync_write(30, 2, e, out), EncodeResult::Ok);
  EXPECT_EQ(out.size(), 35u);  // the reference's 350 us at 1 Mbps
}

TEST(HwProtocol1, SyncWriteRejectsBadEntries) {
  Bytes out;
  std::vector<SyncWriteEntry> wrong_size = {{1, {0x00}}};
  EXPECT_EQ(encode_sync_write(30, 2, wrong_size, out), EncodeResult::BadLength);
  std::vector<SyncWriteEntry> broadcast = {{kBroadcastId, {0x00, 0x00}}};
  EXPECT_EQ(encode_sync_write(30, 2, broadcast, out), EncodeResult::BadId);
  EXPECT_EQ(encode_sync_write(30, 2, {}, out), EncodeResult::BadLength);
  std::vector<SyncWriteEntry> too_many(100, SyncWriteEntry{1, {0, 0}});
  EXPECT_EQ(encode_sync_write(30, 2, too_many, out), EncodeResult::TooManyParams);
}

TEST(HwProtocol1, WriteRejectsBadIdAndSize) {
  Bytes out;
  const uint8_t one[] = {1};
  EXPECT_EQ(encode_write(0xFF, 3, one, out), EncodeResult::BadId);
  EXPECT_EQ(encode_write(1, 3, {}, out), EncodeResult::BadLength);
  std::vector<uint8_t> big(kMaxParams, 0);
  EXPECT_EQ(encode_write(1, 3, big, out), EncodeResult::TooManyParams);
}

TEST(HwProtocol1, StatusPacket) {
  Bytes out;
  const uint8_t params[] = {0x20, 0x00};
  ASSERT_EQ(encode_status(1, 0, params, out), EncodeResult::Ok);  // manual: FF FF 01 04 00 20 00 DA
  EXPECT_EQ(out, (Bytes{0xFF, 0xFF, 0x01, 0x04, 0x00, 0x20, 0x00, 0xDA}));
}

TEST(HwProtocol1, KnownInstructions) {
  for (uint8_t c : {0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x83}) EXPECT_TRUE(is_known_instruction(c)) << int(c);
  for (uint8_t c : {0x00, 0x07, 0x82, 0x92, 0x55}) EXPECT_FALSE(is_known_instruction(c)) << int(c);
}
