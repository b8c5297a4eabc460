#include "conbe/runtime/time.hpp"

#include <gtest/gtest.h>

TEST(Time, RoundTripsNanoseconds) {
  for (int64_t ns : {int64_t{0}, int64_t{1}, int64_t{999'999'999}, int64_t{1'000'000'000}, int64_t{1'702'000'000'123'456'789},
                     int64_t{-1}, int64_t{-1'500'000'000}}) {
    EXPECT_EQ(conbe::rt::to_ns(conbe::rt::time_from_ns(ns)), ns);
  }
  const auto t = conbe::rt::time_from_ns(-1);
  EXPECT_EQ(t.sec(), -1);
  EXPECT_EQ(t.nanosec(), 999'999'999u);
}

TEST(Time, ConvertsSeconds) {
  EXPECT_DOUBLE_EQ(conbe::rt::to_seconds(conbe::rt::time_from_seconds(12.25)), 12.25);
  EXPECT_EQ(conbe::rt::to_ns(conbe::rt::time_from_seconds(1.0 / 30.0)), 33'333'333);
}
