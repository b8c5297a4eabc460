#pragma once
// An exact join of two message streams on the camera frame sequence number (design.md §3): a pair
// is released when both sides of one seq have arrived. On a match, whatever is still pending with an
// older seq can never match any more (inputs arrive in frame order) and is dropped; each side keeps
// at most `capacity` pending samples (the oldest go first), so a lost partner never grows memory.

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <map>
#include <optional>
#include <utility>

namespace conbe::behavior {

template <class Left, class Right> class FrameJoin {
 public:
  explicit FrameJoin(std::size_t capacity = 64) : capacity_(capacity) {}

  std::optional<std::pair<Left, Right>> push_left(uint64_t seq, Left value) {
    return push(left_, right_, seq, std::move(value), [](auto&& l, auto&& r) { return std::pair<Left, Right>(std::move(l), std::move(r)); });
  }
  std::optional<std::pair<Left, Right>> push_right(uint64_t seq, Right value) {
    return push(right_, left_, seq, std::move(value), [](auto&& r, auto&& l) { return std::pair<Left, Right>(std::move(l), std::move(r)); });
  }

  [[nodiscard]] std::size_t pending_left() const { return left_.size(); }
  [[nodiscard]] std::size_t pending_right() const { return right_.size(); }
  [[nodiscard]] uint64_t dropped() const { return dropped_; }

 private:
  template <class Mine, class Other, class Value, class Make>
  std::optional<std::pair<Left, Right>> push(std::map<uint64_t, Mine>& mine, std::map<uint64_t, Other>& other,
                                             uint64_t seq, Value value, Make make) {
    auto partner = other.find(seq);
    if (partner == other.end()) {
      mine.insert_or_assign(seq, std::move(value));
      while (mine.size() > capacity_) {
        mine.erase(mine.begin());
        ++dropped_;
      }
      return std::nullopt;
    }
    auto pair = make(std::move(value), std::move(partner->second));
    dropped_ += static_cast<uint64_t>(std::distance(other.begin(), partner));
    other.erase(other.begin(), std::next(partner));
    const auto stale_end = mine.lower_bound(seq);
    dropped_ += static_cast<uint64_t>(std::distance(mine.begin(), stale_end));
    mine.erase(mine.begin(), stale_end);
    return pair;
  }

  std::size_t capacity_;
  std::map<uint64_t, Left> left_;
  std::map<uint64_t, Right> right_;
  uint64_t dropped_ = 0;
};

}  // namespace conbe::behavior
