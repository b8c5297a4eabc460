#pragma once
// One dopamine waveform (Fig. 4-12): the rising part is the second-order system (4-1) driven by a unit
// step, for the peak time T_p (4-5, 4-6) after its last trigger; then the falling exponential (4-7)
// from the value reached, y_peak, with time constant T_c.
//
// A trigger while a waveform is under way keeps the state (value and slope) and restarts the rise
// with the new stimulus variables, so a stimulus that keeps triggering (a ball held in view) keeps the
// dopamine rising towards 1, and the fall starts T_p after the last trigger. Time: integer ns stamps,
// differences in seconds.

#include "conbe/dopamine/second_order.hpp"
#include "conbe/dopamine/stimulus.hpp"

#include <cstdint>
#include <optional>

namespace conbe::dopamine {

enum class Phase : uint8_t { Idle = 0, Rising = 1, Falling = 2 };  // conbe_msgs/Dopamine.phase

class DopamineResponse {
 public:
  /// Starts (or restarts) the rise at `t_ns` with `stimulus`. Call advance(t_ns) first.
  void trigger(int64_t t_ns, const StimulusVariables& stimulus);
  /// Sets the time constant of the fall (4-7) from `t_ns` on without a new rise: a fall under way
  /// continues from the value it has reached (no jump), a rise under way will fall with it.
  void set_time_constant(int64_t t_ns, double t_c_s);
  /// Moves the waveform to `t_ns` (>= the last time) and returns its value.
  double advance(int64_t t_ns);
  void reset();

  [[nodiscard]] double value() const { return state_.y; }
  [[nodiscard]] Phase phase() const { return phase_; }
  [[nodiscard]] const StimulusVariables& stimulus() const { return stimulus_; }
  [[nodiscard]] double peak_value() const { return y_peak_; }

 private:
  Phase phase_ = Phase::Idle;
  StimulusVariables stimulus_;
  SecondOrderState state_;
  std::optional<int64_t> t_ns_;  // time of state_
  int64_t rise_end_ns_ = 0;      // last trigger + T_p
  int64_t fall_start_ns_ = 0;
  double y_peak_ = 0.0;
};

}  // namespace conbe::dopamine
