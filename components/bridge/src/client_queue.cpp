#include "conbe/bridge/client_queue.hpp"

namespace conbe::bridge {

bool ClientQueue::push_control(std::string json) {
  if (control_.size() >= limits_.control_messages) return false;
  control_.push_back(std::move(json));
  return true;
}

void ClientQueue::push_data(std::string frame) {
  data_bytes_ += frame.size();
  data_.push_back(std::move(frame));
  // Keep the newest: a frame bigger than the byte bound alone still goes out (it is the newest).
  while (data_.size() > 1 && (data_.size() > limits_.data_messages || data_bytes_ > limits_.data_bytes)) {
    data_bytes_ -= data_.front().size();
    data_.pop_front();
    ++dropped_;
  }
}

void ClientQueue::push_time(std::string frame) { time_ = std::move(frame); }

std::optional<Outgoing> ClientQueue::pop() {
  if (!control_.empty()) {
    Outgoing out{false, std::move(control_.front())};
    control_.pop_front();
    return out;
  }
  if (time_) {
    Outgoing out{true, std::move(*time_)};
    time_.reset();
    return out;
  }
  if (!data_.empty()) {
    Outgoing out{true, std::move(data_.front())};
    data_bytes_ -= out.data.size();
    data_.pop_front();
    return out;
  }
  return std::nullopt;
}

}  // namespace conbe::bridge
