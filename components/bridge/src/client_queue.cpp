#include "conbe/bridge/client_queue.hpp"

#include <algorithm>

namespace conbe::bridge {

bool ClientQueue::push_control(std::string json) {
  if (control_count_ >= limits_.control_messages) return false;
  items_.push_back({true, Outgoing{false, std::move(json), nullptr, 0}, std::nullopt});
  ++control_count_;
  return true;
}

void ClientQueue::push_data(std::string head, SharedBytes tail, int64_t received_ns, std::optional<uint32_t> latest_of) {
  if (latest_of) {
    auto& waiting = latest_waiting_[*latest_of];
    if (waiting > 0) {
      const auto it = std::find_if(items_.begin(), items_.end(), [&](const Item& i) { return i.latest_of == latest_of; });
      forget(*it);
      items_.erase(it);
      ++decimated_;
    }
  }
  Outgoing out{true, std::move(head), std::move(tail), received_ns};
  data_bytes_ += out.size();
  ++data_count_;
  if (latest_of) ++latest_waiting_[*latest_of];
  items_.push_back({false, std::move(out), latest_of});
  // Keep the newest: a frame bigger than the byte bound alone still goes out (it is the newest).
  while (data_count_ > 1 && (data_count_ > limits_.data_messages || data_bytes_ > limits_.data_bytes)) drop_oldest_data();
}

void ClientQueue::forget(const Item& item) {
  data_bytes_ -= item.out.size();
  --data_count_;
  if (item.latest_of) --latest_waiting_[*item.latest_of];
}

void ClientQueue::drop_oldest_data() {
  // Control messages are few (a full queue is data): the oldest data frame is near the front.
  const auto it = std::find_if(items_.begin(), items_.end(), [](const Item& i) { return !i.control; });
  forget(*it);
  items_.erase(it);
  ++dropped_;
}

void ClientQueue::push_time(std::string frame) { time_ = std::move(frame); }

std::optional<Outgoing> ClientQueue::pop() {
  if (time_) {
    Outgoing out{true, std::move(*time_), nullptr, 0};
    time_.reset();
    return out;
  }
  if (items_.empty()) return std::nullopt;
  Item item = std::move(items_.front());
  items_.pop_front();
  if (item.control) --control_count_;
  else forget(item);
  return std::move(item.out);
}

}  // namespace conbe::bridge
