#include "conbe/monitor/period_stats.hpp"

#include <algorithm>
#include <cmath>

namespace conbe::monitor {

void PeriodStats::add(int64_t arrival_ns) {
  arrivals_ns_.push_back(arrival_ns);
  while (arrivals_ns_.size() > window_) arrivals_ns_.pop_front();
}

PeriodSummary PeriodStats::summary() const {
  PeriodSummary s;
  s.samples = arrivals_ns_.size();
  if (arrivals_ns_.size() < 2) return s;
  // Two passes (mean, then spread) keep the deviation exact for regular streams.
  const double n = static_cast<double>(arrivals_ns_.size() - 1);
  const double mean = static_cast<double>(arrivals_ns_.back() - arrivals_ns_.front()) * 1e-9 / n;
  double sum_sq = 0;
  s.min_s = 1e300;
  for (size_t i = 1; i < arrivals_ns_.size(); ++i) {
    const double p = static_cast<double>(arrivals_ns_[i] - arrivals_ns_[i - 1]) * 1e-9;
    sum_sq += (p - mean) * (p - mean);
    s.min_s = std::min(s.min_s, p);
    s.max_s = std::max(s.max_s, p);
  }
  s.rate_hz = mean > 0 ? 1.0 / mean : 0;
  s.stddev_s = std::sqrt(sum_sq / n);
  return s;
}

}  // namespace conbe::monitor
