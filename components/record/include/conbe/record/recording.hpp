#pragma once
// One recording in progress: DDS callbacks offer messages (never blocking: a full queue drops and
// counts), a writer thread puts them into the MCAP file chunk by chunk. A chunk is written when it is
// full or `chunk_interval` has passed, so a SIGKILL loses at most that much (and what was queued).
// Cheap per message, because a recorder runs beside the robot (docs/recording.md, measured): a
// message is copied once, into the smallest buffer recycled from the ones the writer has written
// that holds it (once warm, no buffer is grown: no large allocation, no fresh pages), and the writer thread is woken by a quarter chunk of
// queued bytes or every chunk_interval / 4, not by each message.

#include "conbe/mcap/writer.hpp"

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <vector>

namespace conbe::record {

struct RecordingOptions {
  mcap::WriterOptions writer;
  uint64_t queue_bytes = 256ull << 20;  // messages waiting for the writer thread; beyond: dropped
  std::chrono::milliseconds chunk_interval{1000};
};

struct RecordingProgress {
  uint64_t messages = 0;       // written
  uint64_t message_bytes = 0;  // their data
  uint64_t file_bytes = 0;
  uint64_t dropped = 0;        // offered while the queue was full
  size_t channels = 0;
  std::map<std::string, uint64_t> per_topic;  // written messages by topic
};

class Recording {
 public:
  Recording(const std::string& path, RecordingOptions options);
  ~Recording();  // finish()
  Recording(const Recording&) = delete;
  Recording& operator=(const Recording&) = delete;

  /// A channel (and its schema, once per name). Returns the channel id for offer().
  uint16_t add_channel(const std::string& topic, const std::string& schema_name, const std::string& schema_text,
                       const std::map<std::string, std::string>& metadata);
  void add_metadata(const mcap::Metadata& metadata);
  /// From any thread; never waits for the file. False (and counted) when the queue is full or the
  /// recording has finished.
  bool offer(uint16_t channel_id, uint64_t log_time_ns, uint64_t publish_time_ns, std::span<const uint8_t> data);
  /// Writes what is queued, then the summary; idempotent. Throws what writing threw.
  void finish();
  [[nodiscard]] RecordingProgress progress() const;

 private:
  struct Queued {
    uint16_t channel_id;
    uint64_t log_time_ns;
    uint64_t publish_time_ns;
    std::vector<uint8_t> data;
  };
  void run();

  RecordingOptions options_;
  mutable std::mutex writer_mutex_;  // the writer, the schema names, the error
  mcap::Writer writer_;
  std::map<std::string, uint16_t> schema_ids_;
  std::map<uint16_t, std::string> channel_topics_;
  std::map<uint16_t, uint64_t> written_per_channel_;
  std::string error_;

  mutable std::mutex queue_mutex_;
  std::condition_variable queue_cv_;
  std::deque<Queued> queue_;
  uint64_t queued_bytes_ = 0;
  // Written buffers by capacity, for offer() to reuse: a message takes the smallest that holds it, so
  // an image is not copied into a buffer grown from a small message's (an allocation and fresh pages).
  std::multimap<size_t, std::vector<uint8_t>> spare_;
  uint64_t spare_bytes_ = 0;
  uint64_t dropped_ = 0;
  bool stopping_ = false;
  bool finished_ = false;
  std::thread thread_;
};

}  // namespace conbe::record
