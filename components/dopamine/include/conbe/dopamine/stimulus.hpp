#pragma once
// The stimulus variables (omega_n, zeta, T_c) of thesis §4.1.2.3 and the equations that set them per
// condition (§4.1.2.5, eqs. 4-10..4-18). Distances are feeling distances in cm (the thesis unit).

#include <cstdint>

namespace conbe::dopamine {

struct StimulusVariables {
  double omega_n_rad_s = 10.0;
  double zeta = 1.0;
  double t_c_s = 1.0;  // time constant of the falling exponential (4-7)
};

/// Which condition of §4.1.2.5 set the stimulus variables. The values are those of
/// conbe_msgs/Dopamine.condition. Priorities: see DopamineModel.
enum class Condition : uint8_t {
  None = 0,                   // nothing triggered this frame (the active response runs its course)
  LikingFirstSeen = 1,        // eqs. 4-10, 4-11, 4-12
  LikingDistanceChanged = 2,  // eqs. 4-13..4-16
  LikingUnmoved = 3,          // omega_n = 20, zeta = 15, T_c = 0.05
  LikingBall = 4,             // omega_n = 20, zeta = 15, T_c = 0.05
  Disliking = 5,              // blue alone: eqs. 4-13..4-16 (negative dopamine)
  BothBlueNearer = 6,         // green and blue, Ratio of GtoB >= 1 (4-17): omega_n = 20, zeta = 15, T_c = 0.05
  BothGreenNearer = 7,        // green and blue, Ratio of GtoB < 1: (4-14..4-16) with T_c scaled by (4-18)
};

[[nodiscard]] const char* to_string(Condition c);

/// eqs. 4-10, 4-11, 4-12: the liking object seen for the first time. `movement_dist_m` is the
/// movable range of the arm (see DopamineConfig); zeta is kept >= zeta_min (4-11 can go negative).
[[nodiscard]] StimulusVariables first_seen(double feeling_dist_cm, double movement_dist_m, double zeta_min);

/// eq. 4-13: diff value = exp((Feeling dist back - Feeling dist) / 50).
[[nodiscard]] double diff_value(double feeling_dist_back_cm, double feeling_dist_cm);

/// eqs. 4-14, 4-15, 4-16: omega_n = 10, zeta = 30 / diff, T_c = diff.
[[nodiscard]] StimulusVariables distance_changed(double diff);

/// The sustained conditions (unmoved, ball, blue nearer): omega_n = 20, zeta = 15, T_c = 0.05.
[[nodiscard]] StimulusVariables sustained();

/// eq. 4-17: Ratio of GtoB = Dist Green / Dist Blue.
[[nodiscard]] double ratio_green_to_blue(double dist_green_cm, double dist_blue_cm);

}  // namespace conbe::dopamine
