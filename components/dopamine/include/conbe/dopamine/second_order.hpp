#pragma once
// The second-order system  y'' + 2 zeta omega_n y' + omega_n^2 y = omega_n^2 x  of eq. (4-1), solved in
// closed form. Shared by the dopamine's rising part (4-1..4-6) and by the motivation (4-19).
//
// Time is in seconds throughout (the thesis does not say; see docs/recognition.md).

namespace conbe::dopamine {

struct SecondOrderState {
  double y = 0.0;       // output
  double dy_per_s = 0.0;  // its derivative, 1/s
};

/// Exact propagation of (4-1) over `dt_s` >= 0 with the input `x` held constant: the homogeneous
/// solution of each damping case plus the particular solution x. Deterministic, no step size; stable
/// for large zeta (the overdamped case is written with its two real exponents, never cosh * exp).
[[nodiscard]] SecondOrderState propagate(const SecondOrderState& state, double omega_n_rad_s, double zeta, double x,
                                         double dt_s);

/// The unit-step responses from rest as the thesis writes them:
/// eq. 4-2 (zeta < 1), eq. 4-3 (zeta = 1), eq. 4-4 (zeta > 1). In (4-4) the thesis prints the
/// exponent as -omega_n t; the solution of (4-1) needs -zeta omega_n t (a typo, as (4-2) shows).
[[nodiscard]] double step_response_underdamped(double t_s, double omega_n_rad_s, double zeta);  // eq. 4-2
[[nodiscard]] double step_response_critical(double t_s, double omega_n_rad_s);                  // eq. 4-3
[[nodiscard]] double step_response_overdamped(double t_s, double omega_n_rad_s, double zeta);   // eq. 4-4
/// The one of the three that applies to `zeta`.
[[nodiscard]] double step_response(double t_s, double omega_n_rad_s, double zeta);

/// Peak time: eq. 4-5 (zeta < 1, the true first maximum) and eq. 4-6 (zeta >= 1, 2 pi / omega_n: the
/// response has no maximum, this is where the thesis ends the rise).
[[nodiscard]] double peak_time_s(double omega_n_rad_s, double zeta);

}  // namespace conbe::dopamine
