// The dopamine waveform (Fig. 4-12: 4-1..4-7) and every condition of §4.1.2.5 (4-10..4-18).

#include "conbe/dopamine/ball_shape.hpp"
#include "conbe/dopamine/dopamine_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace conbe::dopamine;

constexpr int64_t kFrameNs = 33333333;  // 30 fps

TEST(DopamineResponse, RisesAsTheStepResponseThenFallsExponentially) {
  for (const StimulusVariables s : {StimulusVariables{10.0, 0.3, 0.8}, StimulusVariables{10.0, 1.0, 0.5},
                                    StimulusVariables{20.0, 15.0, 0.05}}) {
    DopamineResponse r;
    r.advance(0);
    r.trigger(0, s);
    const double tp = peak_time_s(s.omega_n_rad_s, s.zeta);
    const double y_peak = step_response(tp, s.omega_n_rad_s, s.zeta);
    for (int64_t t = kFrameNs; t < 3'000'000'000; t += kFrameNs) {
      const double ts = t * 1e-9;
      const double y = r.advance(t);
      if (ts < tp) {
        ASSERT_NEAR(y, step_response(ts, s.omega_n_rad_s, s.zeta), 1e-9) << ts;  // eqs. 4-2..4-4
        ASSERT_EQ(r.phase(), Phase::Rising);
      } else if (r.phase() != Phase::Idle) {
        ASSERT_NEAR(y, y_peak * std::exp(-(ts - tp) / s.t_c_s), 1e-6) << ts;  // eq. 4-7 (T_p rounded to 1 ns)
        ASSERT_EQ(r.phase(), Phase::Falling);
      }
    }
    EXPECT_NEAR(r.peak_value(), y_peak, 1e-6);
  }
}

TEST(DopamineResponse, KeepsRisingWhileTriggered) {
  DopamineResponse r;
  r.advance(0);
  for (int64_t t = 0; t <= 10'000'000'000; t += kFrameNs) {
    r.advance(t);
    r.trigger(t, sustained());
  }
  EXPECT_EQ(r.phase(), Phase::Rising);
  EXPECT_GT(r.value(), 0.99);  // the held ball: "the dopamine is continuously increasing"
}

TEST(Stimulus, Equations) {
  const auto s = first_seen(50.0, 0.1, 0.05);
  EXPECT_DOUBLE_EQ(s.omega_n_rad_s, 10.0);                            // eq. 4-10
  EXPECT_DOUBLE_EQ(s.zeta, 0.1 + 5.0 - 0.5);                          // eq. 4-11
  EXPECT_DOUBLE_EQ(s.t_c_s, 60.0 + 60.0 * (0.0 + 0.1));              // eq. 4-12
  EXPECT_DOUBLE_EQ(first_seen(1.0, 0.1, 0.05).zeta, 0.05);            // (4-11) < 0 is kept at zeta_min
  EXPECT_DOUBLE_EQ(diff_value(30.0, 20.0), std::exp(0.2));            // eq. 4-13
  const auto d = distance_changed(std::exp(0.2));
  EXPECT_DOUBLE_EQ(d.omega_n_rad_s, 10.0);                            // eq. 4-14
  EXPECT_DOUBLE_EQ(d.zeta, 30.0 / std::exp(0.2));                     // eq. 4-15
  EXPECT_DOUBLE_EQ(d.t_c_s, std::exp(0.2));                           // eq. 4-16
  EXPECT_DOUBLE_EQ(ratio_green_to_blue(20.0, 40.0), 0.5);             // eq. 4-17
}

TEST(BallShape, DiscsAreBallsBoxesAreNot) {
  const BallShape shape;
  EXPECT_TRUE(is_ball(113, 13, 13, shape));    // a disc of radius 6
  EXPECT_FALSE(is_ball(169, 13, 13, shape));   // a full square: fills 4/pi of its circle
  EXPECT_FALSE(is_ball(130, 13, 10, shape));   // a 1.3:1 box
  EXPECT_FALSE(is_ball(4, 2, 2, shape));       // too small to tell
}

ObjectObservation seen(double distance_cm, bool moved = false, bool ball = false) { return {true, distance_cm, moved, ball}; }

