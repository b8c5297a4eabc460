#pragma once
// One simulated servo: its control table, how it answers an instruction, and its physics
// (first-order motion toward the goal, at most at the moving speed; load and temperature that rise
// with effort; the firmware's reaction to faults). Protocol 1.0 (DX-117, RX-64) or 2.0 (X series),
// as its model says: the same physics through the model's ControlTableLayout.
//
// Faults as the firmware reacts to them:
//   1.0: the status error byte carries input voltage / overheating / overload while they last; with
//        their bit in Alarm Shutdown (18) the torque limit drops to 0.
//   2.0: Hardware Error Status (70) latches overheating / electrical shock / overload / encoder (the
//        bits in Shutdown, 63) until a REBOOT; while it is set every status carries the alert bit,
//        the torque is off and cannot be enabled (result fail). Input voltage follows the supply.

#include "conbe/hw_dynamixel/packet_codec.hpp"
#include "conbe/hw_dynamixel/servo_model.hpp"
#include "conbe/hw_dynamixel/stream_scanner.hpp"

#include <cstdint>
#include <optional>

namespace conbe::hw::sim {

struct Physics {
  double time_constant_s = 0.05;        // first-order approach to the goal
  double ambient_c = 30.0;
  double heat_c_per_load = 40.0;        // steady-state rise at full load
  double thermal_time_constant_s = 60.0;
  double holding_load_ratio = 0.05;     // load while holding (gravity, friction), fraction of max torque
  double speed_load_ratio = 0.6;        // extra load at the no-load speed (the motor's back-EMF share)
  double overload_ratio = 0.98;         // |load| above this fraction of max torque sets the overload bit
  double supply_v = 14.8;               // thesis: recommended 14.8 V (Table 3.1)
  double droop_v_per_load = 0.3;        // V lost at full load (supply wiring)
};

class SimServo {
 public:
  SimServo(uint8_t id, const ServoModel& model, const Physics& physics);

  [[nodiscard]] uint8_t id() const { return table_[layout().id.address]; }
  [[nodiscard]] const ControlTable& table() const { return table_; }
  [[nodiscard]] ControlTable& table() { return table_; }
  [[nodiscard]] const ServoModel& model() const { return *model_; }
  [[nodiscard]] const ControlTableLayout& layout() const { return *model_->layout; }

  /// Handles an instruction addressed to this servo (or broadcast). Returns the status error byte
  /// and fills `reply_params`; whether a reply is sent is the bus's decision (status return level).
  [[nodiscard]] uint8_t handle(const Frame& instruction, Bytes& reply_params);
  /// For SYNC_WRITE: writes `data` at `address` like a WRITE without a reply.
  void sync_write(uint16_t address, std::span<const uint8_t> data);
  /// For SYNC_READ (2.0): the status error byte and `length` bytes from `address`.
  [[nodiscard]] uint8_t read(uint16_t address, uint16_t length, Bytes& reply_params);
  /// Advances the physics by dt.
  void step(double dt_s);
  /// Faults the servo has by itself now (bit positions of both protocols agree on these: input
  /// voltage 0, overheating 2, overload 5).
  [[nodiscard]] uint8_t standing_errors() const;
  /// The error byte of a status answering an instruction with a broken checksum/CRC.
  [[nodiscard]] uint8_t checksum_error() const;
  /// Forces the temperature (fault injection); its register follows at once, not at the next step.
  void set_temperature_c(double c);
  /// 2.0: a hardware fault the physics does not produce (electrical shock, encoder): latched as the
  /// firmware does, torque off.
  void inject_hardware_error(uint8_t bits);

  // For the dump: the extremes of every goal ever accepted (ticks).
  [[nodiscard]] uint32_t goal_min_ever() const { return goal_min_; }
  [[nodiscard]] uint32_t goal_max_ever() const { return goal_max_; }
  [[nodiscard]] bool goal_ever_written() const { return goal_written_; }
  [[nodiscard]] double position_ticks() const { return position_ticks_; }

 private:
  [[nodiscard]] uint8_t write(uint16_t address, std::span<const uint8_t> data);
  [[nodiscard]] uint8_t write_v1(uint16_t address, std::span<const uint8_t> data);
  [[nodiscard]] uint8_t write_v2(uint16_t address, std::span<const uint8_t> data);
  [[nodiscard]] uint8_t handle_v1(const Frame& in, Bytes& reply_params);
  [[nodiscard]] uint8_t handle_v2(const Frame& in, Bytes& reply_params);
  /// 2.0's ERR: the error number, with the alert bit while a hardware error is latched.
  [[nodiscard]] uint8_t status_v2(uint8_t error_number) const;
  void note_goal();
  void latch_hardware_errors();
  void sync_registers();
  [[nodiscard]] bool v2() const { return model_->protocol() == Protocol::V2; }

  const ServoModel* model_;
  Physics physics_;
  ControlTable table_;
  double position_ticks_ = 512.0;
  double speed_ticks_s_ = 0.0;
  double load_ratio_ = 0.0;
  double temperature_c_ = 30.0;
  std::optional<std::pair<uint16_t, Bytes>> registered_;  // REG_WRITE waiting for ACTION
  uint8_t latched_errors_ = 0;                             // 1.0: angle limit / range of the last write
  uint32_t goal_min_ = 0xFFFFFFFF, goal_max_ = 0;
  bool goal_written_ = false;
};

}  // namespace conbe::hw::sim
