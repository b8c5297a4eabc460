#include "conbe/eyes/eyes_state.hpp"

#include <cmath>

namespace conbe::eyes {

EyesState::EyesState(EyesConfig config) : config_(config) {}

void EyesState::advance(double stamp_s) {
  if (!std::isfinite(stamp_s)) return;
  if (!started_) {
    started_ = true;
    t_s_ = stamp_s;
    t_start_s_ = stamp_s;
    return;
  }
  if (stamp_s > t_s_) t_s_ = stamp_s;  // an older stamp never moves time back
}

void EyesState::on_emotion(std::optional<Emotion> emotion, double stamp_s) {
  advance(stamp_s);
  if (emotion) emotion_ = *emotion;
}

void EyesState::on_target(std::optional<Target> target, double stamp_s) {
  advance(stamp_s);
  target_ = target;
}

void EyesState::on_head_frame(const std::array<std::optional<Gaze>, 3>& blobs, double stamp_s) {
  advance(stamp_s);
  if (!std::isfinite(stamp_s) || stamp_s < t_s_) return;
  std::optional<Gaze> seen;
  if (target_) {
    seen = blobs[static_cast<std::size_t>(*target_)];
  } else {
    for (const auto& b : blobs) {  // no behavior yet: whatever is there, green first
      if (b) {
        seen = b;
        break;
      }
    }
  }
  if (seen && std::isfinite(seen->x) && std::isfinite(seen->y)) {
    const double k = config_.gaze_smoothing;
    gaze_.x += k * (seen->x - gaze_.x);
    gaze_.y += k * (seen->y - gaze_.y);
    gaze_seen_s_ = stamp_s;
  } else if (stamp_s - gaze_seen_s_ > config_.gaze_timeout_s) {
    gaze_.x *= 1.0 - config_.gaze_smoothing;  // drift back to straight ahead
    gaze_.y *= 1.0 - config_.gaze_smoothing;
  }
}

EyesPose EyesState::pose() const {
  EyesPose p;
  p.emotion = emotion_;
  p.gaze = gaze_;
  if (started_ && config_.blink_period_s > 0.0) {
    const double phase = std::fmod(t_s_ - t_start_s_, config_.blink_period_s);
    const double start = config_.blink_period_s - config_.blink_duration_s;
    if (phase >= start && config_.blink_duration_s > 0.0) {
      const double u = (phase - start) / config_.blink_duration_s;  // 0..1 through the blink
      p.blink = 1.0 - std::abs(2.0 * u - 1.0);                       // close, then open
    }
  }
  return p;
}

}  // namespace conbe::eyes
