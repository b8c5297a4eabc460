#include "conbe/dopamine/dopamine_response.hpp"

#include <cmath>

namespace conbe::dopamine {
namespace {

double seconds(int64_t dt_ns) { return static_cast<double>(dt_ns) * 1e-9; }

}  // namespace

void DopamineResponse::reset() { *this = DopamineResponse{}; }

void DopamineResponse::trigger(int64_t t_ns, const StimulusVariables& stimulus) {
  advance(t_ns);
  if (phase_ == Phase::Falling) state_.dy_per_s = -state_.y / stimulus_.t_c_s;  // slope of (4-7) where it stands
  stimulus_ = stimulus;
  phase_ = Phase::Rising;
  rise_end_ns_ = t_ns + static_cast<int64_t>(std::llround(peak_time_s(stimulus.omega_n_rad_s, stimulus.zeta) * 1e9));  // eqs. 4-5, 4-6
}

void DopamineResponse::set_time_constant(int64_t t_ns, double t_c_s) {
  advance(t_ns);
  if (phase_ == Phase::Falling) {
    y_peak_ = state_.y;
    fall_start_ns_ = t_ns;
    state_.dy_per_s = -state_.y / t_c_s;
  }
  stimulus_.t_c_s = t_c_s;
}

double DopamineResponse::advance(int64_t t_ns) {
  if (!t_ns_ || t_ns < *t_ns_) {
    t_ns_ = t_ns;
    return state_.y;
  }
  if (phase_ == Phase::Rising) {
    // Rising part: (4-1) with the unit step x = 1, solved exactly (4-2..4-4), until the peak time.
    const int64_t until = std::min(t_ns, rise_end_ns_);
    state_ = propagate(state_, stimulus_.omega_n_rad_s, stimulus_.zeta, 1.0, seconds(until - *t_ns_));
    *t_ns_ = until;
    if (t_ns >= rise_end_ns_) {
      phase_ = Phase::Falling;
      y_peak_ = state_.y;
      fall_start_ns_ = rise_end_ns_;
    }
  }
  if (phase_ == Phase::Falling) {
    state_.y = y_peak_ * std::exp(-seconds(t_ns - fall_start_ns_) / stimulus_.t_c_s);  // eq. 4-7
    state_.dy_per_s = -state_.y / stimulus_.t_c_s;
    if (std::fabs(state_.y) < 1e-12) {
      phase_ = Phase::Idle;
      state_ = {};
    }
  }
  *t_ns_ = t_ns;
  return state_.y;
}

}  // namespace conbe::dopamine
