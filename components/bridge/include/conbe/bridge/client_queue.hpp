#pragma once
// What waits to be sent to one WebSocket client, in order: control messages (server info, advertise,
// unadvertise, status, parameter values) and data (message frames) in one FIFO, so a channel's last
// messages go out before its unadvertise (the client forgets the subscription then). Data is bounded
// in count and bytes: when a slow or stalled client's queue is full, the oldest data frame goes and
// is counted, so a client never holds back DDS, the other clients, or the bridge's memory. Control
// messages are never dropped; they are few, but a client that sends requests and never reads the
// answers could pile them up, so their bound is a limit: past it the bridge closes that connection.
// Of the time messages only the newest is kept, and it goes first.
//
// A latest-only subscription (images; any other a client asks so for: a view that shows only the
// newest message) has at most one data frame waiting: a newer sample replaces it, at the back of
// the queue (time order kept). That is decimation, counted apart from drops: a client that shows
// the newest state at its own pace is not losing anything it wanted, and the frames it does want
// whole are not pushed out by frames it would have skipped.
//
// A message data frame is its own 13-byte header and the sample's CDR, which every client it goes
// to shares (held once, whatever the number of clients; the socket side frames it for each).

#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace conbe::bridge {

using SharedBytes = std::shared_ptr<const std::vector<uint8_t>>;

struct Outgoing {
  bool binary = false;  // binary frame (message data, time) or text (JSON)
  std::string data;     // the whole message, or (with `tail`) its head
  SharedBytes tail;     // message data: the sample's CDR after the head (shared with other clients)
  int64_t received_ns = 0;  // message data: steady clock when the sample reached the bridge (latency)
  [[nodiscard]] size_t size() const { return data.size() + (tail ? tail->size() : 0); }
  /// The whole message in one piece (tests, small messages).
  [[nodiscard]] std::string bytes() const {
    return tail ? data + std::string(reinterpret_cast<const char*>(tail->data()), tail->size()) : data;
  }
};

struct QueueLimits {
  size_t data_messages = 256;
  size_t data_bytes = 8u << 20;
  size_t control_messages = 1024;
};

class ClientQueue {
 public:
  explicit ClientQueue(QueueLimits limits) : limits_(limits) {}

  /// Returns false when the control queue is over its limit (the caller closes the connection).
  bool push_control(std::string json);
  /// A binary data frame (`head` then the shared `tail`); drops the oldest data frames while the
  /// queue is over either bound. With `latest_of` (a latest-only subscription's id), the frame of
  /// that subscription still waiting is replaced (decimated) instead.
  void push_data(std::string head, SharedBytes tail = nullptr, int64_t received_ns = 0,
                 std::optional<uint32_t> latest_of = std::nullopt);
  /// A binary time frame; replaces one not sent yet.
  void push_time(std::string frame);
  /// The newest time first, then control and data in the order they came.
  [[nodiscard]] std::optional<Outgoing> pop();

  [[nodiscard]] uint64_t dropped() const { return dropped_; }
  [[nodiscard]] uint64_t decimated() const { return decimated_; }
  [[nodiscard]] size_t data_messages() const { return data_count_; }
  [[nodiscard]] size_t data_bytes() const { return data_bytes_; }
  [[nodiscard]] bool empty() const { return items_.empty() && !time_; }

 private:
  struct Item {
    bool control = false;
    Outgoing out;
    std::optional<uint32_t> latest_of;
  };
  void drop_oldest_data();
  /// Takes a data item out of the counts (sent, dropped or replaced).
  void forget(const Item& item);

  QueueLimits limits_;
  std::deque<Item> items_;
  std::optional<std::string> time_;
  size_t control_count_ = 0;
  size_t data_count_ = 0;
  size_t data_bytes_ = 0;
  uint64_t dropped_ = 0;
  uint64_t decimated_ = 0;
  std::map<uint32_t, size_t> latest_waiting_;  // latest-only subscription -> its frames queued (0 or 1)
};

}  // namespace conbe::bridge