class Model : public ::testing::Test {
 protected:
  DopamineOutput frame(ObjectObservation green, ObjectObservation blue = {}) {
    HandObservation o;
    o.stamp_ns = t_ns;
    o.green = green;
    o.blue = blue;
    t_ns += kFrameNs;
    return model.update(o);
  }
  DopamineModel model;
  int64_t t_ns = 1'000'000'000;
};

TEST_F(Model, NothingSeenIsIdle) {
  const auto out = frame({});
  EXPECT_EQ(out.condition, Condition::None);
  EXPECT_EQ(out.phase, Phase::Idle);
  EXPECT_EQ(out.total, 0.0);
}

TEST_F(Model, LikingFirstSeenUsesEq4_10To4_12) {
  frame({});
  const auto out = frame(seen(50.0));
  EXPECT_EQ(out.condition, Condition::LikingFirstSeen);
  EXPECT_DOUBLE_EQ(out.stimulus.omega_n_rad_s, 10.0);
  EXPECT_DOUBLE_EQ(out.stimulus.zeta, 4.6);
  EXPECT_DOUBLE_EQ(out.stimulus.t_c_s, 66.0);
  EXPECT_EQ(out.phase, Phase::Rising);
  EXPECT_EQ(out.positive, 0.0);  // the rise starts now
  EXPECT_GT(frame(seen(50.0)).positive, 0.0);
}

TEST_F(Model, LikingDistanceChangedUsesEq4_13To4_16) {
  frame(seen(50.0));
  EXPECT_EQ(frame(seen(49.5)).condition, Condition::LikingUnmoved);  // below the 1 cm threshold
  const auto out = frame(seen(48.0));
  EXPECT_EQ(out.condition, Condition::LikingDistanceChanged);
  const double diff = std::exp((50.0 - 48.0) / 50.0);  // Feeling dist back: the last registered distance
  EXPECT_DOUBLE_EQ(out.stimulus.zeta, 30.0 / diff);
  EXPECT_DOUBLE_EQ(out.stimulus.t_c_s, diff);
  EXPECT_EQ(frame(seen(47.5)).condition, Condition::LikingUnmoved);  // reference is now 48
}

TEST_F(Model, LikingUnmovedAndBall) {
  frame(seen(30.0));
  auto out = frame(seen(30.0, false));
  EXPECT_EQ(out.condition, Condition::LikingUnmoved);
  EXPECT_DOUBLE_EQ(out.stimulus.omega_n_rad_s, 20.0);
  EXPECT_DOUBLE_EQ(out.stimulus.zeta, 15.0);
  EXPECT_DOUBLE_EQ(out.stimulus.t_c_s, 0.05);
  out = frame(seen(30.0, true, true));  // a moving ball
  EXPECT_EQ(out.condition, Condition::LikingBall);
  EXPECT_DOUBLE_EQ(out.stimulus.zeta, 15.0);
  out = frame(seen(30.0, true, false));  // a moving non-ball: nothing triggers
  EXPECT_EQ(out.condition, Condition::None);
}

TEST_F(Model, HeldBallKeepsDopamineRisingAndItFallsWhenGone) {
  frame(seen(10.0));
  DopamineOutput out;
  for (int i = 0; i < 300; ++i) out = frame(seen(10.0, false, true));
  EXPECT_GT(out.positive, 0.95);
  EXPECT_EQ(out.phase, Phase::Rising);
  for (int i = 0; i < 30; ++i) out = frame({});
  EXPECT_EQ(out.phase, Phase::Falling);
  EXPECT_LT(out.positive, 0.01);  // T_c = 0.05 s: gone within a second
}

TEST_F(Model, DislikingAloneIsNegative) {
  DopamineOutput out;
  for (int i = 0; i < 60; ++i) out = frame({}, seen(40.0));
  EXPECT_EQ(out.condition, Condition::Disliking);
  EXPECT_DOUBLE_EQ(out.stimulus.omega_n_rad_s, 10.0);
  EXPECT_DOUBLE_EQ(out.stimulus.zeta, 30.0);  // unchanged distance: diff = 1
  EXPECT_LT(out.negative, 0.0);
  EXPECT_EQ(out.positive, 0.0);
  EXPECT_DOUBLE_EQ(out.total, out.negative);
  out = frame({}, seen(35.0));  // approached: diff = e^(5/50)
  EXPECT_DOUBLE_EQ(out.stimulus.zeta, 30.0 / std::exp(0.1));
}

