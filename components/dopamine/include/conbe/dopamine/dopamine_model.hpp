#pragma once
// The naturally occurring dopamine of thesis §4.1.2 from the hand camera's features, frame by frame:
// the conditions of §4.1.2.5 pick the stimulus variables (4-10..4-18) and trigger the positive
// (liking, green) and negative (disliking, blue) waveforms; their sum is the input of (4-19).
//
// Priorities (the thesis's conditions overlap; decided in docs/recognition.md):
//   liking object (green), first match wins each frame:
//     1. first seen (not present in the previous frame)        -> (4-10..4-12)
//     2. distance changed by >= distance_change_threshold_cm since the last registered distance
//                                                              -> (4-13..4-16)
//     3. unmoved (centroid moved <= the vision threshold)      -> 20, 15, 0.05
//     4. a ball (BallShape) even while it moves                -> 20, 15, 0.05
//     otherwise (a moving non-ball): no trigger, the waveform runs its course and falls.
//   disliking object (blue):
//     alone, every frame it is present                         -> (4-13..4-16)
//   both in view (issue 12): the nearer object decides, by Ratio of GtoB = Dist Green / Dist Blue (4-17):
//     >= 1 (blue nearer): blue every frame                     -> 20, 15, 0.05 ("increasingly created");
//                         green only by 1 and 2, with T_c / Ratio (the mirror of 4-18), so it falls
//     <  1 (green nearer): green as above; blue only when first seen or its distance changed
//                         -> (4-13..4-16) with T_c * Ratio (4-18), so it falls T_p later with that T_c
//     (re-triggered every frame, a waveform only rises: T_c of 4-18 could never act)
// "Feeling dist back" of (4-13) is the distance at which the object was last registered: at first
// sight and at every registered change (the threshold keeps pixel noise from counting as motion).

#include "conbe/dopamine/ball_shape.hpp"
#include "conbe/dopamine/dopamine_response.hpp"
#include "conbe/dopamine/stimulus.hpp"

#include <cstdint>
#include <optional>

namespace conbe::dopamine {

struct ObjectObservation {
  bool present = false;
  double feeling_distance_cm = 0.0;  // (4-8, 4-9), from the vision library
  bool moved = false;
  bool ball = false;                 // is_ball() of its largest blob
};

struct HandObservation {
  int64_t stamp_ns = 0;  // the hand camera frame's stamp
  ObjectObservation green;
  ObjectObservation blue;
};

struct DopamineConfig {
  double movement_dist_m = 0.1;               // "Movement dist" of (4-11, 4-12): the arm's movable range towards the object, m
  double zeta_min = 0.05;                     // (4-11) can give zeta <= 0 close up; kept at least this
  double distance_change_threshold_cm = 1.0;  // a change of the feeling distance that counts (condition 2)
  double min_distance_cm = 0.1;               // (4-17) divides by the blue distance: kept at least this
};

struct DopamineOutput {
  double positive = 0.0;  // liking waveform, >= 0
  double negative = 0.0;  // disliking waveform, <= 0
  double total = 0.0;     // positive + negative: the input of (4-19)
  StimulusVariables stimulus;  // of the waveform this frame is about (see condition)
  Condition condition = Condition::None;
  Phase phase = Phase::Idle;
};

class DopamineModel {
 public:
  explicit DopamineModel(DopamineConfig config = {});

  /// One hand-camera frame. A stamp older than the previous one (a dataset restarted) resets the
  /// model first; an equal one just re-evaluates the conditions.
  DopamineOutput update(const HandObservation& observation);
  void reset();

  [[nodiscard]] bool was_reset_by_time() const { return time_reset_; }

 private:
  DopamineConfig config_;
  DopamineResponse positive_, negative_;
  std::optional<int64_t> last_stamp_ns_;
  bool green_seen_ = false, blue_seen_ = false;
  double green_ref_cm_ = 0.0, blue_ref_cm_ = 0.0;  // Feeling dist back of (4-13)
  bool time_reset_ = false;
};

}  // namespace conbe::dopamine
