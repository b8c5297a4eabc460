#pragma once
// Rate and period statistics of a stream of arrival times (conbe-monitor hz).

#include <cstddef>
#include <cstdint>
#include <deque>

namespace conbe::monitor {

struct PeriodSummary {
  size_t samples = 0;  // arrivals in the window
  double rate_hz = 0;
  double min_s = 0;
  double max_s = 0;
  double stddev_s = 0;
};

/// Keeps the last `window` arrivals and summarises their periods.
class PeriodStats {
 public:
  explicit PeriodStats(size_t window) : window_(window < 2 ? 2 : window) {}
  void add(int64_t arrival_ns);
  [[nodiscard]] PeriodSummary summary() const;

 private:
  size_t window_;
  std::deque<int64_t> arrivals_ns_;
};

}  // namespace conbe::monitor
