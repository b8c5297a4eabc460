// The Foxglove WebSocket protocol logic of conbe-bridge, without sockets or DDS: what each client
// is sent for what it asks, what the graph does, and what samples arrive.
#include "conbe/bridge/bridge.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <optional>
#include <vector>

namespace cb = conbe::bridge;
using nlohmann::json;

namespace {

const char* kEmotionDds = "conbe_msgs::msg::dds_::EmotionState_";
const char* kKeyValueDds = "diagnostic_msgs::msg::dds_::KeyValue_";

std::optional<cb::SchemaText> lookup(const std::string& name) {
  if (name == kEmotionDds || name == "conbe_msgs/msg/EmotionState")
    return cb::SchemaText{"conbe_msgs/msg/EmotionState", kEmotionDds, "conbe_msgs/FrameRef frame\nfloat64[6] probabilities\n"};
  if (name == kKeyValueDds || name == "diagnostic_msgs/msg/KeyValue")
    return cb::SchemaText{"diagnostic_msgs/msg/KeyValue", kKeyValueDds, "string key\nstring value\n"};
  return std::nullopt;
}

const cb::PublishedTopic kEmotion{"rt/conbe/emotion", kEmotionDds, true, true};
const cb::PublishedTopic kKeyValue{"rt/conbe/kv", kKeyValueDds, true, false};

/// A CDR sample whose stamp (the first 8 bytes after the header) is `sec` s.
std::vector<uint8_t> sample(int32_t sec, uint8_t tag = 0) {
  std::vector<uint8_t> s{0, 1, 0, 0};
  for (int i = 0; i < 4; ++i) s.push_back(static_cast<uint8_t>((sec >> (8 * i)) & 0xff));
  for (int i = 0; i < 4; ++i) s.push_back(0);
  s.push_back(tag);
  return s;
}

struct Drained {
  std::vector<json> texts;
  std::vector<std::string> data;   // message data frames
  std::vector<uint64_t> times_ns;  // time frames
};

Drained drain(cb::Bridge& b, cb::ClientId c) {
  Drained d;
  while (auto out = b.next(c)) {
    if (!out->binary) {
      d.texts.push_back(json::parse(out->data));
    } else if (static_cast<uint8_t>(out->data[0]) == 0x02) {
      uint64_t v = 0;
      for (int i = 0; i < 8; ++i) v |= static_cast<uint64_t>(static_cast<uint8_t>(out->data[1 + i])) << (8 * i);
      d.times_ns.push_back(v);
    } else {
      d.data.push_back(out->bytes());
    }
  }
  return d;
}

std::vector<json> of_op(const Drained& d, const std::string& op) {
  std::vector<json> out;
  for (const auto& j : d.texts)
    if (j["op"] == op) out.push_back(j);
  return out;
}

uint32_t sub_id_of(const std::string& frame) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(static_cast<uint8_t>(frame[1 + i])) << (8 * i);
  return v;
}
uint64_t log_time_of(const std::string& frame) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<uint64_t>(static_cast<uint8_t>(frame[5 + i])) << (8 * i);
  return v;
}

void subscribe(cb::Bridge& b, cb::ClientId c, uint32_t sub, uint32_t channel) {
  b.on_text(c, json{{"op", "subscribe"}, {"subscriptions", {{{"id", sub}, {"channelId", channel}}}}}.dump());
}

}  // namespace

TEST(Bridge, NewClientGetsServerInfoThenTheAdvertiseOfEveryChannel) {
  cb::Bridge b({}, &lookup);
  b.on_graph({kEmotion, kKeyValue, {"rt/conbe/unknown", "x::Y_", true, false}, {"ros_discovery_info", kKeyValueDds, true, false}});
  const auto c = b.connect();
  const auto d = drain(b, c);
  ASSERT_GE(d.texts.size(), 2u);
  EXPECT_EQ(d.texts[0]["op"], "serverInfo");
  EXPECT_EQ(d.texts[0]["capabilities"], json::array({"time", "parameters"}));  // no clientPublish by default
  EXPECT_FALSE(d.texts[0].contains("supportedEncodings"));
  EXPECT_EQ(d.texts[1]["op"], "advertise");
  const auto& channels = d.texts[1]["channels"];
  ASSERT_EQ(channels.size(), 2u);  // unknown type and non-ROS topic not advertised
  EXPECT_EQ(channels[0]["topic"], "/conbe/emotion");
  EXPECT_EQ(channels[0]["encoding"], "cdr");
  EXPECT_EQ(channels[0]["schemaEncoding"], "ros2msg");
  EXPECT_EQ(channels[0]["schemaName"], "conbe_msgs/msg/EmotionState");
  EXPECT_EQ(channels[0]["schema"], "conbe_msgs/FrameRef frame\nfloat64[6] probabilities\n");
}

