// A writer that dies loses only its unfinished chunk; recover() rewrites the rest with a summary.
#include "conbe/mcap/reader.hpp"
#include "conbe/mcap/recover.hpp"
#include "mcap_test_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>

using namespace conbe::mcap;
using namespace conbe::mcap::test;

namespace {

/// A recording cut as a SIGKILL leaves it: `flushed` messages in whole chunks, then part of a chunk.
std::string killed_file(int flushed, uint64_t& whole_chunks_end) {
  const auto path = temp_path("killed_writer.mcap").string();
  const auto killed = temp_path("killed.mcap").string();
  WriterOptions options;
  options.chunk_size_bytes = 1500;
  Writer w(path, options);
  const uint16_t s = w.add_schema("builtin_interfaces/msg/Time", "ros2msg", time_schema);
  const uint16_t c = w.add_channel(s, "/clock", "cdr", {});
  w.add_metadata({"conbe", {{"host", "h"}}});
  std::vector<uint8_t> data(100, 7);
  for (int i = 0; i < flushed; ++i) w.write_message({c, 0, static_cast<uint64_t>(i + 1), 0}, data);
  w.flush_chunk();
  whole_chunks_end = w.file_bytes();
  for (int i = 0; i < 60; ++i) w.write_message({c, 0, static_cast<uint64_t>(flushed + i + 1), 0}, data);  // more chunks
  auto bytes = file_bytes(path);
  // The file as the kernel had it: the whole chunks, and half of the next one.
  bytes.resize(static_cast<size_t>(whole_chunks_end + (bytes.size() - whole_chunks_end) / 3));
  std::ofstream(killed, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), static_cast<long>(bytes.size()));
  return killed;
}

}  // namespace

TEST(McapRecover, AKilledRecordingKeepsEveryWholeChunk) {
  uint64_t whole_end = 0;
  const std::string killed = killed_file(100, whole_end);
  EXPECT_THROW(Reader::open(killed).scan(nullptr), McapError);
  EXPECT_THROW((void)Reader::open(killed).read_summary(), McapError);

  const auto out = temp_path("recovered.mcap").string();
  const RecoveryReport report = recover(killed, out, {});
  ASSERT_TRUE(report.stopped_at);
  EXPECT_NE(report.stopped_at->find("truncated"), std::string::npos) << *report.stopped_at;
  EXPECT_GE(report.messages, 100u);  // the flushed ones and those of any whole chunk after them
  EXPECT_LT(report.messages, 160u);  // not the unfinished chunk
  EXPECT_GE(report.kept_input_bytes, whole_end);

  const Reader reader = Reader::open(out);
  uint64_t expected_time = 1;
  const ScanResult scan = reader.scan([&](const MessageView& m) { EXPECT_EQ(m.header.log_time_ns, expected_time++); });
  EXPECT_TRUE(scan.complete);
  EXPECT_EQ(scan.counted.message_count, report.messages);
  ASSERT_EQ(scan.metadata.size(), 1u);
  EXPECT_EQ(scan.metadata[0].metadata.at("host"), "h");
  const auto summary = reader.read_summary();
  ASSERT_TRUE(summary);
  EXPECT_EQ(summary->statistics->message_count, report.messages);
}

TEST(McapRecover, InPlaceRewritesTheFile) {
  uint64_t whole_end = 0;
  const std::string killed = killed_file(30, whole_end);
  const RecoveryReport report = recover(killed, killed, {});
  EXPECT_TRUE(Reader::open(killed).scan(nullptr).complete);
  EXPECT_FALSE(std::filesystem::exists(killed + ".recovering"));
  EXPECT_GE(report.messages, 30u);
}

TEST(McapRecover, ACompleteFileIsCopiedWhole) {
  const auto path = temp_path("complete.mcap").string(), out = temp_path("complete_copy.mcap").string();
  write_test_file(path, Compression::Lz4, 50);
  const RecoveryReport report = recover(path, out, {});
  EXPECT_FALSE(report.stopped_at);
  EXPECT_EQ(report.messages, 50u);
}

TEST(McapRecover, NotAnMcapFileIsRefused) {
  const auto path = temp_path("not_mcap.mcap").string();
  std::ofstream(path) << "hello";
  EXPECT_THROW(recover(path, temp_path("x.mcap").string(), {}), McapError);
}
