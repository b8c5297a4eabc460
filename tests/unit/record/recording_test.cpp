#include "conbe/mcap/reader.hpp"
#include "conbe/record/recording.hpp"
#include "conbe/record/run_metadata.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

using namespace conbe::record;

namespace {
std::string temp_file(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("conbe_record_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}
}  // namespace

TEST(Recording, OfferedMessagesReachTheFileInOrder) {
  const auto path = temp_file("offered.mcap");
  {
    Recording r(path, {});
    const uint16_t a = r.add_channel("/a", "builtin_interfaces/msg/Time", "int32 sec\nuint32 nanosec\n", {});
    const uint16_t b = r.add_channel("/b", "builtin_interfaces/msg/Time", "int32 sec\nuint32 nanosec\n", {});
    for (uint64_t i = 0; i < 1000; ++i) EXPECT_TRUE(r.offer(i % 2 ? a : b, i + 1, i, std::vector<uint8_t>(16, static_cast<uint8_t>(i))));
    r.finish();
    const auto p = r.progress();
    EXPECT_EQ(p.messages, 1000u);
    EXPECT_EQ(p.dropped, 0u);
    EXPECT_EQ(p.per_topic.at("/a"), 500u);
    EXPECT_FALSE(r.offer(a, 1, 1, {}));  // after finish: refused, never written to a closed file
  }
  const auto reader = conbe::mcap::Reader::open(path);
  uint64_t next = 1;
  std::map<std::string, uint32_t> sequence;
  const auto scan = reader.scan([&](const conbe::mcap::MessageView& m) {
    EXPECT_EQ(m.header.log_time_ns, next++);
    EXPECT_EQ(m.header.sequence, sequence[m.channel.topic]++);
  });
  EXPECT_TRUE(scan.complete);
  EXPECT_EQ(scan.schemas.size(), 1u);  // one schema for both channels of that type
}

TEST(Recording, AFullQueueDropsAndCountsInsteadOfWaiting) {
  RecordingOptions o;
  o.queue_bytes = 1000;
  Recording r(temp_file("drops.mcap"), o);
  const uint16_t a = r.add_channel("/a", "builtin_interfaces/msg/Time", "int32 sec\nuint32 nanosec\n", {});
  EXPECT_FALSE(r.offer(a, 1, 1, std::vector<uint8_t>(2000, 0)));  // larger than the whole queue
  r.finish();
  EXPECT_EQ(r.progress().dropped, 1u);
  EXPECT_EQ(r.progress().messages, 0u);
}

TEST(RunMetadata, TheLaunchFileAndItsComponentsParameters) {
  const auto dir = std::filesystem::path(temp_file("launch"));
  std::filesystem::create_directories(dir / "config");
  std::ofstream(dir / "config" / "a.yaml") << "gain: 2\n";
  std::ofstream(dir / "robot.yaml") << "components:\n  - name: a\n    executable: conbe-a\n    params: config/a.yaml\n"
                                       "    overrides: [\"x:=1\"]\n  - name: b\n    executable: conbe-b\n";
  const auto md = launch_metadata((dir / "robot.yaml").string());
  ASSERT_EQ(md.size(), 2u);
  EXPECT_EQ(md[0].name, "launch");
  EXPECT_NE(md[0].metadata.at("text").find("conbe-a"), std::string::npos);
  EXPECT_NE(md[1].metadata.at("a").find("gain: 2"), std::string::npos);
  EXPECT_NE(md[1].metadata.at("a").find("x:=1"), std::string::npos);
  EXPECT_EQ(md[1].metadata.at("b"), "# defaults\n");
  EXPECT_THROW(launch_metadata((dir / "missing.yaml").string()), std::runtime_error);
  EXPECT_FALSE(run_metadata("v", 1).metadata.at("host").empty());
}
