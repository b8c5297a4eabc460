#include "conbe/monitor/period_stats.hpp"

#include <gtest/gtest.h>

TEST(PeriodStats, SummarisesRegularAndIrregularArrivals) {
  conbe::monitor::PeriodStats stats(100);
  EXPECT_EQ(stats.summary().rate_hz, 0.0);
  for (int i = 0; i < 11; ++i) stats.add(int64_t{i} * 100'000'000);  // 10 Hz
  auto s = stats.summary();
  EXPECT_NEAR(s.rate_hz, 10.0, 1e-9);
  EXPECT_NEAR(s.min_s, 0.1, 1e-12);
  EXPECT_NEAR(s.max_s, 0.1, 1e-12);
  EXPECT_NEAR(s.stddev_s, 0.0, 1e-9);

  conbe::monitor::PeriodStats jitter(3);
  jitter.add(0);
  jitter.add(100'000'000);
  jitter.add(300'000'000);
  jitter.add(400'000'000);  // the window keeps the last three: periods 0.2 and 0.1
  s = jitter.summary();
  EXPECT_EQ(s.samples, 3u);
  EXPECT_NEAR(s.min_s, 0.1, 1e-12);
  EXPECT_NEAR(s.max_s, 0.2, 1e-12);
  EXPECT_NEAR(s.stddev_s, 0.05, 1e-12);
  EXPECT_NEAR(s.rate_hz, 1.0 / 0.15, 1e-9);
}
