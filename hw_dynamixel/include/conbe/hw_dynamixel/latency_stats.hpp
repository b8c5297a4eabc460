#pragma once
// Frame -> bus latency: for every goal write that carries a new JointTargets, the wall-clock time of
// the write minus the frame's source_publish_time_ns (issue 8). A ring of recent samples gives p50/p99.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace conbe::hw {

struct LatencySample {
  uint64_t frame_seq = 0;
  int64_t source_publish_time_ns = 0;  // the camera/replay's wall clock, from JointTargets.frame
  int64_t write_time_ns = 0;           // wall clock when the SYNC_WRITE carrying it went out
  [[nodiscard]] double latency_s() const { return (write_time_ns - source_publish_time_ns) * 1e-9; }
};

class LatencyStats {
 public:
  explicit LatencyStats(size_t capacity = 4096) : capacity_(capacity) {}
  void add(const LatencySample& s);
  /// q in [0, 1] over the samples kept; 0 when empty.
  [[nodiscard]] double quantile_s(double q) const;
  [[nodiscard]] uint64_t count() const { return count_; }

 private:
  size_t capacity_;
  std::vector<double> ring_s_;
  size_t next_ = 0;
  uint64_t count_ = 0;
};

}  // namespace conbe::hw