TEST(Bridge, AdvertiseEvenWithNoChannel) {
  cb::Bridge b({}, &lookup);
  const auto d = drain(b, b.connect());
  ASSERT_EQ(of_op(d, "advertise").size(), 1u);
  EXPECT_TRUE(of_op(d, "advertise")[0]["channels"].empty());
}

TEST(Bridge, FollowsTheGraph_GoneChannelsUnadvertisedAndTheirSubscriptionsEnd_SameIdWhenBack) {
  cb::Bridge b({}, &lookup);
  const auto c = b.connect();
  b.on_graph({kEmotion});
  const uint32_t id = drain(b, c).texts.back()["channels"][0]["id"];
  subscribe(b, c, 1, id);
  EXPECT_EQ(b.subscribed_channels().count(id), 1u);
  const auto removed = b.on_graph({});
  EXPECT_EQ(removed.removed, std::vector<uint32_t>{id});
  const auto d = drain(b, c);
  ASSERT_EQ(of_op(d, "unadvertise").size(), 1u);
  EXPECT_EQ(of_op(d, "unadvertise")[0]["channelIds"], json::array({id}));
  EXPECT_TRUE(b.subscribed_channels().empty());
  b.on_sample(id, sample(1));
  EXPECT_TRUE(drain(b, c).data.empty());
  b.on_graph({kEmotion});
  const auto back = of_op(drain(b, c), "advertise");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0]["channels"][0]["id"], id);
}

TEST(Bridge, AChannelsLastSamplesGoOutBeforeItsUnadvertise) {
  cb::Bridge b({}, &lookup);
  b.on_graph({kEmotion});
  const auto c = b.connect();
  drain(b, c);
  subscribe(b, c, 1, 1);
  b.on_sample(1, sample(3));
  b.on_graph({});  // the robot stopped right after its last frame
  std::vector<std::string> order;
  while (auto out = b.next(c)) order.push_back(out->binary ? std::to_string(static_cast<int>(out->data[0])) : json::parse(out->data)["op"].get<std::string>());
  EXPECT_EQ(order, (std::vector<std::string>{"2", "1", "unadvertise"}));  // time, the data, then unadvertise
}

