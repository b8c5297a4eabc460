#include "recording_player.hpp"

#include "conbe/runtime/topic_filter.hpp"

#include <stdexcept>

namespace conbe::replay {
namespace {

struct StopReading {};

}  // namespace

RecordingPlayer::RecordingPlayer(const std::string& file, const std::vector<std::string>& patterns,
                                 uint64_t read_ahead_bytes)
    : topic_of_channel_(65536, -1), read_ahead_bytes_(read_ahead_bytes) {
  const auto summary = mcap::Reader::open(file).read_summary();
  if (!summary) throw std::runtime_error(file + " has no summary (conbe-record --recover " + file + " writes one)");
  const rt::TopicFilter filter(patterns);
  for (const auto& [id, ch] : summary->channels) {
    if (!filter.matches(ch.topic) || ch.message_encoding != "cdr") continue;
    const auto schema = summary->schemas.find(ch.schema_id);
    const auto qos = ch.metadata.find("offered_qos_profiles");
    topic_of_channel_[id] = static_cast<int>(topics_.size());
    topics_.push_back({id, ch.topic, schema == summary->schemas.end() ? "" : schema->second.name,
                       qos == ch.metadata.end() ? "" : qos->second});
    if (summary->statistics) {
      const auto n = summary->statistics->channel_message_counts.find(id);
      if (n != summary->statistics->channel_message_counts.end()) message_count_ += n->second;
    }
  }
  thread_ = std::thread([this, file] { read(file); });
}

RecordingPlayer::~RecordingPlayer() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void RecordingPlayer::read(const std::string& file) {
  try {
    const auto reader = mcap::Reader::open(file);
    reader.scan([this](const mcap::MessageView& m) {
      const int topic = topic_of_channel_[m.channel.id];
      if (topic < 0) return;
      std::unique_lock lock(mutex_);
      // Bounded: wait for the player to take some (one message always fits).
      cv_.wait(lock, [&] { return stop_ || queue_.empty() || queued_bytes_ + m.data.size() <= read_ahead_bytes_; });
      if (stop_) throw StopReading{};
      queue_.push_back({static_cast<std::size_t>(topic), m.header.log_time_ns, m.header.publish_time_ns,
                        std::vector<uint8_t>(m.data.begin(), m.data.end())});
      queued_bytes_ += m.data.size();
    });
  } catch (const StopReading&) {
  } catch (const std::exception& e) {
    std::lock_guard lock(mutex_);
    error_ = file + ": " + e.what();
  }
  std::lock_guard lock(mutex_);
  done_ = true;
}

const RecordedMessage* RecordingPlayer::peek() {
  std::lock_guard lock(mutex_);
  return queue_.empty() ? nullptr : &queue_.front();  // only pop() removes it, on this thread
}

RecordedMessage RecordingPlayer::pop() {
  RecordedMessage m;
  {
    std::lock_guard lock(mutex_);
    if (queue_.empty()) throw std::logic_error("RecordingPlayer::pop without a message");
    m = std::move(queue_.front());
    queue_.pop_front();
    queued_bytes_ -= m.data.size();
  }
  cv_.notify_all();
  return m;
}

bool RecordingPlayer::ended() {
  std::lock_guard lock(mutex_);
  return done_ && queue_.empty();
}

std::optional<std::string> RecordingPlayer::error() {
  std::lock_guard lock(mutex_);
  return error_;
}

}  // namespace conbe::replay
