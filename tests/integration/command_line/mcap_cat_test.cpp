// conbe-mcap cat names topics as conbe-record --topics does: a name without a leading '/' is under
// /conbe ("features/hand", "features/*"); a topic with no message in the file is an error (exit 1)
// that says where to look, so a script never takes an empty output for a quiet topic.
#include "conbe/mcap/writer.hpp"
#include "conbe/runtime/schema_registry.hpp"
#include "conbe/testing/process.hpp"
#include "conbe/testing/temp_dir.hpp"

#include <FeaturesPubSubTypes.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace {

using conbe::testing::bin;
using conbe::testing::Process;
using ::testing::HasSubstr;
using namespace std::chrono_literals;

/// Two Features messages on /conbe/features/hand (seqs 7 and 8) and one on /conbe/features/head.
std::string write_recording(const conbe::testing::TempDir& dir) {
  const std::string path = dir.file("run.mcap");
  conbe::mcap::Writer w(path, {});
  const auto* schema = conbe::rt::find_schema("conbe_msgs/msg/Features");
  if (!schema) throw std::runtime_error("no Features schema in the registry");
  const uint16_t s = w.add_schema(schema->ros_name, schema->encoding, schema->text);
  const uint16_t hand = w.add_channel(s, "/conbe/features/hand", "cdr", {});
  const uint16_t head = w.add_channel(s, "/conbe/features/head", "cdr", {});
  uint32_t sequence = 0;
  for (const auto& [channel, seq] : std::vector<std::pair<uint16_t, uint64_t>>{{hand, 7}, {head, 7}, {hand, 8}}) {
    conbe_msgs::msg::Features f;
    f.camera(channel == hand ? "hand" : "head");
    f.frame().seq(seq);
    conbe_msgs::msg::FeaturesPubSubType type;
    eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&f)());
    if (!type.serialize(&f, &payload)) throw std::runtime_error("cannot serialize Features");
    const uint64_t t = 1'000'000'000ull + 33'000'000ull * seq;
    w.write_message({channel, sequence++, t, t}, std::span<const uint8_t>(payload.data, payload.length));
  }
  w.close();
  return path;
}

struct Cat {
  int code = -1;
  std::string output;
  long lines = 0;
};

Cat cat(const std::string& file, const std::string& topic) {
  Process p({bin("conbe-mcap"), "cat", file, "--topic", topic, "--json"});
  Cat c;
  c.code = p.wait(30s).value_or(-1);
  c.output = p.output();
  c.lines = static_cast<long>(std::count(c.output.begin(), c.output.end(), '\n'));
  return c;
}

}  // namespace

TEST(McapCat, ARelativeTopicIsUnderConbeAsInConbeRecord) {
  const conbe::testing::TempDir dir;
  const std::string file = write_recording(dir);
  for (const std::string topic : {"features/hand", "/conbe/features/hand"}) {
    const Cat c = cat(file, topic);
    EXPECT_EQ(c.code, 0) << topic << ": " << c.output;
    EXPECT_EQ(c.lines, 2) << topic << ": " << c.output;
    EXPECT_THAT(c.output, HasSubstr("\"topic\":\"/conbe/features/hand\"")) << topic;
    EXPECT_THAT(c.output, HasSubstr("\"seq\":8")) << topic;
    EXPECT_THAT(c.output, ::testing::Not(HasSubstr("/conbe/features/head"))) << topic;
  }
  const Cat all = cat(file, "features/*");
  EXPECT_EQ(all.code, 0) << all.output;
  EXPECT_EQ(all.lines, 3) << all.output;
}

TEST(McapCat, ATopicWithNoMessageIsAnErrorThatSaysWhereToLook) {
  const conbe::testing::TempDir dir;
  const std::string file = write_recording(dir);
  const Cat c = cat(file, "emotion");
  EXPECT_EQ(c.code, 1) << c.output;
  EXPECT_THAT(c.output, HasSubstr("no message on emotion in " + file));
  EXPECT_THAT(c.output, HasSubstr("conbe-mcap info"));
}
