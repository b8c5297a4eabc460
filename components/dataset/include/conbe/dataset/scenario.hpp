#pragma once
// The synthetic scenarios of thesis §4.4 (experiments I and II), and the scenes of issue 12 that the
// thesis's robot must also handle (an empty room, two objects, a person, a slow approach), as
// functions of time: where each object is, how far, in which phase. Deterministic: everything
// follows from the options. docs/dataset.md lists them; docs/fidelity.md what each one checks.

#include <cstdint>
#include <string>

namespace conbe::dataset {

/// The scenes besides the two conditions (docs/dataset.md, "Scenarios of issue 12").
inline constexpr const char* kScenarioNames[] = {"empty", "two_objects", "person", "slow_approach"};

struct ScenarioOptions {
  std::string scenario;           // "" : the condition below; else one of kScenarioNames
  int condition = 1;              // 1: green ball approaches the hand, is grasped and held; 2: blue object approaches, then is withdrawn
  double duration_s = 20.0;
  double rate_hz = 30.0;          // both cameras
  int width_px = 640;
  int height_px = 480;
  int64_t start_stamp_ns = 1000000000;  // dataset time of frame 0
  uint64_t seed = 1;
  double noise_sigma = 2.0;       // gaussian pixel noise, 8-bit levels (0: none)
  double lighting_amplitude = 0.0;  // relative brightness swing (0.25: +-25 %), period lighting_period_s
  double lighting_period_s = 6.0;
  bool distractors = false;       // a red cube (head), yellow and magenta objects (not in any class)
  double start_distance_cm = 50.0;  // where the object enters the hand camera's view
  double grasp_distance_cm = 10.0;  // condition 1: held at this distance (cm from the hand camera)
  double near_distance_cm = 15.0;   // condition 2: closest approach of the blue object
  double blur_sigma_px = 0.0;       // gaussian optical blur at full resolution, px (0: none), before noise
  double ball_scale = 1.0;          // the green ball's apparent diameter relative to the (4-8, 4-9) calibration ball
  double occlusion = 0.0;           // fraction of the green ball's width hidden behind a grey occluder (from its left)
  double face_ratio = 0.044;        // person: the face's share of the hand camera's pixels
};

/// Where the scene stands at time t (s from the start) for one camera.
struct ObjectPose {
  bool visible = false;
  double x_px = 0.0;        // centre, full resolution
  double y_px = 0.0;
  double distance_cm = 0.0;
};

struct SceneState {
  std::string phase;
  double head_yaw_rad = 0.0;  // looking around (head camera pans)
  ObjectPose hand_object;      // the green ball (condition 1, slow_approach, two_objects) or the blue box (condition 2)
  bool hand_object_green = true;
  ObjectPose hand_blue;        // two_objects: the blue box beside the ball
  ObjectPose hand_face;        // person: a face filling face_ratio of the image (distance unused)
};

/// Throws std::invalid_argument on impossible options (condition not 1/2, unknown scenario, non-positive sizes).
void check(const ScenarioOptions& options);
[[nodiscard]] SceneState scene_at(const ScenarioOptions& options, double t_s);

}  // namespace conbe::dataset
