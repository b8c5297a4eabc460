// Step response of (4-19): steady state twice the input, overshoot as zeta predicts.

#include "conbe/motivation/motivation_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using conbe::motivation::MotivationConfig;
using conbe::motivation::MotivationModel;

constexpr int64_t kFrameNs = 33333333;

struct Run {
  double final_value = 0, max_value = 0;
};

Run step(double zeta, double input, double seconds) {
  MotivationModel m({2.0, zeta, 2.0});
  Run r;
  for (int64_t t = 0; t <= static_cast<int64_t>(seconds * 1e9); t += kFrameNs) {
    const auto out = m.update(t, input);
    r.final_value = out.value;
    r.max_value = std::max(r.max_value, out.value);
  }
  return r;
}

TEST(Motivation, SteadyStateIsTwiceTheInput) {
  for (double zeta : {0.3, 0.7, 1.0, 2.0}) {
    EXPECT_NEAR(step(zeta, 1.0, 40.0).final_value, 2.0, 1e-6) << zeta;
    EXPECT_NEAR(step(zeta, -0.5, 40.0).final_value, -1.0, 1e-6) << zeta;
  }
}

TEST(Motivation, OvershootAsZetaPredicts) {
  for (double zeta : {0.2, 0.5, 0.7}) {
    // Percent overshoot of a second-order step: exp(-pi zeta / sqrt(1 - zeta^2)). Sampled at 30 fps,
    // the discrete maximum is within (omega_d * dt)^2 of the true one.
    const double expected = 2.0 * (1.0 + std::exp(-std::numbers::pi * zeta / std::sqrt(1.0 - zeta * zeta)));
    EXPECT_NEAR(step(zeta, 1.0, 20.0).max_value, expected, 2e-3) << zeta;
  }
  EXPECT_LE(step(1.0, 1.0, 20.0).max_value, 2.0);  // critically damped: no overshoot
  EXPECT_LE(step(1.5, 1.0, 20.0).max_value, 2.0);
}

TEST(Motivation, FlagsFollowValueAndSlope) {
  MotivationModel m;
  m.update(0, 1.0);
  const auto rising = m.update(kFrameNs, 1.0);
  EXPECT_TRUE(rising.value_positive);
  EXPECT_TRUE(rising.slope_positive);
  for (int i = 2; i < 300; ++i) m.update(i * kFrameNs, -1.0);
  const auto low = m.update(300 * kFrameNs, -1.0);
  EXPECT_FALSE(low.value_positive);
}

TEST(Motivation, ZeroOrderHoldIsExact) {
  // Extra samples of the same held value do not change the result: exact propagation, no step size.
  MotivationModel a, b;
  a.update(0, 0.8);
  b.update(0, 0.8);
  for (int i = 1; i <= 10; ++i) b.update(i * 100'000'000, 0.8);
  EXPECT_NEAR(a.update(1'000'000'000, 0.0).value, b.update(1'000'000'000, 0.0).value, 1e-12);
}

TEST(Motivation, RejectsBadParameters) {
  EXPECT_THROW(MotivationModel(MotivationConfig{0.0, 0.7, 2.0}), std::invalid_argument);
  EXPECT_THROW(MotivationModel(MotivationConfig{2.0, -1.0, 2.0}), std::invalid_argument);
}

}  // namespace
