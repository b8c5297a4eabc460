#include "conbe/motion/motion_controller.hpp"

#include <cmath>
#include <numbers>

namespace conbe::motion {

namespace {

PostureConfig posture_config(const MotionConfig& c) {
  c.check();
  PostureConfig p;
  p.geometry = c.arm;
  for (std::size_t i = 0; i < 6; ++i) p.limits[i] = c.arm_joints[i];
  p.elbow_step_rad = c.elbow_step_rad;
  p.shoulder_step_rad = c.shoulder_step_rad;
  p.reach_tolerance_m = c.reach_tolerance_m;
  return p;
}

std::vector<double> homes(const std::vector<JointLimit>& joints) {
  std::vector<double> out;
  for (const auto& j : joints) out.push_back(j.home_rad);
  return out;
}

}  // namespace

MotionController::MotionController(MotionConfig config)
    : config_(std::move(config)),
      posture_(posture_config(config_)),
      arm_(config_.arm_joints, config_.max_acceleration_rad_s2),
      head_(config_.head_joints, config_.max_acceleration_rad_s2),
      arm_before_(arm_),
      head_before_(head_),
      hold_arm_rad_(homes(config_.arm_joints)),
      arm_goal_rad_(homes(config_.arm_joints)),
      head_goal_rad_(homes(config_.head_joints)) {}

std::optional<Primitive> MotionController::primitive() const {
  if (!behavior_) return std::nullopt;
  return primitive_of(*behavior_);
}

double MotionController::speed_scale() const { return config_.emotion_speed_scale[static_cast<std::size_t>(emotion_)]; }

std::vector<double> MotionController::arm_speed_rad_s() const {
  std::vector<double> out;
  for (const auto& j : config_.arm_joints) out.push_back(j.max_velocity_rad_s * speed_scale());
  return out;
}

std::vector<double> MotionController::head_speed_rad_s() const {
  std::vector<double> out;
  for (const auto& j : config_.head_joints) out.push_back(j.max_velocity_rad_s * speed_scale());
  return out;
}

ArmAngles MotionController::current_arm_angles() const {
  ArmAngles a;
  for (std::size_t i = 0; i < 6; ++i) a[i] = arm_.position_rad()[i];
  return a;
}

bool MotionController::on_behavior(std::optional<Behavior> behavior, double stamp_s) {
  if (!std::isfinite(stamp_s)) return false;
  if (behavior != behavior_) {
    behavior_ = behavior;
    enter_primitive();
  }
  return update(stamp_s);
}

bool MotionController::on_emotion(std::optional<Emotion> emotion, double stamp_s) {
  if (!std::isfinite(stamp_s)) return false;
  if (emotion) emotion_ = *emotion;
  return update(stamp_s);
}

bool MotionController::on_features(Camera camera, const CameraView& view, double stamp_s) {
  if (!std::isfinite(stamp_s)) return false;
  auto& slots = sightings_[static_cast<std::size_t>(camera)];
  const ArmAngles arm_now = current_arm_angles();
  const auto& head_now = head_.position_rad();
  for (std::size_t k = 0; k < kColorClassCount; ++k) {
    auto& slot = slots[k];
    if (slot && slot->stamp_s > stamp_s) continue;  // an older frame never replaces a newer one
    const auto& blob = view.classes[k];
    if (!blob) continue;  // not in this frame: the sighting ages out after observation_timeout_s
    std::optional<Eigen::Vector3d> position_base_m;
    std::optional<GazeOffset> head_goal_rad;
    double range_m = std::numeric_limits<double>::infinity();
    if (camera == Camera::Hand) {
      if (auto p = blob_position(config_.hand_camera, *blob, config_.min_range_m, config_.max_range_m)) {
        const Eigen::Vector3d base = to_base(hand_pose(arm_now, config_.arm), *p);
        if (base.allFinite()) {
          position_base_m = base;
          range_m = p->norm();
        }
      }
    } else {
      if (auto p = blob_position(config_.head_camera, *blob, config_.min_range_m, config_.max_range_m)) {
        const Eigen::Vector3d base = to_base(config_.head.camera_pose(head_now[0], head_now[1]), *p);
        if (base.allFinite()) position_base_m = base;
      }
      if (auto g = gaze_offset(config_.head_camera, *blob)) {
        GazeOffset goal{head_now[0] + config_.track_gain * g->yaw_rad, head_now[1] + config_.track_gain * g->pitch_rad};
        if (std::isfinite(goal.yaw_rad) && std::isfinite(goal.pitch_rad)) head_goal_rad = goal;
      }
    }
    if (!position_base_m && !head_goal_rad) continue;  // nothing usable in this frame
    const bool continuing = slot && stamp_s - slot->stamp_s <= config_.observation_timeout_s;
    if (!continuing) {
      slot = Sighting{};
      slot->since_s = stamp_s;
      slot->rest_since_s = stamp_s;
    }
    // Latch: the first usable frame of a sighting fixes where the object is (placed through the
    // setpoints of that frame, the "estimated angle" of Fig. 3-13); later frames of the same sighting
    // only keep it alive and report the current range, and the posture steps toward the fixed target.
    slot->stamp_s = stamp_s;
    if (!slot->position_base_m) slot->position_base_m = position_base_m;
    if (!slot->head_goal_rad) slot->head_goal_rad = head_goal_rad;
    if (position_base_m) {
      slot->range_m = range_m;
      const double lo = std::min(slot->rest_min_m, range_m);
      const double hi = std::max(slot->rest_max_m, range_m);
      if (hi - lo > config_.grasp_settle_tolerance_m) {  // it moved: the rest starts again at this frame
        slot->rest_since_s = stamp_s;
        slot->rest_min_m = slot->rest_max_m = range_m;
      } else {
        slot->rest_min_m = lo;
        slot->rest_max_m = hi;
      }
    }
  }
  return update(stamp_s);
}

bool MotionController::update(double stamp_s) {
  const std::vector<double> arm_was = arm_.position_rad();
  const std::vector<double> head_was = head_.position_rad();
  if (!started_) {
    started_ = true;
    t_last_s_ = stamp_s;
    primitive_start_s_ = stamp_s;
    compute_goals();
    return true;  // the first setpoints: the home posture
  }
  if (stamp_s > t_last_s_) {
    step_dt_s_ = std::min(stamp_s - t_last_s_, config_.max_step_s);
    t_last_s_ = stamp_s;
    arm_before_ = arm_;
    head_before_ = head_;
  } else if (stamp_s == t_last_s_ && step_dt_s_ > 0.0) {
    arm_ = arm_before_;  // re-plan the step that ended at this stamp with what just arrived
    head_ = head_before_;
  } else {
    return false;  // older than the last step: it only updated what we know
  }
  compute_goals();
  arm_.step(arm_goal_rad_, step_dt_s_, speed_scale());
  head_.step(head_goal_rad_, step_dt_s_, speed_scale());
  return arm_.position_rad() != arm_was || head_.position_rad() != head_was;
}

void MotionController::enter_primitive() {
  primitive_start_s_ = t_last_s_;
  hold_arm_rad_ = arm_.position_rad();
  arm_goal_rad_ = arm_.position_rad();
  head_goal_rad_ = head_.position_rad();
  fingers_closed_ = false;
  avoid_side_ = 0.0;
}

const MotionController::Sighting* MotionController::fresh(Camera camera, ColorClass c) const {
  const auto& slot = sightings_[static_cast<std::size_t>(camera)][static_cast<std::size_t>(c)];
  if (!slot || t_last_s_ - slot->stamp_s > config_.observation_timeout_s) return nullptr;
  return &*slot;
}

bool MotionController::in_hand(const Sighting& s) const {
  if (s.range_m <= config_.grasp_distance_m) return true;  // the hand camera sees it at the palm
  // Come to rest within reach: a ball held out to the robot stops there, whatever its size; the
  // feeling distance of (4-8, 4-9) is the calibration ball's, so a smaller ball reads farther.
  return s.range_m <= config_.grasp_reach_m && s.stamp_s - s.rest_since_s >= config_.grasp_settle_s;
}

std::optional<Eigen::Vector3d> MotionController::object_base_m(ColorClass c) const {
  if (const Sighting* s = fresh(Camera::Hand, c); s && s->position_base_m) return s->position_base_m;
  if (config_.use_head_camera_for_arm) {
    if (const Sighting* s = fresh(Camera::Head, c); s && s->position_base_m) return s->position_base_m;
  }
  return std::nullopt;
}

std::optional<Eigen::Vector3d> MotionController::target_base_m() const {
  if (!behavior_) return std::nullopt;
  return object_base_m(target_class(*behavior_));
}

void MotionController::head_track(ColorClass c) {
  const auto& slot = sightings_[static_cast<std::size_t>(Camera::Head)][static_cast<std::size_t>(c)];
  if (const Sighting* s = fresh(Camera::Head, c); s && s->head_goal_rad) {
    head_goal_rad_ = {s->head_goal_rad->yaw_rad, s->head_goal_rad->pitch_rad};
  } else if (slot && slot->head_goal_rad) {
    // Lost for longer than observation_timeout_s: look ahead again (the rest posture), so that the
    // next sighting is taken from there and repeated losses at the image edge cannot ratchet the head
    // to its limits. Within the timeout the head holds the latched goal (fresh() above).
    head_goal_rad_ = homes(config_.head_joints);
  }  // never seen in this primitive: hold where the head was
}

void MotionController::compute_goals() {
  const std::size_t fingers = 6;
  const JointLimit& finger_limit = config_.arm_joints[fingers];
  if (!behavior_) {
    arm_goal_rad_ = homes(config_.arm_joints);
    head_goal_rad_ = homes(config_.head_joints);
    return;
  }
  const ColorClass c = target_class(*behavior_);
  const auto object = object_base_m(c);
  const ArmAngles now = current_arm_angles();
  auto set_arm = [this](const ArmAngles& a) {
    for (std::size_t i = 0; i < 6; ++i) arm_goal_rad_[i] = a[i];
  };
  switch (primitive_of(*behavior_)) {
    case Primitive::LookAround: {
      arm_goal_rad_ = homes(config_.arm_joints);
      const double phase = 2.0 * std::numbers::pi * (t_last_s_ - primitive_start_s_) / config_.look_around_period_s;
      head_goal_rad_ = {config_.look_around_amplitude_rad * std::sin(phase),
                        config_.look_around_pitch_rad +
                            config_.emotion_pitch_offset_rad[static_cast<std::size_t>(emotion_)]};
      break;
    }
    case Primitive::Interest: {
      head_track(c);
      if (object) {
        const PostureResult r = posture_.solve(now, *object, PostureGoal::Point);
        last_stage_ = r.stage;
        set_arm(r.best.angles);
      }
      arm_goal_rad_[fingers] = finger_limit.min_rad;
      break;
    }
    case Primitive::Approach: {
      head_track(c);
      if (object) {
        const PostureResult r = posture_.solve(now, *object, PostureGoal::Reach, config_.approach_standoff_m);
        last_stage_ = r.stage;
        set_arm(r.best.angles);
      }
      arm_goal_rad_[fingers] = finger_limit.min_rad;
      break;
    }
    case Primitive::Catch: {
      head_track(c);
      if (object) {
        const PostureResult r = posture_.solve(now, *object, PostureGoal::Reach);
        last_stage_ = r.stage;
        set_arm(r.best.angles);
        if ((hand_position(now, config_.arm) - *object).norm() <= config_.grasp_distance_m) fingers_closed_ = true;
      }
      if (const Sighting* s = fresh(Camera::Hand, c); s && in_hand(*s)) fingers_closed_ = true;
      arm_goal_rad_[fingers] = fingers_closed_ ? finger_limit.max_rad : finger_limit.min_rad;
      break;
    }
    case Primitive::Alert: {
      head_track(c);
      arm_goal_rad_ = hold_arm_rad_;  // hold still and watch
      break;
    }
    case Primitive::Avoid: {
      head_track(c);
      ArmAngles w = config_.withdrawn_rad;
      // The side is decided by the first sighting and kept: once withdrawn, the object may be out of
      // the hand camera's view, and the arm must not swing back toward it.
      if (avoid_side_ == 0.0 && object && std::abs(object->y()) > 1e-6) avoid_side_ = object->y() > 0 ? 1.0 : -1.0;
      w[0] -= avoid_side_ * config_.avoid_yaw_rad;  // turn away from the object's side
      set_arm(w);
      arm_goal_rad_[fingers] = finger_limit.min_rad;
      break;
    }
  }
}

}  // namespace conbe::motion
