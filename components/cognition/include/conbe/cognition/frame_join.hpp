#pragma once
// The exact join of two pipeline streams on the camera frame's sequence number (design.md §3).
//
// Each stream arrives in seq order (one DDS writer per topic, reliable). When both halves of a seq
// are there, the pair is returned and every older entry of both sides is dropped: its partner can no
// longer come (it would have arrived before the newer one). At most `max_pending` entries wait on
// each side; beyond that the oldest is dropped. Drops are counted, never silent.

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <type_traits>
#include <utility>

namespace conbe::cognition {

template <class A, class B> class FrameJoin {
 public:
  explicit FrameJoin(std::size_t max_pending) : max_pending_(max_pending == 0 ? 1 : max_pending) {}

  std::optional<std::pair<A, B>> add_first(uint64_t seq, A a) { return add(seq, std::move(a), firsts_, seconds_, true); }
  std::optional<std::pair<A, B>> add_second(uint64_t seq, B b) { return add(seq, std::move(b), seconds_, firsts_, false); }

  [[nodiscard]] std::size_t joined() const { return joined_; }
  [[nodiscard]] std::size_t dropped() const { return dropped_; }
  [[nodiscard]] std::size_t pending() const { return firsts_.size() + seconds_.size(); }

 private:
  template <class Mine, class Other, class V>
  std::optional<std::pair<A, B>> add(uint64_t seq, V value, Mine& mine, Other& other, bool is_first) {
    const auto match = other.find(seq);
    if (match == other.end()) {
      if (mine.count(seq)) ++dropped_;  // a repeated seq replaces the earlier one
      mine[seq] = std::move(value);
      while (mine.size() > max_pending_) {
        mine.erase(mine.begin());
        ++dropped_;
      }
      return std::nullopt;
    }
    std::optional<std::pair<A, B>> out;
    if constexpr (std::is_same_v<V, A>) {
      if (is_first) out.emplace(std::move(value), std::move(match->second));
    }
    if constexpr (std::is_same_v<V, B>) {
      if (!is_first) out.emplace(std::move(match->second), std::move(value));
    }
    dropped_ += prune(other, seq + 1) - 1;  // the matched entry is not a drop
    dropped_ += prune(mine, seq + 1);
    ++joined_;
    return out;
  }

  /// Erases every entry with seq < `below`; returns how many.
  template <class M> static std::size_t prune(M& m, uint64_t below) {
    std::size_t n = 0;
    while (!m.empty() && m.begin()->first < below) {
      m.erase(m.begin());
      ++n;
    }
    return n;
  }

  std::size_t max_pending_;
  std::map<uint64_t, A> firsts_;
  std::map<uint64_t, B> seconds_;
  std::size_t joined_ = 0;
  std::size_t dropped_ = 0;
};

}  // namespace conbe::cognition
