// Protocol 2.0 against the e-Manual's examples: CRC-16, byte stuffing, PING/READ/WRITE/SYNC, parser.
#include "conbe/hw_dynamixel/protocol2.hpp"

#include <gtest/gtest.h>

using namespace conbe::hw;

TEST(HwProtocol2, PingExample) {
  Bytes out;
  ASSERT_EQ(p2::encode_ping(1, out), EncodeResult::Ok);
  EXPECT_EQ(out, (Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x03, 0x00, 0x01, 0x19, 0x4E}));
}

TEST(HwProtocol2, StatusOfPingExample) {
  Bytes out;
  const uint8_t params[] = {0x06, 0x04, 0x26};  // model 1030, firmware 38
  ASSERT_EQ(p2::encode_status(1, 0, params, out), EncodeResult::Ok);
  EXPECT_EQ(out, (Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x07, 0x00, 0x55, 0x00, 0x06, 0x04, 0x26, 0x65, 0x5D}));
}

TEST(HwProtocol2, ReadAndWriteExamples) {
  Bytes out;
  ASSERT_EQ(p2::encode_read(1, 132, 4, out), EncodeResult::Ok);
  EXPECT_EQ(out, (Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x07, 0x00, 0x02, 0x84, 0x00, 0x04, 0x00, 0x1D, 0x15}));
  const uint8_t goal[] = {0x00, 0x02, 0x00, 0x00};  // 512
  ASSERT_EQ(p2::encode_write(1, 116, goal, out), EncodeResult::Ok);
  EXPECT_EQ(out, (Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x09, 0x00, 0x03, 0x74, 0x00, 0x00, 0x02, 0x00, 0x00, 0xCA, 0x89}));
}

TEST(HwProtocol2, ByteStuffingRoundTrip) {
  const Bytes raw = {0x01, 0xFF, 0xFF, 0xFD, 0x02, 0xFF, 0xFF, 0xFD, 0xFD};
  const Bytes stuffed = p2::stuff(raw);
  EXPECT_EQ(stuffed, (Bytes{0x01, 0xFF, 0xFF, 0xFD, 0xFD, 0x02, 0xFF, 0xFF, 0xFD, 0xFD, 0xFD}));
  EXPECT_EQ(p2::unstuff(stuffed), raw);
}

TEST(HwProtocol2, SyncReadAndSyncWrite) {
  Bytes out;
  const uint8_t ids[] = {1, 2};
  ASSERT_EQ(p2::encode_sync_read(132, 4, ids, out), EncodeResult::Ok);
  EXPECT_EQ(out[4], kBroadcastId);
  EXPECT_EQ(out[7], 0x82);
  std::vector<SyncWriteEntry> e = {{1, {0, 2, 0, 0}}, {2, {0, 2, 0, 0}}};
  ASSERT_EQ(p2::encode_sync_write(116, 4, e, out), EncodeResult::Ok);
  EXPECT_EQ(out[7], 0x83);
  EXPECT_EQ(make_word(out[5], out[6]), 1 + 4 + 2 * 5 + 2);
  std::vector<SyncWriteEntry> bad = {{1, {0, 2}}};
  EXPECT_EQ(p2::encode_sync_write(116, 4, bad, out), EncodeResult::BadLength);
}

TEST(HwProtocol2, ParserResyncsUnstuffsAndDiscardsEcho) {
  p2::FrameParser2 parser;
  Bytes ping;
  ASSERT_EQ(p2::encode_ping(1, ping), EncodeResult::Ok);
  parser.expect_echo(ping);
  const uint8_t data[] = {0xFF, 0xFF, 0xFD, 0x07};  // needs stuffing
  Bytes status;
  ASSERT_EQ(p2::encode_status(1, 0x02, data, status), EncodeResult::Ok);
  Bytes bad = status;
  bad[bad.size() - 1] ^= 0x10;
  parser.push(Bytes{0x00, 0xFF, 0x13});
  parser.push(ping);
  parser.push(bad);
  parser.push(status);
  Frame f;
  int checksum_errors = 0;
  std::vector<Frame> frames;
  for (;;) {
    const ParseResult r = parser.next(f);
    if (r == ParseResult::NeedMore) break;
    if (r == ParseResult::ChecksumError) ++checksum_errors;
    if (r == ParseResult::Frame) frames.push_back(f);
  }
  EXPECT_EQ(checksum_errors, 1);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].id, 1);
  EXPECT_EQ(frames[0].code, 0x02);
  EXPECT_EQ(frames[0].params, (Bytes{0xFF, 0xFF, 0xFD, 0x07}));
  EXPECT_EQ(parser.counters().echoes_discarded, 1u);
}