TEST_F(Model, BothObjectsBlueNearer) {
  const auto out = frame(seen(40.0), seen(20.0));  // Ratio of GtoB = 2 >= 1
  EXPECT_EQ(out.condition, Condition::BothBlueNearer);
  EXPECT_DOUBLE_EQ(out.stimulus.omega_n_rad_s, 20.0);
  EXPECT_DOUBLE_EQ(out.stimulus.zeta, 15.0);
  EXPECT_DOUBLE_EQ(out.stimulus.t_c_s, 0.05);
}

TEST_F(Model, BothObjectsGreenNearerScalesTc) {
  const auto out = frame(seen(20.0), seen(40.0));  // ratio 0.5 < 1
  EXPECT_EQ(out.condition, Condition::BothGreenNearer);
  EXPECT_DOUBLE_EQ(out.stimulus.t_c_s, 1.0 * 0.5);  // eq. 4-18 on (4-16) with diff = 1
  EXPECT_DOUBLE_EQ(out.stimulus.zeta, 30.0);
}

// Issue 12: with both in view the nearer object decides (4-17, 4-18): its waveform is sustained, the
// farther one's falls, so the total takes the nearer one's sign instead of cancelling out.
TEST_F(Model, TwoObjectsTheNearerDecidesAndTheSignFollowsACrossing) {
  DopamineOutput out;
  for (int i = 0; i < 90; ++i) out = frame(seen(15.0, false, true), seen(40.0));  // green nearer
  EXPECT_GT(out.positive, 0.8);
  EXPECT_GT(out.negative, -0.05);  // the farther blue fell with T_c x Ratio (4-18)
  EXPECT_GT(out.total, 0.75);
  for (int i = 0; i < 90; ++i) out = frame(seen(40.0, false, true), seen(15.0));  // crossed over: blue nearer
  EXPECT_EQ(out.condition, Condition::BothBlueNearer);
  EXPECT_LT(out.negative, -0.8);
  EXPECT_LT(out.positive, 0.05);  // the green's sustaining conditions are the nearer blue's now
  EXPECT_LT(out.total, -0.75);
}

TEST_F(Model, FartherBlueTriggersOnlyWhenFirstSeenOrMoved) {
  EXPECT_EQ(frame(seen(20.0), seen(40.0)).condition, Condition::BothGreenNearer);  // first seen
  EXPECT_EQ(frame(seen(20.0), seen(40.0)).condition, Condition::LikingUnmoved);    // blue unchanged: no trigger
  EXPECT_EQ(frame(seen(20.0), seen(38.0)).condition, Condition::BothGreenNearer);  // blue moved 2 cm
}

TEST_F(Model, PositiveAndNegativeSumToTotal) {
  DopamineOutput out;
  for (int i = 0; i < 90; ++i) out = frame(seen(20.0, false, true), seen(45.0));
  EXPECT_GT(out.positive, 0.0);
  EXPECT_LT(out.negative, 0.0);
  EXPECT_DOUBLE_EQ(out.total, out.positive + out.negative);
}

TEST_F(Model, StampGoingBackResets) {
  for (int i = 0; i < 30; ++i) frame(seen(20.0));
  t_ns = 0;
  const auto out = frame({});
  EXPECT_TRUE(model.was_reset_by_time());
  EXPECT_EQ(out.total, 0.0);
}

TEST_F(Model, DependsOnStampsOnly) {
  DopamineModel a, b;
  double last_a = 0, last_b = 0;
  for (int i = 0; i < 200; ++i) {
    HandObservation o;
    o.stamp_ns = 1'000'000'000 + i * kFrameNs;
    o.green = i > 10 ? seen(50.0 - 0.2 * i, false, true) : ObjectObservation{};
    last_a = a.update(o).total;
    last_b = b.update(o).total;
  }
  EXPECT_EQ(last_a, last_b);  // bit for bit
}

}  // namespace
