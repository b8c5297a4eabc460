#pragma once
// A small recording written by conbe's MCAP writer for the reader tests: two schemas, three channels,
// `messages` messages spread over several chunks, one metadata record.

#include "conbe/mcap/writer.hpp"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <unistd.h>
#include <string>
#include <vector>

namespace conbe::mcap::test {

struct WrittenMessage {
  uint16_t channel_id;
  uint64_t log_time_ns;
  uint64_t publish_time_ns;
  std::vector<uint8_t> data;
};

inline const std::string time_schema = "int32 sec\nuint32 nanosec\n";
inline const std::string stamped_schema =
    "std_msgs/Header header  # when\nfloat64[6] values\nuint8 OK=0\n"
    "================================================================================\n"
    "MSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n"
    "================================================================================\n"
    "MSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n";

inline std::filesystem::path temp_path(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("conbe_mcap_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

inline std::vector<WrittenMessage> write_test_file(const std::string& path, Compression compression, int messages,
                                                   uint64_t chunk_size_bytes = 2000) {
  WriterOptions options;
  options.compression = compression;
  options.chunk_size_bytes = chunk_size_bytes;
  Writer w(path, options);
  const uint16_t s1 = w.add_schema("builtin_interfaces/msg/Time", "ros2msg", time_schema);
  const uint16_t s2 = w.add_schema("conbe_msgs/msg/Stamped", "ros2msg", stamped_schema);
  std::vector<uint16_t> channels = {
      w.add_channel(s1, "/clock", "cdr", {{"offered_qos_profiles", "- history: keep_last\n"}}),
      w.add_channel(s2, "/conbe/a", "cdr", {}),
      w.add_channel(s2, "/conbe/b", "cdr", {{"x", "y"}})};
  std::vector<WrittenMessage> written;
  for (int i = 0; i < messages; ++i) {
    WrittenMessage m{channels[static_cast<size_t>(i) % 3], 1'000'000'000ull + 1000ull * static_cast<uint64_t>(i),
                     500ull * static_cast<uint64_t>(i), {}};
    for (int b = 0; b < 40 + i % 17; ++b) m.data.push_back(static_cast<uint8_t>(i * 7 + b));
    w.write_message({m.channel_id, static_cast<uint32_t>(i), m.log_time_ns, m.publish_time_ns}, m.data);
    written.push_back(std::move(m));
  }
  w.add_metadata({"conbe", {{"host", "test"}, {"commit", "abc"}}});
  w.close();
  return written;
}

inline std::vector<uint8_t> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace conbe::mcap::test
