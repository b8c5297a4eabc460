#pragma once
// Samples a reader never saw, from the writers' sequence numbers (issue 13: in a 40-minute soak
// replay's motivation reader received 59,930 of 68,152 samples while its SAMPLE_LOST count said 0).
// Fast DDS counts SAMPLE_LOST for what a writer gave up on, not for what the reader's own keep-last
// history overwrote before the component took it: a reader whose thread is busy for longer than its
// depth (Pipeline: 32 frames, about 1 s) silently loses the oldest. Every writer numbers its samples
// 1, 2, 3...; a jump from n to n+k at the reader means k-1 samples never reached the component.
// The first sample of a writer starts its count (a late-joining volatile reader missed nothing).

#include <array>
#include <cstdint>
#include <map>

namespace conbe::rt {

class SequenceGaps {
 public:
  using WriterId = std::array<uint8_t, 16>;  // the writer's GUID (prefix and entity id)

  /// A sample of `writer` numbered `sequence` was taken (valid data or not).
  void saw(const WriterId& writer, uint64_t sequence) {
    auto [it, first] = last_.try_emplace(writer, sequence);
    if (first) return;
    if (sequence > it->second + 1) missed_ += sequence - it->second - 1;
    if (sequence > it->second) it->second = sequence;
  }
  /// The number of samples skipped over, across every writer seen.
  [[nodiscard]] uint64_t missed() const { return missed_; }

 private:
  std::map<WriterId, uint64_t> last_;
  uint64_t missed_ = 0;
};

}  // namespace conbe::rt
