#include "conbe/motivation/motivation_model.hpp"

#include <stdexcept>

namespace conbe::motivation {

MotivationModel::MotivationModel(MotivationConfig config) : config_(config) {
  if (!(config_.omega_n_rad_s > 0.0)) throw std::invalid_argument("motivation: omega_n must be > 0");
  if (!(config_.zeta >= 0.0)) throw std::invalid_argument("motivation: zeta must be >= 0");
}

void MotivationModel::reset() {
  state_ = {};
  last_stamp_ns_.reset();
  held_dopamine_ = 0.0;
}

MotivationOutput MotivationModel::update(int64_t stamp_ns, double total_dopamine) {
  time_reset_ = false;
  if (last_stamp_ns_ && stamp_ns < *last_stamp_ns_) {
    reset();
    time_reset_ = true;
  }
  if (last_stamp_ns_) {
    const double dt_s = static_cast<double>(stamp_ns - *last_stamp_ns_) * 1e-9;
    // eq. 4-19 with the previous dopamine held over [last, now].
    state_ = conbe::dopamine::propagate(state_, config_.omega_n_rad_s, config_.zeta, config_.gain * held_dopamine_, dt_s);
  }
  last_stamp_ns_ = stamp_ns;
  held_dopamine_ = total_dopamine;
  MotivationOutput out;
  out.value = state_.y;
  out.slope_per_s = state_.dy_per_s;
  out.value_positive = out.value > 0.0;
  out.slope_positive = out.slope_per_s > 0.0;
  return out;
}

}  // namespace conbe::motivation
