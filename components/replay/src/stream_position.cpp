#include "stream_position.hpp"

#include "conbe/runtime/config.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace conbe::replay {

std::optional<StreamPosition> read_stream_position(const std::string& path) {
  if (path.empty() || !std::filesystem::exists(path)) return std::nullopt;
  const auto root = conbe::rt::ConfigNode::load_file(path);
  root.expect_only({"stamp_ns", "seq"});
  StreamPosition p;
  p.stamp_ns = root.get<long>("stamp_ns");
  const auto seq = root.child("seq");
  for (const auto& camera : seq.keys()) {
    const long value = seq.get<long>(camera);
    if (value < 0) seq.fail(camera, "expected a sequence number >= 0, got " + std::to_string(value));
    p.seq[camera] = static_cast<uint64_t>(value);
  }
  return p;
}

bool write_stream_position(const std::string& path, const StreamPosition& position) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out) return false;
    out << "# conbe-replay stream position: a restarted replay continues after it\n";
    out << "stamp_ns: " << position.stamp_ns << "\nseq: {";
    bool first = true;
    for (const auto& [camera, seq] : position.seq) {
      out << (first ? "" : ", ") << camera << ": " << seq;
      first = false;
    }
    out << "}\n";
    if (!out.flush()) return false;
  }
  return std::rename(tmp.c_str(), path.c_str()) == 0;
}

}  // namespace conbe::replay
