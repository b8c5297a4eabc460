#include "conbe/mcap/recover.hpp"

#include "conbe/mcap/reader.hpp"

#include <cstdio>
#include <cerrno>
#include <cstring>
#include <map>
#include <memory>

namespace conbe::mcap {

RecoveryReport recover(const std::string& input, const std::string& output, WriterOptions options) {
  RecoveryReport report;
  const Reader reader = Reader::open(input);
  report.input_bytes = reader.size_bytes();
  const std::string temporary = output + ".recovering";
  ScanResult scanned;
  {
    Writer writer(temporary, std::move(options));
    std::map<uint16_t, uint16_t> schema_ids, channel_ids;  // input id -> output id
    scanned = reader.scan(
        [&](const MessageView& m) {
          auto channel = channel_ids.find(m.channel.id);
          if (channel == channel_ids.end()) {
            uint16_t schema_id = 0;
            if (m.schema) {
              auto s = schema_ids.find(m.schema->id);
              if (s == schema_ids.end())
                s = schema_ids.emplace(m.schema->id, writer.add_schema(m.schema->name, m.schema->encoding, m.schema->data)).first;
              schema_id = s->second;
            }
            channel = channel_ids.emplace(m.channel.id, writer.add_channel(schema_id, m.channel.topic, m.channel.message_encoding,
                                                                           m.channel.metadata)).first;
          }
          MessageHeader h = m.header;
          h.channel_id = channel->second;
          writer.write_message(h, m.data);
        },
        ScanMode::Salvage);
    if (scanned.error && scanned.good_data_end == 0) {
      std::remove(temporary.c_str());
      throw *scanned.error;  // not even the magic and the header
    }
    for (const auto& md : scanned.metadata) writer.add_metadata(md);
    writer.close();
  }
  if (std::rename(temporary.c_str(), output.c_str()) != 0)
    throw FileError("cannot rename " + temporary + " to " + output + ": " + std::strerror(errno));
  report.messages = scanned.counted.message_count;
  report.chunks = scanned.counted.chunk_count;
  report.kept_input_bytes = scanned.good_data_end;
  if (scanned.error) report.stopped_at = scanned.error->what();
  return report;
}

}  // namespace conbe::mcap
