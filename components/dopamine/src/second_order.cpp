#include "conbe/dopamine/second_order.hpp"

#include <cmath>
#include <numbers>

namespace conbe::dopamine {
namespace {

constexpr double kCriticalBand = 1e-9;  // |zeta - 1| below this is the critical case (4-3)

}  // namespace

SecondOrderState propagate(const SecondOrderState& s, double w, double zeta, double x, double t) {
  if (t <= 0.0) return s;
  const double e0 = s.y - x;  // error to the input; e'' + 2 zeta w e' + w^2 e = 0
  const double v0 = s.dy_per_s;
  SecondOrderState out;
  if (std::fabs(zeta - 1.0) < kCriticalBand) {  // eq. 4-3's case
    const double E = std::exp(-w * t);
    const double b = v0 + w * e0;
    out.y = x + E * (e0 + b * t);
    out.dy_per_s = E * (v0 - w * b * t);
  } else if (zeta < 1.0) {  // eq. 4-2's case
    const double sigma = zeta * w;
    const double wd = w * std::sqrt(1.0 - zeta * zeta);
    const double E = std::exp(-sigma * t), c = std::cos(wd * t), sn = std::sin(wd * t);
    out.y = x + E * (e0 * c + (v0 + sigma * e0) / wd * sn);
    out.dy_per_s = E * (v0 * c - (sigma * v0 + w * w * e0) / wd * sn);
  } else {  // eq. 4-4's case, as two real exponents r1 > r2 (r1 written without cancellation)
    const double sigma = zeta * w;
    const double wh = w * std::sqrt(zeta * zeta - 1.0);
    const double r2 = -sigma - wh;
    const double r1 = -(w * w) / (sigma + wh);  // = -sigma + wh, since r1 r2 = w^2
    const double A = (v0 - r2 * e0) / (r1 - r2);
    const double B = (r1 * e0 - v0) / (r1 - r2);
    const double E1 = std::exp(r1 * t), E2 = std::exp(r2 * t);
    out.y = x + A * E1 + B * E2;
    out.dy_per_s = A * r1 * E1 + B * r2 * E2;
  }
  return out;
}

double step_response_underdamped(double t, double w, double zeta) {  // eq. 4-2
  const double r = std::sqrt(1.0 - zeta * zeta);
  return 1.0 - std::exp(-zeta * w * t) * (std::cos(r * w * t) + zeta / r * std::sin(r * w * t));
}

double step_response_critical(double t, double w) {  // eq. 4-3
  return 1.0 - std::exp(-w * t) * (1.0 + w * t);
}

double step_response_overdamped(double t, double w, double zeta) {  // eq. 4-4 (exponent -zeta w t, see header)
  // e^{-zeta w t} cosh(r w t) and e^{-zeta w t} sinh(r w t) expanded into exponentials of the sums, the
  // same expression without the overflow of cosh/sinh for long times (zeta w t > 700).
  const double r = std::sqrt(zeta * zeta - 1.0);
  const double plus = std::exp((r - zeta) * w * t), minus = std::exp((-r - zeta) * w * t);
  return 1.0 - (0.5 * (plus + minus) + zeta / r * 0.5 * (plus - minus));
}

double step_response(double t, double w, double zeta) {
  if (std::fabs(zeta - 1.0) < kCriticalBand) return step_response_critical(t, w);
  return zeta < 1.0 ? step_response_underdamped(t, w, zeta) : step_response_overdamped(t, w, zeta);
}

double peak_time_s(double w, double zeta) {
  if (zeta < 1.0) return std::numbers::pi / (w * std::sqrt(1.0 - zeta * zeta));  // eq. 4-5
  return 2.0 * std::numbers::pi / w;                                             // eq. 4-6
}

}  // namespace conbe::dopamine