TEST(Bridge, SamplesGoToSubscribersOnlyWithTheirFrameStampAndTimeFollowsTheFrames) {
  cb::Bridge b({}, &lookup);
  b.on_graph({kEmotion, kKeyValue});
  const auto a = b.connect(), other = b.connect();
  drain(b, a);
  drain(b, other);
  subscribe(b, a, 7, 1);
  b.on_sample(1, sample(3));
  b.on_sample(2, sample(0));  // no stamp field: log time = the newest frame time
  const auto d = drain(b, a);
  ASSERT_EQ(d.data.size(), 1u);
  EXPECT_EQ(sub_id_of(d.data[0]), 7u);
  EXPECT_EQ(log_time_of(d.data[0]), 3'000'000'000ull);
  EXPECT_EQ(d.data[0].substr(13), std::string(reinterpret_cast<const char*>(sample(3).data()), sample(3).size()));
  EXPECT_EQ(d.times_ns, std::vector<uint64_t>{3'000'000'000ull});
  const auto o = drain(b, other);
  EXPECT_TRUE(o.data.empty());  // not subscribed
  EXPECT_EQ(o.times_ns, std::vector<uint64_t>{3'000'000'000ull});
  subscribe(b, a, 8, 2);
  b.on_sample(1, sample(4));
  b.on_sample(2, sample(0));
  const auto kv = drain(b, a);
  ASSERT_EQ(kv.data.size(), 2u);
  EXPECT_EQ(kv.times_ns, std::vector<uint64_t>{4'000'000'000ull});  // only the newest time waits
  EXPECT_EQ(sub_id_of(kv.data[1]), 8u);
  EXPECT_EQ(log_time_of(kv.data[1]), 4'000'000'000ull);
}

TEST(Bridge, TimeIgnoresALaggingTopicButFollowsAStreamThatStartsAgain) {
  cb::Bridge b({}, &lookup);
  const cb::PublishedTopic late{"rt/conbe/late", kEmotionDds, true, false};
  b.on_graph({kEmotion, late});
  const auto c = b.connect();
  drain(b, c);
  b.on_sample(1, sample(10));
  b.on_sample(2, sample(3));  // seven seconds behind, its own first: no time message
  b.on_sample(2, sample(4));
  EXPECT_EQ(drain(b, c).times_ns, std::vector<uint64_t>{10'000'000'000ull});
  b.on_sample(1, sample(9));  // a second back (frames of two cameras interleave): no restart
  EXPECT_TRUE(drain(b, c).times_ns.empty());
  b.on_sample(1, sample(1));  // the cameras' channel went back for good: a new run
  EXPECT_EQ(drain(b, c).times_ns, std::vector<uint64_t>{1'000'000'000ull});
}

TEST(Bridge, LatchedChannelsLastSampleOnSubscribe) {
  cb::Bridge b({}, &lookup);
  b.on_graph({kEmotion, kKeyValue});
  b.on_sample(1, sample(4, 1));
  b.on_sample(1, sample(5, 2));
  b.on_sample(2, sample(5));  // not latched: nothing kept
  const auto c = b.connect();
  drain(b, c);
  subscribe(b, c, 1, 1);
  subscribe(b, c, 2, 2);
  const auto d = drain(b, c);
  ASSERT_EQ(d.data.size(), 1u);
  EXPECT_EQ(static_cast<uint8_t>(d.data[0].back()), 2);
  EXPECT_EQ(log_time_of(d.data[0]), 5'000'000'000ull);
}

TEST(Bridge, SlowClientLosesItsOldestCountedAndReported_TheOtherGetsEverything) {
  cb::BridgeOptions options;
  options.queue.data_messages = 4;
  cb::Bridge b(options, &lookup);
  b.on_graph({kEmotion});
  const auto stalled = b.connect(), reader = b.connect();
  drain(b, stalled);
  drain(b, reader);
  subscribe(b, stalled, 1, 1);
  subscribe(b, reader, 1, 1);
  drain(b, stalled);
  drain(b, reader);
  size_t read = 0;
  for (int i = 0; i < 100; ++i) {
    b.on_sample(1, sample(10 + i));
    read += drain(b, reader).data.size();
  }
  EXPECT_EQ(read, 100u);
  EXPECT_EQ(b.stats(reader)->dropped, 0u);
  EXPECT_EQ(b.stats(stalled)->dropped, 96u);
  b.report_drops();
  b.report_drops();  // nothing new: no second report
  const auto d = drain(b, stalled);
  const auto statuses = of_op(d, "status");
  ASSERT_EQ(statuses.size(), 1u);
  EXPECT_EQ(statuses[0]["level"], 1);
  EXPECT_EQ(statuses[0]["id"], "dropped");
  EXPECT_NE(statuses[0]["message"].get<std::string>().find("96"), std::string::npos);
  ASSERT_EQ(d.data.size(), 4u);  // the newest four
  EXPECT_EQ(log_time_of(d.data.back()), 109'000'000'000ull);
  EXPECT_TRUE(of_op(drain(b, reader), "status").empty());
}

TEST(Bridge, BadRequestsGetAStatusAndChangeNothing) {
  cb::Bridge b({}, &lookup);
  b.on_graph({kEmotion});
  const auto c = b.connect();
  drain(b, c);
  const std::vector<std::string> bad = {
      "{not json", "[1,2]", R"({"op": 3})", R"({"no_op": "subscribe"})", R"({"op": "subscribe"})",
      R"({"op": "subscribe", "subscriptions": [{"id": 1, "channelId": 999}]})",
      R"({"op": "subscribe", "subscriptions": [{"id": -1, "channelId": 1}]})",
      R"({"op": "subscribe", "subscriptions": [{"id": 1.5, "channelId": 1}]})",
      R"({"op": "subscribe", "subscriptions": [{"id": 4294967296, "channelId": 1}]})",
      R"({"op": "subscribe", "subscriptions": ["x"]})", R"({"op": "unsubscribe", "subscriptionIds": [5]})",
      R"({"op": "setParameters", "parameters": []})", R"({"op": "fetchAsset", "uri": "x", "requestId": 1})",
      R"({"op": "getParameters", "parameterNames": [1]})", std::string("{\"op\": \"\xff\xfe\"}"), ""};
  for (const auto& text : bad) {
    const auto reply = b.on_text(c, text);
    EXPECT_FALSE(reply.close) << text;
    const auto d = drain(b, c);
    ASSERT_EQ(d.texts.size(), 1u) << text;
    EXPECT_EQ(d.texts[0]["op"], "status") << text;
    EXPECT_EQ(d.texts[0]["level"], 2) << text;
  }
  EXPECT_TRUE(b.subscribed_channels().empty());
  // A subscription id in use, a channel subscribed twice.
  subscribe(b, c, 1, 1);
  subscribe(b, c, 1, 1);
  subscribe(b, c, 2, 1);
  EXPECT_EQ(of_op(drain(b, c), "status").size(), 2u);
  EXPECT_EQ(b.stats(c)->subscriptions, 1u);
  // Binary: unknown opcode, a service call, client data while publishing is off.
  for (const std::string& frame : {std::string("\x09", 1), std::string("\x02\0\0\0\0", 5), std::string("\x01\1\0\0\0\0\1\0\0", 9), std::string()}) {
    const auto reply = b.on_binary(c, frame);
    EXPECT_TRUE(reply.publish.empty());
    EXPECT_EQ(of_op(drain(b, c), "status").size(), 1u);
  }
}

TEST(Bridge, AClientThatNeverReadsItsAnswersIsClosed) {
  cb::BridgeOptions options;
  options.queue.control_messages = 8;
  cb::Bridge b(options, &lookup);
  const auto c = b.connect();  // serverInfo + advertise: 2 queued
  bool closed = false;
  for (int i = 0; i < 20 && !closed; ++i) closed = b.on_text(c, "garbage").close;
  EXPECT_TRUE(closed);
}

TEST(Bridge, ClientPublishRefusedByDefault) {
  cb::Bridge b({}, &lookup);
  const auto c = b.connect();
  drain(b, c);
  b.on_text(c, R"({"op": "advertise", "channels": [{"id": 1, "topic": "/conbe/emotion", "encoding": "cdr", "schemaName": "conbe_msgs/msg/EmotionState"}]})");
  const auto s = of_op(drain(b, c), "status");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NE(s[0]["message"].get<std::string>().find("client_publish:=true"), std::string::npos);
  EXPECT_TRUE(b.on_binary(c, std::string("\x01\1\0\0\0\0\1\0\0", 9)).publish.empty());
}

TEST(Bridge, ClientPublishWithTheFlag) {
  cb::BridgeOptions options;
  options.client_publish = true;
  cb::Bridge b(options, &lookup);
  const auto c = b.connect();
  const auto info = drain(b, c).texts[0];
  EXPECT_EQ(info["capabilities"], json::array({"time", "parameters", "clientPublish"}));
  EXPECT_EQ(info["supportedEncodings"], json::array({"cdr"}));
  b.on_text(c, R"({"op": "advertise", "channels": [{"id": 3, "topic": "/conbe/emotion", "encoding": "cdr", "schemaName": "conbe_msgs/msg/EmotionState"},
                                                    {"id": 4, "topic": "/x", "encoding": "json", "schemaName": "conbe_msgs/msg/EmotionState"},
                                                    {"id": 5, "topic": "/y", "encoding": "cdr", "schemaName": "no/msg/Such"}]})");
  EXPECT_EQ(of_op(drain(b, c), "status").size(), 2u);
  const auto reply = b.on_binary(c, std::string("\x01\3\0\0\0\0\1\0\0\x2a", 10));
  ASSERT_EQ(reply.publish.size(), 1u);
  EXPECT_EQ(reply.publish[0].dds_topic, "rt/conbe/emotion");
  EXPECT_EQ(reply.publish[0].dds_type, kEmotionDds);
  EXPECT_EQ(reply.publish[0].cdr, (std::vector<uint8_t>{0, 1, 0, 0, 0x2a}));
  EXPECT_TRUE(b.on_binary(c, std::string("\x01\4\0\0\0\0\1\0\0", 9)).publish.empty());  // refused channel
  b.on_text(c, R"({"op": "unadvertise", "channelIds": [3]})");
  EXPECT_TRUE(b.on_binary(c, std::string("\x01\3\0\0\0\0\1\0\0", 9)).publish.empty());
}

TEST(Bridge, GetParametersAllOrByNameWithTheRequestId) {
  cb::Bridge b({}, &lookup);
  b.set_parameters("emotion", {{"/emotion/policy", "argmax"}, {"/emotion/gain", 0.5}});
  const auto c = b.connect();
  drain(b, c);
  b.on_text(c, R"({"op": "getParameters", "parameterNames": [], "id": "r1"})");
  b.on_text(c, R"({"op": "getParameters", "parameterNames": ["/emotion/gain"]})");
  const auto values = of_op(drain(b, c), "parameterValues");
  ASSERT_EQ(values.size(), 2u);
  EXPECT_EQ(values[0]["id"], "r1");
  EXPECT_EQ(values[0]["parameters"].size(), 2u);
  EXPECT_FALSE(values[1].contains("id"));
  ASSERT_EQ(values[1]["parameters"].size(), 1u);
  EXPECT_EQ(values[1]["parameters"][0]["value"], 0.5);
}

TEST(Bridge, LatestOnlySubscriptionKeepsTheNewestWaitingFrame_DecimationCountedApartFromDrops) {
  cb::BridgeOptions options;
  options.queue.data_messages = 4;
  cb::Bridge b(options, &lookup);
  b.on_graph({kEmotion, kKeyValue});
  const auto c = b.connect();
  drain(b, c);
  // Channel 1 (emotion) newest only, channel 2 (kv) every frame.
  b.on_text(c, json{{"op", "subscribe"},
                    {"subscriptions", {{{"id", 1}, {"channelId", 1}, {"latestOnly", true}}, {{"id", 2}, {"channelId", 2}}}}}.dump());
  drain(b, c);
  for (int i = 0; i < 50; ++i) b.on_sample(1, sample(10 + i, 1));
  b.on_sample(2, sample(70, 2));
  b.on_sample(2, sample(71, 2));
  b.on_sample(1, sample(80, 1));
  const auto stats = b.stats(c);
  EXPECT_EQ(stats->dropped, 0u);
  EXPECT_EQ(stats->decimated, 50u);
  b.report_drops();
  const auto d = drain(b, c);
  // The kv frames in order, then the newest emotion (moved behind them: time order kept).
  ASSERT_EQ(d.data.size(), 3u);
  EXPECT_EQ(sub_id_of(d.data[0]), 2u);
  EXPECT_EQ(sub_id_of(d.data[1]), 2u);
  EXPECT_EQ(sub_id_of(d.data[2]), 1u);
  EXPECT_EQ(log_time_of(d.data[2]), 80'000'000'000ull);
  const auto statuses = of_op(d, "status");
  ASSERT_EQ(statuses.size(), 1u);
  EXPECT_EQ(statuses[0]["level"], 0);
  EXPECT_EQ(statuses[0]["id"], "decimated");
  EXPECT_NE(statuses[0]["message"].get<std::string>().find("50"), std::string::npos);
  // Once sent, the next frame waits again (no decimation). A full queue still drops its oldest frames,
  // the latest-only one among them: that is loss.
  b.on_sample(1, sample(81, 1));
  for (int i = 0; i < 6; ++i) b.on_sample(2, sample(90 + i, 2));
  EXPECT_EQ(b.stats(c)->decimated, 50u);
  EXPECT_EQ(b.stats(c)->dropped, 3u);
  const auto e = drain(b, c);
  ASSERT_EQ(e.data.size(), 4u);
  for (const auto& f : e.data) EXPECT_EQ(sub_id_of(f), 2u);
  EXPECT_EQ(static_cast<uint8_t>(e.data.back()[13 + 4]), 95) << "the newest kv frame (its stamp's low byte) last";
}

TEST(Bridge, LatestOnlyMustBeABoolean) {
  cb::Bridge b({}, &lookup);
  b.on_graph({kEmotion});
  const auto c = b.connect();
  drain(b, c);
  b.on_text(c, json{{"op", "subscribe"}, {"subscriptions", {{{"id", 1}, {"channelId", 1}, {"latestOnly", "yes"}}}}}.dump());
  const auto statuses = of_op(drain(b, c), "status");
  ASSERT_EQ(statuses.size(), 1u);
  EXPECT_NE(statuses[0]["message"].get<std::string>().find("latestOnly"), std::string::npos);
  b.on_sample(1, sample(10));
  EXPECT_TRUE(drain(b, c).data.empty()) << "not subscribed";
}
