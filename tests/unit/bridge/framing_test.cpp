// The binary frames, the frame stamp read from CDR, the per-client queue (foxglove.websocket.v1,
// docs/spec.md of foxglove/ws-protocol).
#include "conbe/bridge/client_queue.hpp"
#include "conbe/bridge/frame_stamp.hpp"
#include "conbe/bridge/framing.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace cb = conbe::bridge;

TEST(Framing, MessageDataIsOpcodeSubscriptionLogTimeThenPayloadLittleEndian) {
  const std::vector<uint8_t> payload{0, 1, 0, 0, 0xaa};
  const std::string f = cb::message_data_frame(0x01020304, 0x1122334455667788ull, payload);
  ASSERT_EQ(f.size(), 1u + 4 + 8 + payload.size());
  EXPECT_EQ(static_cast<uint8_t>(f[0]), 0x01);
  EXPECT_EQ(static_cast<uint8_t>(f[1]), 0x04);
  EXPECT_EQ(static_cast<uint8_t>(f[4]), 0x01);
  EXPECT_EQ(static_cast<uint8_t>(f[5]), 0x88);
  EXPECT_EQ(static_cast<uint8_t>(f[12]), 0x11);
  EXPECT_EQ(static_cast<uint8_t>(f[17]), 0xaa);
}

TEST(Framing, TimeIsOpcodeTwoAndNanoseconds) {
  const std::string f = cb::time_frame(1'500'000'000ull);
  ASSERT_EQ(f.size(), 9u);
  EXPECT_EQ(static_cast<uint8_t>(f[0]), 0x02);
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<uint64_t>(static_cast<uint8_t>(f[1 + i])) << (8 * i);
  EXPECT_EQ(v, 1'500'000'000ull);
}

TEST(Framing, ClientMessageDataParsedAndShortOnesRefused) {
  const std::string ok{"\x01\x07\x00\x00\x00\x00\x01\x00\x00", 9};
  const auto m = cb::parse_client_message_data(ok);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->channel_id, 7u);
  EXPECT_EQ(m->payload.size(), 4u);
  EXPECT_FALSE(cb::parse_client_message_data(std::string{"\x01\x07\x00", 3}));
  EXPECT_FALSE(cb::parse_client_message_data(std::string{"\x02\x07\x00\x00\x00", 5}));
  EXPECT_FALSE(cb::parse_client_message_data(""));
}

TEST(FrameStamp, FirstFieldDecidesTheKind) {
  EXPECT_EQ(cb::stamp_field("# comment\nconbe_msgs/FrameRef frame\nfloat64 value\n"), cb::StampField::FrameRef);
  EXPECT_EQ(cb::stamp_field("std_msgs/Header header\nstring[] name\n"), cb::StampField::Header);
  EXPECT_EQ(cb::stamp_field("byte OK=0\nstd_msgs/Header header\n"), cb::StampField::Header);
  EXPECT_EQ(cb::stamp_field("string key\nstring value\n"), cb::StampField::None);
  EXPECT_EQ(cb::stamp_field("====\nMSG: x/Y\nstd_msgs/Header header\n"), cb::StampField::None);
}

TEST(FrameStamp, ReadsTheStampInEitherByteOrderAndRefusesGarbage) {
  // sec 2, nanosec 500000000 (0x1dcd6500)
  const std::vector<uint8_t> le{0, 1, 0, 0, 2, 0, 0, 0, 0x00, 0x65, 0xcd, 0x1d};
  const std::vector<uint8_t> be{0, 0, 0, 0, 0, 0, 0, 2, 0x1d, 0xcd, 0x65, 0x00};
  EXPECT_EQ(cb::read_stamp_ns(le), 2'500'000'000ull);
  EXPECT_EQ(cb::read_stamp_ns(be), 2'500'000'000ull);
  EXPECT_FALSE(cb::read_stamp_ns(std::vector<uint8_t>{0, 1, 0, 0, 2, 0}));                        // short
  EXPECT_FALSE(cb::read_stamp_ns(std::vector<uint8_t>{0, 3, 0, 0, 2, 0, 0, 0, 0, 0, 0, 0}));      // PL_CDR
  EXPECT_FALSE(cb::read_stamp_ns(std::vector<uint8_t>{0, 1, 0, 0, 0xff, 0xff, 0xff, 0xff, 0, 0, 0, 0}));  // negative
  EXPECT_FALSE(cb::read_stamp_ns(std::vector<uint8_t>{0, 1, 0, 0, 1, 0, 0, 0, 0xff, 0xff, 0xff, 0xff}));  // ns >= 1e9
}

TEST(ClientQueue, FullDataQueueDropsTheOldestAndCountsThem) {
  cb::ClientQueue q({/*data_messages=*/3, /*data_bytes=*/1000, /*control_messages=*/10});
  for (int i = 0; i < 10; ++i) q.push_data(std::string(1, static_cast<char>('0' + i)));
  EXPECT_EQ(q.dropped(), 7u);
  EXPECT_EQ(q.data_messages(), 3u);
  EXPECT_EQ(q.pop()->data, "7");
  EXPECT_EQ(q.pop()->data, "8");
  EXPECT_EQ(q.pop()->data, "9");
  EXPECT_FALSE(q.pop());
}

TEST(ClientQueue, ByteBoundDropsToo_ButTheNewestAlwaysStays) {
  cb::ClientQueue q({100, 10, 10});
  q.push_data(std::string(6, 'a'));
  q.push_data(std::string(6, 'b'));  // 12 bytes > 10: 'a' goes
  EXPECT_EQ(q.dropped(), 1u);
  q.push_data(std::string(50, 'c'));  // alone over the bound: kept (it is the newest)
  EXPECT_EQ(q.dropped(), 2u);
  EXPECT_EQ(q.pop()->data, std::string(50, 'c'));
  EXPECT_EQ(q.data_bytes(), 0u);
}

TEST(ClientQueue, NewestTimeFirstThenControlAndDataInOrder_ControlNeverDroppedButBounded) {
  cb::ClientQueue q({2, 1000, 2});
  q.push_data("d1");
  q.push_time("t1");
  q.push_time("t2");
  EXPECT_TRUE(q.push_control("c1"));  // e.g. the unadvertise of d1's channel: after d1
  q.push_data("d2");
  q.push_data("d3");  // over 2 data: d1 goes, c1 stays
  EXPECT_TRUE(q.push_control("c2"));
  EXPECT_FALSE(q.push_control("c3"));  // over the limit: the caller closes the connection
  EXPECT_EQ(q.dropped(), 1u);
  std::vector<std::string> order;
  while (auto out = q.pop()) order.push_back(out->data + (out->binary ? "b" : "t"));
  EXPECT_EQ(order, (std::vector<std::string>{"t2b", "c1t", "d2b", "d3b", "c2t"}));
  EXPECT_TRUE(q.empty());
}
