#pragma once
// Where conbe-replay is in its stream: the stamp of the last frame it published and, per camera, that
// camera's last sequence number. Replay writes it (state_file) after every frame it publishes; a
// replay restarted after a crash reads it and continues the stream's time after it (a new pass of
// the dataset, as a loop does), so stamps and sequence numbers never go back: motion ignores inputs
// older than its last step, and hw_dynamixel refuses targets derived from frames older than its
// watchdog timeout (issue 13). The file is the replay's own; the launcher gives its path
// (sim.yaml: ${run_dir}/replay_position.yaml), so a new launch starts at the dataset's own time.
//
//   # conbe-replay stream position
//   stamp_ns: 12345678900
//   seq: {head: 369, hand: 369}

#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace conbe::replay {

struct StreamPosition {
  int64_t stamp_ns = 0;                  // the newest stamp published
  std::map<std::string, uint64_t> seq;   // camera name -> its last published seq
};

/// nullopt when the file does not exist; throws rt::ConfigError (file, line, key) when it is malformed.
[[nodiscard]] std::optional<StreamPosition> read_stream_position(const std::string& path);
/// Writes atomically (a temporary file renamed over it): a SIGKILL never leaves half a file.
/// Returns false if it could not be written.
bool write_stream_position(const std::string& path, const StreamPosition& position);

}  // namespace conbe::replay
