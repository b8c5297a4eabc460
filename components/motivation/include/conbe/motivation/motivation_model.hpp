#pragma once
// The robot's motivation of thesis §4.1.3, eq. (4-19):
//   Motivation(t) = 2 Dopamine(t) - (1/omega_n^2) Motivation''(t) - (2 zeta/omega_n^2) Motivation'(t)
// i.e. the second-order system M'' + 2 zeta omega_n M' + omega_n^2 M = omega_n^2 (2 D), driven by the
// total dopamine D. D is held between messages (zero-order hold: each value applies from its stamp to
// the next), and the system is propagated exactly between stamps, so the output depends on the stamps
// and values only, never on when the messages arrive.

#include "conbe/dopamine/second_order.hpp"

#include <cstdint>
#include <optional>

namespace conbe::motivation {

struct MotivationConfig {
  double omega_n_rad_s = 2.0;  // not given by the thesis; 2 rad/s settles in ~3 s, slower than the dopamine waveforms
  double zeta = 0.7;           // not given by the thesis; 0.7: 4.6 % overshoot
  double gain = 2.0;           // the "2" of (4-19): the steady state is twice the dopamine
};

struct MotivationOutput {
  double value = 0.0;           // Motivation(t)
  double slope_per_s = 0.0;     // dMotivation/dt, 1/s
  bool value_positive = false;  // Moti_flag (Table 4.3)
  bool slope_positive = false;  // Moti_slope_flag (Table 4.3)
};

class MotivationModel {
 public:
  /// Throws std::invalid_argument on omega_n <= 0 or zeta < 0.
  explicit MotivationModel(MotivationConfig config = {});

  /// The total dopamine `total_dopamine` at `stamp_ns`. A stamp older than the previous one resets.
  MotivationOutput update(int64_t stamp_ns, double total_dopamine);
  void reset();

  [[nodiscard]] bool was_reset_by_time() const { return time_reset_; }

 private:
  MotivationConfig config_;
  conbe::dopamine::SecondOrderState state_;
  std::optional<int64_t> last_stamp_ns_;
  double held_dopamine_ = 0.0;
  bool time_reset_ = false;
};

}  // namespace conbe::motivation
