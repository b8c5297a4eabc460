#include "motion_params.hpp"

#include "conbe/runtime/config.hpp"

#include <cmath>

namespace conbe::motion {

void declare_motion_parameters(rt::Parameters& params) {
  const MotionConfig d = MotionConfig::defaults();
  params.text("joints_file", "joints.yaml", "joint limits shared with hw_dynamixel (relative to this file)");
  params.number("min_rate_hz", 10.0, 0.1, 1000.0, "Hz", "targets are republished at least this often");
  params.flag("input_order", true,
              "apply the inputs in one order (by stamp; head, hand, emotion, behavior) whatever their arrival "
              "(input_order.hpp): a replay gives the same targets at any speed");
  params.number("input_wait_s", 0.5, 0.001, 10.0, "s",
                "input_order: a camera or the chain that keeps an input waiting this long (wall clock) is given up "
                "until it delivers again");
  params.numbers("link_lengths_m", std::vector<double>{d.arm.l2_m, d.arm.l3_m, d.arm.l4_m, d.arm.l5_m, d.arm.l6_m}, "m",
                 "L2..L6 of (3-2..3-6); the arm is 450 mm in all (§3.1.1)");
  params.numbers("hand_camera_px", std::vector<double>{80, 60, d.hand_camera.fx_px, d.hand_camera.fy_px, 39.5, 29.5},
                 "px", "hand camera pinhole: width, height, fx, fy, cx, cy of the processed image (§4.1.1)");
  params.numbers("head_camera_px", std::vector<double>{80, 60, d.head_camera.fx_px, d.head_camera.fy_px, 39.5, 29.5},
                 "px", "head camera pinhole: width, height, fx, fy, cx, cy of the processed image");
  params.numbers("neck_in_arm_base_m", std::vector<double>{0.0, 0.15, 0.20}, "m", "head yaw/pitch centre in the arm's base frame");
  params.numbers("camera_in_head_m", std::vector<double>{0.05, 0.0, 0.05}, "m", "head camera in the head frame");
  params.number("min_range_m", d.min_range_m, 0.001, 10.0, "m", "feeling distances are clamped into [min, max]");
  params.number("max_range_m", d.max_range_m, 0.001, 10.0, "m", "feeling distances are clamped into [min, max]");
  params.number("elbow_step_rad", d.elbow_step_rad, 0.001, 1.0, "rad", "offset of the elbow's 9 poses (3.3.2.2)");
  params.number("shoulder_step_rad", d.shoulder_step_rad, 0.001, 1.0, "rad", "offset of the shoulder's 9 poses (3.3.2.3)");
  params.number("reach_tolerance_m", d.reach_tolerance_m, 0.0001, 1.0, "m", "a reach is good enough this close");
  params.number("max_acceleration_rad_s2", d.max_acceleration_rad_s2, 0.01, 1000.0, "rad/s^2", "of every joint's setpoint");
  params.number("max_step_s", d.max_step_s, 0.001, 10.0, "s", "a longer gap between stamps moves joints by this much time at most");
  params.number("observation_timeout_s", d.observation_timeout_s, 0.001, 60.0, "s", "a blob older than this (stamps) is gone");
  params.number("look_around_amplitude_rad", d.look_around_amplitude_rad, 0.0, 3.0, "rad", "head sweep amplitude (yaw)");
  params.number("look_around_period_s", d.look_around_period_s, 0.1, 600.0, "s", "head sweep period");
  params.number("look_around_pitch_rad", d.look_around_pitch_rad, -1.5, 1.5, "rad", "head pitch while looking around");
  params.number("track_gain", d.track_gain, 0.01, 1.0, "", "fraction of the head camera's offset to the blob that the gaze goal (latched per sighting) takes");
  params.number("approach_standoff_m", d.approach_standoff_m, 0.0, 1.0, "m", "approach stops the palm this far from the object");
  params.number("grasp_distance_m", d.grasp_distance_m, 0.001, 1.0, "m", "catch closes the fingers when the palm or the hand camera's range is this close");
  params.number("grasp_reach_m", d.grasp_reach_m, 0.001, 1.0, "m", "... or when the object has come to rest (hand camera) at most this far");
  params.number("grasp_settle_s", d.grasp_settle_s, 0.01, 60.0, "s", "at rest: the range stayed within the tolerance this long (stamps)");
  params.number("grasp_settle_tolerance_m", d.grasp_settle_tolerance_m, 0.0001, 0.5, "m", "at rest: the spread of the range over grasp_settle_s");
  params.number("avoid_yaw_rad", d.avoid_yaw_rad, -1.57, 1.57, "rad", "avoid turns the shoulder this far from the object");
  params.numbers("withdrawn_rad", std::vector<double>(d.withdrawn_rad.begin(), d.withdrawn_rad.end()), "rad",
                 "avoid's pulled-back posture, joints 1..6");
  params.flag("use_head_camera_for_arm", d.use_head_camera_for_arm,
              "place the arm's target from the head camera when the hand camera does not see it");
  params.numbers("emotion_speed_scale", std::vector<double>(d.emotion_speed_scale.begin(), d.emotion_speed_scale.end()),
                 "", "speed scale in (0, 1] per emotion (Neutral, Hope, Happiness, Sadness, Fear, Disgust)");
  params.numbers("emotion_pitch_offset_rad",
                 std::vector<double>(d.emotion_pitch_offset_rad.begin(), d.emotion_pitch_offset_rad.end()), "rad",
                 "head pitch offset while looking around, per emotion");
  params.number("arm_torque_limit_ratio", d.arm_torque_limit_ratio, 0.0, 1.0, "", "torque limit of joints 1..6");
  params.number("finger_torque_limit_ratio", d.finger_torque_limit_ratio, 0.0, 1.0, "", "torque limit of the fingers");
  params.number("head_torque_limit_ratio", d.head_torque_limit_ratio, 0.0, 1.0, "", "torque limit of the head");
}

namespace {

std::vector<double> sized(const rt::Parameters& params, const std::string& key, std::size_t n) {
  const auto& v = params.get_doubles(key);
  const std::string file = params.file().empty() ? std::string("<defaults>") : params.file();
  if (v.size() != n) {
    throw rt::ConfigError(file + ": key '" + key + "': expected " + std::to_string(n) + " numbers, got " +
                          std::to_string(v.size()));
  }
  for (double x : v) {
    if (!std::isfinite(x)) throw rt::ConfigError(file + ": key '" + key + "': expected finite numbers");
  }
  return v;
}

PinholeCamera camera(const std::vector<double>& v) {
  PinholeCamera c;
  c.width_px = v[0];
  c.height_px = v[1];
  c.fx_px = v[2];
  c.fy_px = v[3];
  c.cx_px = v[4];
  c.cy_px = v[5];
  return c;
}

}  // namespace

std::vector<JointLimit> load_joints(const std::string& path) {
  const rt::ConfigNode root = rt::ConfigNode::load_file(path);
  root.expect_only({"joints"});
  std::vector<JointLimit> out;
  for (const rt::ConfigNode& j : root.child("joints").elements()) {
    j.expect_only({"name", "min_rad", "max_rad", "max_velocity_rad_s", "home_rad"});
    JointLimit l;
    l.name = j.get<std::string>("name");
    l.min_rad = j.get_in("min_rad", -6.3, 6.3);
    l.max_rad = j.get_in("max_rad", l.min_rad, 6.3);
    l.max_velocity_rad_s = j.get_in("max_velocity_rad_s", 1e-6, 100.0);
    l.home_rad = j.get_in("home_rad", l.min_rad, l.max_rad);
    for (const auto& seen : out) {
      if (seen.name == l.name) j.fail("name", "joint '" + l.name + "' listed twice");
    }
    out.push_back(l);
  }
  return out;
}

MotionConfig motion_config(const rt::Parameters& params) {
  MotionConfig c = MotionConfig::defaults();
  const std::string joints_path = params.get_path("joints_file");
  const auto joints = load_joints(joints_path);
  try {
    c.arm_joints = select_joints(joints, MotionConfig::arm_joint_names());
    c.head_joints = select_joints(joints, MotionConfig::head_joint_names());
  } catch (const std::invalid_argument& e) {
    throw rt::ConfigError(joints_path + ": key 'joints': " + e.what());
  }
  const auto links = sized(params, "link_lengths_m", 5);
  c.arm = ArmGeometry{links[0], links[1], links[2], links[3], links[4]};
  c.hand_camera = camera(sized(params, "hand_camera_px", 6));
  c.head_camera = camera(sized(params, "head_camera_px", 6));
  const auto neck = sized(params, "neck_in_arm_base_m", 3);
  const auto cam = sized(params, "camera_in_head_m", 3);
  c.head.neck_in_arm_base_m = {neck[0], neck[1], neck[2]};
  c.head.camera_in_head_m = {cam[0], cam[1], cam[2]};
  c.min_range_m = params.get_double("min_range_m");
  c.max_range_m = params.get_double("max_range_m");
  c.elbow_step_rad = params.get_double("elbow_step_rad");
  c.shoulder_step_rad = params.get_double("shoulder_step_rad");
  c.reach_tolerance_m = params.get_double("reach_tolerance_m");
  c.max_acceleration_rad_s2 = params.get_double("max_acceleration_rad_s2");
  c.max_step_s = params.get_double("max_step_s");
  c.observation_timeout_s = params.get_double("observation_timeout_s");
  c.look_around_amplitude_rad = params.get_double("look_around_amplitude_rad");
  c.look_around_period_s = params.get_double("look_around_period_s");
  c.look_around_pitch_rad = params.get_double("look_around_pitch_rad");
  c.track_gain = params.get_double("track_gain");
  c.approach_standoff_m = params.get_double("approach_standoff_m");
  c.grasp_distance_m = params.get_double("grasp_distance_m");
  c.grasp_reach_m = params.get_double("grasp_reach_m");
  c.grasp_settle_s = params.get_double("grasp_settle_s");
  c.grasp_settle_tolerance_m = params.get_double("grasp_settle_tolerance_m");
  c.avoid_yaw_rad = params.get_double("avoid_yaw_rad");
  const auto w = sized(params, "withdrawn_rad", 6);
  for (std::size_t i = 0; i < 6; ++i) c.withdrawn_rad[i] = w[i];
  c.use_head_camera_for_arm = params.get_bool("use_head_camera_for_arm");
  const auto speed = sized(params, "emotion_speed_scale", kEmotionCount);
  const auto pitch = sized(params, "emotion_pitch_offset_rad", kEmotionCount);
  for (std::size_t i = 0; i < kEmotionCount; ++i) {
    c.emotion_speed_scale[i] = speed[i];
    c.emotion_pitch_offset_rad[i] = pitch[i];
  }
  c.arm_torque_limit_ratio = params.get_double("arm_torque_limit_ratio");
  c.finger_torque_limit_ratio = params.get_double("finger_torque_limit_ratio");
  c.head_torque_limit_ratio = params.get_double("head_torque_limit_ratio");
  try {
    c.check();
  } catch (const std::invalid_argument& e) {
    const std::string file = params.file().empty() ? std::string("<defaults>") : params.file();
    throw rt::ConfigError(file + ": " + e.what());
  }
  return c;
}

}  // namespace conbe::motion
