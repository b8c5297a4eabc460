#include "conbe/record/recording.hpp"

#include <stdexcept>

namespace conbe::record {

Recording::Recording(const std::string& path, RecordingOptions options)
    : options_(std::move(options)), writer_(path, options_.writer), thread_([this] { run(); }) {}

Recording::~Recording() {
  try {
    finish();
  } catch (...) {
    // finish() already printed nothing: the caller that wanted the error called finish() itself.
  }
}

uint16_t Recording::add_channel(const std::string& topic, const std::string& schema_name, const std::string& schema_text,
                                const std::map<std::string, std::string>& metadata) {
  std::lock_guard lock(writer_mutex_);
  auto s = schema_ids_.find(schema_name);
  if (s == schema_ids_.end()) s = schema_ids_.emplace(schema_name, writer_.add_schema(schema_name, "ros2msg", schema_text)).first;
  const uint16_t id = writer_.add_channel(s->second, topic, "cdr", metadata);
  channel_topics_[id] = topic;
  return id;
}

void Recording::add_metadata(const mcap::Metadata& metadata) {
  std::lock_guard lock(writer_mutex_);
  writer_.add_metadata(metadata);
}

bool Recording::offer(uint16_t channel_id, uint64_t log_time_ns, uint64_t publish_time_ns, std::span<const uint8_t> data) {
  bool wake = false;
  {
    std::lock_guard lock(queue_mutex_);
    if (stopping_ || queued_bytes_ + data.size() > options_.queue_bytes) {
      ++dropped_;
      return false;
    }
    std::vector<uint8_t> buffer;
    if (const auto fits = spare_.lower_bound(data.size()); fits != spare_.end()) {
      buffer = std::move(fits->second);
      spare_bytes_ -= fits->first;
      spare_.erase(fits);
    }
    buffer.assign(data.begin(), data.end());
    queued_bytes_ += data.size();
    queue_.push_back({channel_id, log_time_ns, publish_time_ns, std::move(buffer)});
    wake = queued_bytes_ >= options_.writer.chunk_size_bytes / 4;
  }
  if (wake) queue_cv_.notify_one();
  return true;
}

void Recording::run() {
  auto last_chunk = std::chrono::steady_clock::now();
  std::deque<Queued> batch;
  while (true) {
    bool stop = false;
    {
      std::unique_lock lock(queue_mutex_);
      // Recycle what was written: the next messages are copied into these buffers. Kept up to the
      // queue's size (what may be waiting at once anyway).
      for (auto& m : batch) {
        if (spare_bytes_ + m.data.capacity() > options_.queue_bytes) break;
        spare_bytes_ += m.data.capacity();
        spare_.emplace(m.data.capacity(), std::move(m.data));
      }
      batch.clear();
      queue_cv_.wait_for(lock, options_.chunk_interval / 4, [this] {
        return stopping_ || queued_bytes_ >= options_.writer.chunk_size_bytes / 4;
      });
      batch.swap(queue_);
      queued_bytes_ = 0;
      stop = stopping_;
    }
    std::lock_guard lock(writer_mutex_);
    try {
      for (auto& m : batch) {
        writer_.write_message({m.channel_id, static_cast<uint32_t>(written_per_channel_[m.channel_id]), m.log_time_ns, m.publish_time_ns}, m.data);
        ++written_per_channel_[m.channel_id];
      }
      // A wall-clock chunk boundary: bounds what a killed recorder loses (the recorder is a tool).
      if (std::chrono::steady_clock::now() - last_chunk >= options_.chunk_interval) {
        writer_.flush_chunk();
        last_chunk = std::chrono::steady_clock::now();
      }
    } catch (const std::exception& e) {
      if (error_.empty()) error_ = e.what();
    }
    if (stop) return;
  }
}

void Recording::finish() {
  {
    std::lock_guard lock(queue_mutex_);
    if (finished_) return;
    finished_ = true;
    stopping_ = true;
  }
  queue_cv_.notify_one();
  if (thread_.joinable()) thread_.join();
  std::lock_guard lock(writer_mutex_);
  writer_.close();
  if (!error_.empty()) throw std::runtime_error("recording: " + error_);
}

RecordingProgress Recording::progress() const {
  RecordingProgress p;
  {
    std::lock_guard lock(queue_mutex_);
    p.dropped = dropped_;
  }
  std::lock_guard lock(writer_mutex_);
  p.messages = writer_.statistics().message_count;
  p.message_bytes = writer_.message_bytes();
  p.file_bytes = writer_.file_bytes();
  p.channels = writer_.channels().size();
  for (const auto& [id, n] : written_per_channel_) p.per_topic[channel_topics_.at(id)] = n;
  return p;
}

}  // namespace conbe::record
