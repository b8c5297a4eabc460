// conbe-mcap: looks into MCAP recordings (conbe-record's, rosbag2's).
//   conbe-mcap info FILE [--json]           topics, types, counts, duration, rates, compression (from the summary)
//   conbe-mcap check FILE                   reads every record and checks every CRC and index
//   conbe-mcap cat FILE --topic T [--json]  the messages of topic T (a pattern; relative: under /conbe), decoded as JSON lines; exit 1 when none
#include "conbe/mcap/compression.hpp"
#include "conbe/mcap/reader.hpp"
#include "conbe/runtime/topic_filter.hpp"
#include "conbe/runtime/command_line.hpp"
#include "conbe/runtime/raw_json.hpp"
#include "conbe/runtime/schema_registry.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <iomanip>
#include <iostream>
#include <set>

namespace {

using namespace conbe::mcap;

/// The summary, or (a file without one) what a full scan counts.
Summary summary_of(const Reader& reader, bool& scanned) {
  if (auto s = reader.read_summary()) {
    scanned = false;
    return *s;
  }
  scanned = true;
  const ScanResult r = reader.scan(nullptr);
  Summary s;
  s.header = r.header;
  s.schemas = r.schemas;
  s.channels = r.channels;
  s.statistics = r.counted;
  s.file_bytes = reader.size_bytes();
  return s;
}

int info(const std::string& file, bool json) {
  const Reader reader = Reader::open(file);
  bool scanned = false;
  const Summary s = summary_of(reader, scanned);
  const Statistics st = s.statistics.value_or(Statistics{});
  const double duration_s = st.message_count ? static_cast<double>(st.message_end_time_ns - st.message_start_time_ns) / 1e9 : 0.0;
  std::set<std::string> compressions;
  uint64_t compressed = 0, uncompressed = 0;
  for (const auto& c : s.chunk_indexes) {
    compressions.insert(c.compression.empty() ? "none" : c.compression);
    compressed += c.compressed_size;
    uncompressed += c.uncompressed_size;
  }
  nlohmann::json out = {{"file", file}, {"bytes", s.file_bytes}, {"profile", s.header.profile}, {"library", s.header.library},
                        {"messages", st.message_count}, {"start_ns", st.message_start_time_ns}, {"end_ns", st.message_end_time_ns},
                        {"duration_s", duration_s}, {"chunks", s.chunk_indexes.size()}, {"compressed_bytes", compressed},
                        {"uncompressed_bytes", uncompressed}, {"compression", compressions}, {"summary", !scanned}};
  out["topics"] = nlohmann::json::array();
  for (const auto& [id, ch] : s.channels) {
    const auto schema = s.schemas.find(ch.schema_id);
    const auto count = st.channel_message_counts.find(id);
    const uint64_t n = count == st.channel_message_counts.end() ? 0 : count->second;
    out["topics"].push_back({{"topic", ch.topic}, {"type", schema == s.schemas.end() ? "" : schema->second.name},
                             {"encoding", ch.message_encoding}, {"messages", n}, {"rate_hz", duration_s > 0 ? static_cast<double>(n) / duration_s : 0.0}});
  }
  out["metadata"] = nlohmann::json::array();
  for (const auto& m : s.metadata_indexes) out["metadata"].push_back(m.name);
  if (json) {
    std::cout << out.dump(1) << "\n";
    return 0;
  }
  std::cout << std::fixed << std::setprecision(3);
  std::cout << "file:        " << file << " (" << static_cast<double>(s.file_bytes) / 1e6 << " MB" << (scanned ? ", no summary: scanned" : "") << ")\n"
            << "profile:     " << s.header.profile << " (" << s.header.library << ")\n"
            << "messages:    " << st.message_count << "\n"
            << "duration:    " << duration_s << " s\n"
            << "chunks:      " << s.chunk_indexes.size();
  if (!s.chunk_indexes.empty())
    std::cout << " (" << out["compression"].dump() << ": " << static_cast<double>(uncompressed) / 1e6 << " MB -> "
              << static_cast<double>(compressed) / 1e6 << " MB, ratio "
              << (compressed ? static_cast<double>(uncompressed) / static_cast<double>(compressed) : 0.0) << ")";
  std::cout << "\nmetadata:    " << out["metadata"].size() << " records\ntopics:\n";
  for (const auto& t : out["topics"])
    std::cout << "  " << std::left << std::setw(32) << t["topic"].get<std::string>() << std::setw(36) << t["type"].get<std::string>()
              << std::right << std::setw(8) << t["messages"].get<uint64_t>() << " msgs " << std::setw(9) << std::setprecision(2)
              << t["rate_hz"].get<double>() << " Hz  " << t["encoding"].get<std::string>() << "\n";
  return 0;
}

int check(const std::string& file) {
  const Reader reader = Reader::open(file);
  const ScanResult r = reader.scan(nullptr);
  if (const auto s = reader.read_summary()) {
    if (s->chunk_indexes.size() != r.counted.chunk_count)
      throw McapError(0, "ChunkIndex", std::to_string(s->chunk_indexes.size()) + " chunk indexes for " + std::to_string(r.counted.chunk_count) + " chunks");
  }
  std::cout << file << ": ok, " << r.counted.message_count << " messages in " << r.counted.chunk_count << " chunks, "
            << r.channels.size() << " channels, " << r.metadata.size() << " metadata records" << (r.complete ? "" : " (incomplete)") << "\n";
  return 0;
}

int cat(const std::string& file, const std::string& topic, bool json) {
  const Reader reader = Reader::open(file);
  // As conbe-record's --topics: a name without a leading '/' is under /conbe ("emotion").
  const conbe::rt::TopicFilter filter({topic});
  uint64_t shown = 0;
  reader.scan([&](const MessageView& m) {
    if (!filter.matches(m.channel.topic)) return;
    ++shown;
    if (!json) {
      std::cout << m.header.log_time_ns << " " << m.channel.topic << " " << m.data.size() << " bytes\n";
      return;
    }
    nlohmann::json line = {{"topic", m.channel.topic}, {"sequence", m.header.sequence}, {"log_time_ns", m.header.log_time_ns},
                           {"publish_time_ns", m.header.publish_time_ns}};
    const conbe::rt::Schema* schema = m.schema ? conbe::rt::find_schema(m.schema->name) : nullptr;
    if (!schema || m.channel.message_encoding != "cdr")
      throw std::runtime_error("cannot decode " + m.channel.topic + ": " + (m.schema ? m.schema->name : std::string("no schema")) +
                               " is not a conbe type in cdr");
    line["message"] = nlohmann::json::parse(conbe::rt::raw_to_json(schema->dds_name, conbe::rt::RawMessage{{m.data.begin(), m.data.end()}}));
    std::cout << line.dump() << "\n";
  });
  if (shown == 0) {
    std::cerr << "conbe-mcap: no message on " << topic << " in " << file << " (conbe-mcap info lists its topics)\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  conbe::rt::CommandLine cli("conbe-mcap", "Looks into MCAP recordings: info, check, cat");
  CLI::App& app = cli.app();
  app.require_subcommand(1);
  std::string file, topic;
  bool json = false;
  auto* info_cmd = app.add_subcommand("info", "topics, types, counts, duration, rates, compression (from the summary)");
  info_cmd->add_option("file", file, "the MCAP file")->required();
  info_cmd->add_flag("--json", json, "as JSON");
  auto* check_cmd = app.add_subcommand("check", "reads every record: magic, lengths, CRCs, chunks, message indexes, schemas");
  check_cmd->add_option("file", file, "the MCAP file")->required();
  auto* cat_cmd = app.add_subcommand("cat", "the messages of one topic");
  cat_cmd->add_option("file", file, "the MCAP file")->required();
  cat_cmd->add_option("--topic", topic, "the topic (shell wildcards allowed; without a leading / it is under /conbe: emotion, features/*)")->required();
  cat_cmd->add_flag("--json", json, "each message decoded, one JSON object per line");
  if (const auto code = cli.parse(argc, argv)) return *code;
  try {
    if (info_cmd->parsed()) return info(file, json);
    if (check_cmd->parsed()) return check(file);
    return cat(file, topic, json);
  } catch (const std::exception& e) {
    std::cerr << "conbe-mcap: " << file << ": " << e.what() << "\n";
    return 1;
  }
}
