// The closed forms of the rising dopamine (4-2, 4-3, 4-4) and the peak times (4-5, 4-6) against a
// numeric step response of (4-1) (RK4, 1e-5 s steps).

#include "conbe/dopamine/second_order.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace {

using conbe::dopamine::SecondOrderState;

struct Rk4 {
  double w, zeta, x;
  SecondOrderState s{};
  void step(double h) {
    auto f = [&](const SecondOrderState& q) {
      return SecondOrderState{q.dy_per_s, w * w * (x - q.y) - 2 * zeta * w * q.dy_per_s};  // eq. 4-1
    };
    auto add = [](const SecondOrderState& a, const SecondOrderState& b, double k) {
      return SecondOrderState{a.y + k * b.y, a.dy_per_s + k * b.dy_per_s};
    };
    const auto k1 = f(s), k2 = f(add(s, k1, h / 2)), k3 = f(add(s, k2, h / 2)), k4 = f(add(s, k3, h));
    s.y += h / 6 * (k1.y + 2 * k2.y + 2 * k3.y + k4.y);
    s.dy_per_s += h / 6 * (k1.dy_per_s + 2 * k2.dy_per_s + 2 * k3.dy_per_s + k4.dy_per_s);
  }
};

struct Case {
  double w, zeta;
};

void PrintTo(const Case& c, std::ostream* os) { *os << "omega_n=" << c.w << " zeta=" << c.zeta; }

class StepResponse : public ::testing::TestWithParam<Case> {};

TEST_P(StepResponse, ClosedFormMatchesNumericToOneMillionth) {
  const auto [w, zeta] = GetParam();
  Rk4 rk{w, zeta, 1.0};
  const double h = 1e-5;
  const double t_end = 2.0 * conbe::dopamine::peak_time_s(w, zeta) + 1.0;
  double max_err = 0.0;
  for (int i = 1; i * h <= t_end; ++i) {
    rk.step(h);
    if (i % 100 == 0) max_err = std::max(max_err, std::fabs(rk.s.y - conbe::dopamine::step_response(i * h, w, zeta)));
  }
  EXPECT_LT(max_err, 1e-6) << "w=" << w << " zeta=" << zeta;
}

TEST_P(StepResponse, ExactPropagationMatchesClosedForm) {
  const auto [w, zeta] = GetParam();
  SecondOrderState s;
  double t = 0.0;
  // Uneven steps, as frame stamps are.
  for (int i = 0; i < 200; ++i) {
    const double dt = 0.01 + 0.005 * (i % 7);
    s = conbe::dopamine::propagate(s, w, zeta, 1.0, dt);
    t += dt;
    ASSERT_NEAR(s.y, conbe::dopamine::step_response(t, w, zeta), 1e-9) << "t=" << t;
  }
}

TEST_P(StepResponse, PeakTimeAgreesWithNumericResponse) {
  const auto [w, zeta] = GetParam();
  const double tp = conbe::dopamine::peak_time_s(w, zeta);
  if (zeta < 1.0) {
    // eq. 4-5: the first maximum of the numeric response, located where y' changes sign.
    Rk4 rk{w, zeta, 1.0};
    const double h = 1e-5;
    double t = 0.0, prev_v = 0.0;
    rk.step(h);
    t = h;
    prev_v = rk.s.dy_per_s;
    while (true) {
      rk.step(h);
      t += h;
      if (rk.s.dy_per_s < 0.0 && prev_v >= 0.0) break;
      prev_v = rk.s.dy_per_s;
      ASSERT_LT(t, 10.0 * tp);
    }
    const double t_zero = t - h * rk.s.dy_per_s / (rk.s.dy_per_s - prev_v);  // linear interpolation of y'
    EXPECT_NEAR(t_zero, tp, 1e-6);
    EXPECT_NEAR(tp, std::numbers::pi / (w * std::sqrt(1 - zeta * zeta)), 1e-12);
  } else {
    // eq. 4-6: 2 pi / omega_n; the response has no maximum before it (monotonic rise).
    EXPECT_NEAR(tp, 2.0 * std::numbers::pi / w, 1e-12);
    Rk4 rk{w, zeta, 1.0};
    const double h = 1e-5;
    const long n = static_cast<long>(tp / h);
    for (long i = 0; i < n; ++i) {
      rk.step(h);
      ASSERT_GE(rk.s.dy_per_s, -1e-12);
    }
    rk.step(tp - n * h);  // land exactly on T_p
    EXPECT_NEAR(rk.s.y, conbe::dopamine::step_response(tp, w, zeta), 1e-6);
  }
}

INSTANTIATE_TEST_SUITE_P(AllDampingCases, StepResponse,
                         ::testing::Values(Case{10.0, 0.1}, Case{10.0, 0.5}, Case{20.0, 0.9}, Case{10.0, 1.0},
                                           Case{10.0, 2.85}, Case{20.0, 15.0}, Case{10.0, 30.0}));

TEST(SecondOrder, ThesisFormsOfEachCase) {
  // eq. 4-3 as written; eqs. 4-2 and 4-4 approach it from either side.
  EXPECT_NEAR(conbe::dopamine::step_response_critical(0.3, 10.0), 1.0 - std::exp(-3.0) * 4.0, 1e-15);
  EXPECT_NEAR(conbe::dopamine::step_response_underdamped(0.3, 10.0, 0.999999), conbe::dopamine::step_response_critical(0.3, 10.0), 1e-5);
  EXPECT_NEAR(conbe::dopamine::step_response_overdamped(0.3, 10.0, 1.000001), conbe::dopamine::step_response_critical(0.3, 10.0), 1e-5);
}

TEST(SecondOrder, StableForLargeZetaAndLongTimes) {
  const auto s = conbe::dopamine::propagate({}, 10.0, 30.0, 1.0, 100.0);
  EXPECT_TRUE(std::isfinite(s.y));
  EXPECT_NEAR(s.y, 1.0, 1e-6);
}

}  // namespace
