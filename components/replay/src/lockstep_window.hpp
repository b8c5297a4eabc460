#pragma once
// Flow control of lockstep replay (design decided with the runtime's Pipeline QoS, reliable keep-last
// 32): the frames in flight are the published sequence number minus the last one seen coming out of
// the pipeline on a terminal topic (motivation, later behavior). Keeping them below the QoS depth
// means no sample is ever overwritten before it is read, so lockstep loses nothing.

#include <cstdint>
#include <optional>

namespace conbe::replay {

class LockstepWindow {
 public:
  explicit LockstepWindow(uint64_t window) : window_(window) {}

  void published(uint64_t seq) { last_published_ = seq; }
  /// A terminal topic carried frame `seq` (later ones only move it forward).
  void came_out(uint64_t seq) {
    if (!last_out_ || seq > *last_out_) last_out_ = seq;
  }
  [[nodiscard]] uint64_t in_flight() const {
    if (!last_published_) return 0;
    if (!last_out_) return *last_published_ + 1 - first_seq_;
    return *last_published_ > *last_out_ ? *last_published_ - *last_out_ : 0;
  }
  /// Whether one more frame may be published.
  [[nodiscard]] bool open() const { return in_flight() < window_; }
  /// Whether the last published frame came out.
  [[nodiscard]] bool drained() const { return !last_published_ || (last_out_ && *last_out_ >= *last_published_); }
  void set_first_seq(uint64_t seq) { first_seq_ = seq; }

  [[nodiscard]] std::optional<uint64_t> last_out() const { return last_out_; }
  [[nodiscard]] std::optional<uint64_t> last_published() const { return last_published_; }

 private:
  uint64_t window_;
  uint64_t first_seq_ = 0;
  std::optional<uint64_t> last_published_;
  std::optional<uint64_t> last_out_;
};

}  // namespace conbe::replay
