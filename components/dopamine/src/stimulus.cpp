#include "conbe/dopamine/stimulus.hpp"

#include <algorithm>
#include <cmath>

namespace conbe::dopamine {

const char* to_string(Condition c) {
  switch (c) {
    case Condition::None: return "none";
    case Condition::LikingFirstSeen: return "liking_first_seen";
    case Condition::LikingDistanceChanged: return "liking_distance_changed";
    case Condition::LikingUnmoved: return "liking_unmoved";
    case Condition::LikingBall: return "liking_ball";
    case Condition::Disliking: return "disliking";
    case Condition::BothBlueNearer: return "both_blue_nearer";
    case Condition::BothGreenNearer: return "both_green_nearer";
  }
  return "?";
}

StimulusVariables first_seen(double feeling_dist_cm, double movement_dist_m, double zeta_min) {
  StimulusVariables s;
  s.omega_n_rad_s = 10.0;                                                            // eq. 4-10
  s.zeta = std::max(zeta_min, 0.1 + feeling_dist_cm / 10.0 - 5.0 * movement_dist_m);  // eq. 4-11
  s.t_c_s = 60.0 + 60.0 * ((50.0 - feeling_dist_cm) / 100.0 + movement_dist_m);       // eq. 4-12
  s.t_c_s = std::max(s.t_c_s, 1e-3);
  return s;
}

double diff_value(double feeling_dist_back_cm, double feeling_dist_cm) {
  return std::exp((feeling_dist_back_cm - feeling_dist_cm) / 50.0);  // eq. 4-13
}

StimulusVariables distance_changed(double diff) {
  return {10.0, 30.0 / diff, diff};  // eqs. 4-14, 4-15, 4-16
}

StimulusVariables sustained() { return {20.0, 15.0, 0.05}; }

double ratio_green_to_blue(double dist_green_cm, double dist_blue_cm) {
  return dist_green_cm / dist_blue_cm;  // eq. 4-17
}

}  // namespace conbe::dopamine
