#include "conbe/hw_dynamixel/latency_stats.hpp"

#include <algorithm>
#include <cmath>

namespace conbe::hw {

void LatencyStats::add(const LatencySample& s) {
  ++count_;
  if (s.source_publish_time_ns <= 0) return;  // a publisher that does not stamp: nothing to measure
  if (ring_s_.size() < capacity_) {
    ring_s_.push_back(s.latency_s());
  } else {
    ring_s_[next_] = s.latency_s();
    next_ = (next_ + 1) % capacity_;
  }
}

double LatencyStats::quantile_s(double q) const {
  if (ring_s_.empty()) return 0.0;
  std::vector<double> v = ring_s_;
  const auto k = static_cast<size_t>(std::clamp(std::round(q * (v.size() - 1)), 0.0, v.size() - 1.0));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace conbe::hw
