#include "conbe/dopamine/dopamine_model.hpp"

#include <algorithm>
#include <cmath>

namespace conbe::dopamine {

DopamineModel::DopamineModel(DopamineConfig config) : config_(config) {}

void DopamineModel::reset() {
  positive_.reset();
  negative_.reset();
  last_stamp_ns_.reset();
  green_seen_ = blue_seen_ = false;
  green_ref_cm_ = blue_ref_cm_ = 0.0;
}

DopamineOutput DopamineModel::update(const HandObservation& obs) {
  time_reset_ = false;
  if (last_stamp_ns_ && obs.stamp_ns < *last_stamp_ns_) {
    reset();
    time_reset_ = true;
  }
  last_stamp_ns_ = obs.stamp_ns;
  const int64_t t = obs.stamp_ns;
  positive_.advance(t);
  negative_.advance(t);

  // Liking object (green): first match wins (see the header).
  Condition green_condition = Condition::None;
  const ObjectObservation& g = obs.green;
  if (g.present) {
    if (!green_seen_) {
      green_condition = Condition::LikingFirstSeen;
      positive_.trigger(t, first_seen(g.feeling_distance_cm, config_.movement_dist_m, config_.zeta_min));  // 4-10..4-12
      green_ref_cm_ = g.feeling_distance_cm;
    } else if (std::fabs(green_ref_cm_ - g.feeling_distance_cm) >= config_.distance_change_threshold_cm) {
      green_condition = Condition::LikingDistanceChanged;
      positive_.trigger(t, distance_changed(diff_value(green_ref_cm_, g.feeling_distance_cm)));  // 4-13..4-16
      green_ref_cm_ = g.feeling_distance_cm;
    } else if (!g.moved) {
      green_condition = Condition::LikingUnmoved;
      positive_.trigger(t, sustained());
    } else if (g.ball) {
      green_condition = Condition::LikingBall;
      positive_.trigger(t, sustained());
    }
  }
  green_seen_ = g.present;

  // Disliking object (blue), every frame it is present.
  Condition blue_condition = Condition::None;
  const ObjectObservation& b = obs.blue;
  if (b.present) {
    if (!blue_seen_) blue_ref_cm_ = b.feeling_distance_cm;
    StimulusVariables s = distance_changed(diff_value(blue_ref_cm_, b.feeling_distance_cm));  // 4-13..4-16
    if (std::fabs(blue_ref_cm_ - b.feeling_distance_cm) >= config_.distance_change_threshold_cm)
      blue_ref_cm_ = b.feeling_distance_cm;
    blue_condition = Condition::Disliking;
    if (g.present) {
      const double ratio = ratio_green_to_blue(std::max(g.feeling_distance_cm, config_.min_distance_cm),
                                               std::max(b.feeling_distance_cm, config_.min_distance_cm));  // 4-17
      if (ratio >= 1.0) {
        blue_condition = Condition::BothBlueNearer;
        s = sustained();
      } else {
        blue_condition = Condition::BothGreenNearer;
        s.t_c_s *= ratio;  // eq. 4-18
      }
    }
    negative_.trigger(t, s);
  }
  blue_seen_ = b.present;

  DopamineOutput out;
  out.positive = positive_.value();
  out.negative = -negative_.value();
  out.total = out.positive + out.negative;
  // The waveform this frame is about: the blue one when a blue condition fired, else the green one
  // when a green condition fired, else the larger of the two.
  const bool report_negative = blue_condition != Condition::None ||
                               (green_condition == Condition::None && negative_.value() > positive_.value());
  const DopamineResponse& r = report_negative ? negative_ : positive_;
  out.condition = blue_condition != Condition::None ? blue_condition : green_condition;
  out.stimulus = r.stimulus();
  out.phase = r.phase();
  return out;
}

}  // namespace conbe::dopamine
