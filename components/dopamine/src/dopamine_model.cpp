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

  // Both objects in view: the ratio of their feeling distances (4-17) says which one is nearer, and
  // the nearer one decides (see the header).
  const ObjectObservation& g = obs.green;
  const ObjectObservation& b = obs.blue;
  const bool both = g.present && b.present;
  const double ratio = both ? ratio_green_to_blue(std::max(g.feeling_distance_cm, config_.min_distance_cm),
                                                  std::max(b.feeling_distance_cm, config_.min_distance_cm))  // 4-17
                            : 1.0;
  const bool blue_nearer = both && ratio >= 1.0;

  // Liking object (green): first match wins (see the header).
  Condition green_condition = Condition::None;
  if (g.present) {
    if (!green_seen_) {
      green_condition = Condition::LikingFirstSeen;
      StimulusVariables s = first_seen(g.feeling_distance_cm, config_.movement_dist_m, config_.zeta_min);  // 4-10..4-12
      if (blue_nearer) s.t_c_s /= ratio;  // the mirror of (4-18): the farther green's dopamine falls sooner
      positive_.trigger(t, s);
      green_ref_cm_ = g.feeling_distance_cm;
    } else if (std::fabs(green_ref_cm_ - g.feeling_distance_cm) >= config_.distance_change_threshold_cm) {
      green_condition = Condition::LikingDistanceChanged;
      StimulusVariables s = distance_changed(diff_value(green_ref_cm_, g.feeling_distance_cm));  // 4-13..4-16
      if (blue_nearer) s.t_c_s /= ratio;
      positive_.trigger(t, s);
      green_ref_cm_ = g.feeling_distance_cm;
    } else if (blue_nearer) {
      // the sustaining conditions (unmoved, a ball) are the nearer blue object's now
    } else if (!g.moved) {
      green_condition = Condition::LikingUnmoved;
      positive_.trigger(t, sustained());
    } else if (g.ball) {
      green_condition = Condition::LikingBall;
      positive_.trigger(t, sustained());
    }
  }
  green_seen_ = g.present;

  // Disliking object (blue).
  Condition blue_condition = Condition::None;
  if (b.present) {
    const bool first = !blue_seen_;
    if (first) blue_ref_cm_ = b.feeling_distance_cm;
    StimulusVariables s = distance_changed(diff_value(blue_ref_cm_, b.feeling_distance_cm));  // 4-13..4-16
    const bool changed = std::fabs(blue_ref_cm_ - b.feeling_distance_cm) >= config_.distance_change_threshold_cm;
    if (changed) blue_ref_cm_ = b.feeling_distance_cm;
    if (!g.present) {
      blue_condition = Condition::Disliking;  // every frame it is in view
      negative_.trigger(t, s);
    } else if (blue_nearer) {
      blue_condition = Condition::BothBlueNearer;  // Ratio of GtoB >= 1: "increasingly created"
      negative_.trigger(t, sustained());
    } else {
      // Ratio of GtoB < 1, the green nearer: T_c x Ratio (4-18). For T_c to act the waveform must
      // fall, so the farther blue object triggers like a liking object that is not sustained: when
      // first seen or when its distance changed, not on every frame.
      s.t_c_s *= ratio;  // eq. 4-18
      if (first || changed) {
        blue_condition = Condition::BothGreenNearer;
        negative_.trigger(t, s);
      } else if (negative_.stimulus().t_c_s > s.t_c_s) {
        negative_.set_time_constant(t, s.t_c_s);  // a sustained fall left over from when blue was nearer
      }
    }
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
