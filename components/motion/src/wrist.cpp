#include "conbe/motion/wrist.hpp"

#include <cmath>
#include <numbers>

namespace conbe::motion {

namespace {
double wrap_pi(double a) {
  while (a > std::numbers::pi) a -= 2.0 * std::numbers::pi;
  while (a <= -std::numbers::pi) a += 2.0 * std::numbers::pi;
  return a;
}
}  // namespace

WristAngles wrist_angles(const Eigen::Vector3d& target_m, const ArmGeometry& geometry, const JointLimit& roll5,
                         const JointLimit& pitch6, double current5_rad, double current6_rad) {
  constexpr double kEps = 1e-9;
  WristAngles out;
  const double x = target_m.x() - geometry.l5_m;  // relative to the wrist pitch centre (3-5)
  const double y = target_m.y();
  const double z = target_m.z();
  const double rho = std::hypot(y, z);
  const double r = std::hypot(x, rho);
  if (!std::isfinite(r) || r < kEps) {
    out.theta5_rad = roll5.clamp(current5_rad);
    out.theta6_rad = pitch6.clamp(current6_rad);
    out.in_range = roll5.contains(current5_rad) && pitch6.contains(current6_rad);
    return out;
  }
  // eq. 3-9: the roll that brings the target into the pitch plane (y = 0, z >= 0).
  const double t5a = rho < kEps ? current5_rad : std::atan2(-y, z);
  // eq. 3-10: the pitch from the forearm axis to the target.
  const double t6a = std::atan2(rho, x);
  // The equivalent pair: roll half a turn further and pitch the other way.
  const double t5b = wrap_pi(t5a + std::numbers::pi);
  const double t6b = -t6a;
  const bool a_ok = roll5.contains(t5a) && pitch6.contains(t6a);
  const bool b_ok = roll5.contains(t5b) && pitch6.contains(t6b);
  if (a_ok && (!b_ok || std::abs(t5a) <= std::abs(t5b))) {
    out = {t5a, t6a, true};
  } else if (b_ok) {
    out = {t5b, t6b, true};
  } else {
    // Out of the wrist's range (Fig. 3-17 b): the nearer pair, clamped.
    const double da = std::abs(roll5.clamp(t5a) - t5a) + std::abs(pitch6.clamp(t6a) - t6a);
    const double db = std::abs(roll5.clamp(t5b) - t5b) + std::abs(pitch6.clamp(t6b) - t6b);
    if (da <= db) {
      out = {roll5.clamp(t5a), pitch6.clamp(t6a), false};
    } else {
      out = {roll5.clamp(t5b), pitch6.clamp(t6b), false};
    }
  }
  return out;
}

}  // namespace conbe::motion
