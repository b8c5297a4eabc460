#pragma once
// Servo models as data: the control table (DX-117 and RX-64 share it) and the unit conversions to SI
// at the boundary (shared/reference/dynamixel.md; thesis Table 3.1 and Table 3.2).
//
// Position: 0..1023 ticks span 300 degrees, 512 = centre = 0 rad.
// Speed:    about 0.111 rpm per unit; for present speed, bit 10 is the direction (set = CW = negative).
// Load:     0..1023 of maximum torque (about 0.1 % per unit), bit 10 the direction (set = CW = negative).
// Voltage:  0.1 V per unit.  Temperature: 1 degree C per unit.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace conbe::hw {

/// One entry of the control table.
struct Register {
  uint8_t address = 0;
  uint8_t size = 1;  // bytes: 1 or 2 (little endian)
};

/// Addresses of the Protocol 1.0 control table used by DX-117 and RX-64.
namespace reg {
inline constexpr Register kModelNumber{0, 2};
inline constexpr Register kFirmware{2, 1};
inline constexpr Register kId{3, 1};
inline constexpr Register kBaudRate{4, 1};
inline constexpr Register kReturnDelay{5, 1};  // unit 2 us
inline constexpr Register kCwAngleLimit{6, 2};
inline constexpr Register kCcwAngleLimit{8, 2};
inline constexpr Register kTemperatureLimit{11, 1};
inline constexpr Register kMinVoltage{12, 1};
inline constexpr Register kMaxVoltage{13, 1};
inline constexpr Register kMaxTorque{14, 2};
inline constexpr Register kStatusReturnLevel{16, 1};
inline constexpr Register kAlarmLed{17, 1};
inline constexpr Register kAlarmShutdown{18, 1};
inline constexpr Register kTorqueEnable{24, 1};
inline constexpr Register kLed{25, 1};
inline constexpr Register kCwComplianceMargin{26, 1};
inline constexpr Register kCcwComplianceMargin{27, 1};
inline constexpr Register kCwComplianceSlope{28, 1};
inline constexpr Register kCcwComplianceSlope{29, 1};
inline constexpr Register kGoalPosition{30, 2};
inline constexpr Register kMovingSpeed{32, 2};
inline constexpr Register kTorqueLimit{34, 2};
inline constexpr Register kPresentPosition{36, 2};
inline constexpr Register kPresentSpeed{38, 2};
inline constexpr Register kPresentLoad{40, 2};
inline constexpr Register kPresentVoltage{42, 1};
inline constexpr Register kPresentTemperature{43, 1};
inline constexpr Register kRegistered{44, 1};
inline constexpr Register kMoving{46, 1};
inline constexpr Register kLock{47, 1};
inline constexpr Register kPunch{48, 2};
inline constexpr uint8_t kTableSize = 50;
/// First address of the RAM area (24..49); EEPROM below it.
inline constexpr uint8_t kRamStart = 24;
/// The block conbe-hw-dynamixel reads each cycle: present position .. present temperature.
inline constexpr uint8_t kStateBlockStart = 36;
inline constexpr uint8_t kStateBlockLength = 8;
/// The block it writes with SYNC_WRITE: goal position, moving speed, torque limit.
inline constexpr uint8_t kGoalBlockStart = 30;
inline constexpr uint8_t kGoalBlockLength = 6;
}  // namespace reg

using ControlTable = std::array<uint8_t, reg::kTableSize>;

struct ServoModel {
  std::string_view name;         // as in the config: "DX-117", "RX-64"
  uint16_t model_number = 0;     // control table address 0
  uint16_t max_position_ticks = 1023;
  double range_rad = 0.0;        // what 0..max_position_ticks spans
  double speed_rad_s_per_unit = 0.0;
  double no_load_speed_rad_s = 0.0;
  double stall_torque_n_m = 0.0;
  double max_temperature_c = 0.0;  // datasheet operating limit
  ControlTable defaults{};         // factory control table (the simulator's power-up state)

  [[nodiscard]] double rad_per_tick() const { return range_rad / max_position_ticks; }
  [[nodiscard]] uint16_t centre_ticks() const { return static_cast<uint16_t>((max_position_ticks + 1) / 2); }

  /// Servo angle (0 rad = centre) <-> position ticks. to_ticks rounds and clamps to 0..max.
  [[nodiscard]] double position_rad(uint16_t ticks) const;
  [[nodiscard]] uint16_t position_ticks(double servo_rad) const;
  /// Moving speed for a wanted speed: rounded, at least 1 (0 would mean "no speed control"),
  /// at most 1023.
  [[nodiscard]] uint16_t moving_speed_units(double speed_rad_s) const;
  [[nodiscard]] double moving_speed_rad_s(uint16_t units) const;  // 0 -> no-load speed
  /// Present speed / load: magnitude in bits 0..9, bit 10 set = CW (negative).
  [[nodiscard]] double present_speed_rad_s(uint16_t raw) const;
  [[nodiscard]] static double load_ratio(uint16_t raw);
  [[nodiscard]] static uint16_t encode_signed_10bit(double magnitude_units);  // for the simulator
  [[nodiscard]] static uint16_t torque_limit_units(double ratio);              // 0..1023
  [[nodiscard]] static double voltage_v(uint8_t raw) { return raw * 0.1; }
  [[nodiscard]] static double temperature_c(uint8_t raw) { return raw; }
  [[nodiscard]] static double return_delay_s(uint8_t raw) { return raw * 2e-6; }
  [[nodiscard]] static uint8_t return_delay_units(double delay_s);  // rounds, clamps to 0..254
};

/// DX-117 (model 117): Table 3.1. RX-64 (model 64): Table 3.2.
[[nodiscard]] std::span<const ServoModel> known_models();
[[nodiscard]] const ServoModel* find_model(std::string_view name);
[[nodiscard]] const ServoModel* find_model(uint16_t model_number);

/// Baud rate register: bps = 2,000,000 / (value + 1).
[[nodiscard]] double baud_bps_from_register(uint8_t value);
[[nodiscard]] std::optional<uint8_t> baud_register_for(double bps);  // exact within 3 %, else none

[[nodiscard]] uint16_t read_register(const ControlTable& table, Register r);
void write_register(ControlTable& table, Register r, uint16_t value);

}  // namespace conbe::hw
