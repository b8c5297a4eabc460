#pragma once
// The control tables as data: where each register is, per protocol (issue 16, items 1 and 2). The
// driver and the simulator both go through a ControlTableLayout, so one code path drives a DX-117
// (Protocol 1.0) and an XM430 (Protocol 2.0); only the addresses, sizes and encodings differ.
//
//   Protocol 1.0 (DX-117, RX-64): shared/reference/dynamixel.md, thesis Tables 3.1/3.2.
//   Protocol 2.0 (X series: XM430-W350, XL430-W250, XM540-W270, XH430-W350): the ROBOTIS e-Manual's
//   control tables of those models (checked address by address; they agree on every register below
//   except that address 126 is Present Current on XM/XH and Present Load on XL430).

#include <array>
#include <cstdint>

namespace conbe::hw {

enum class Protocol : uint8_t { V1 = 1, V2 = 2 };

/// One entry of a control table: little endian, 1, 2 or 4 bytes.
struct Register {
  uint16_t address = 0;
  uint8_t size = 1;  // 0: the model has no such register
  [[nodiscard]] constexpr bool exists() const { return size != 0; }
  [[nodiscard]] constexpr uint16_t end() const { return static_cast<uint16_t>(address + size); }
};

/// A contiguous span read or written by one instruction.
struct Block {
  uint16_t address = 0;
  uint16_t length = 0;
  [[nodiscard]] constexpr bool contains(Register r) const {
    return r.exists() && r.address >= address && r.end() <= address + length;
  }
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

/// Addresses of the X-series control table (Protocol 2.0).
namespace xreg {
inline constexpr Register kModelNumber{0, 2};
inline constexpr Register kModelInformation{2, 4};
inline constexpr Register kFirmware{6, 1};
inline constexpr Register kId{7, 1};
inline constexpr Register kBaudRate{8, 1};     // 0 9600, 1 57600, 2 115200, 3 1M, 4 2M, 5 3M, 6 4M, 7 4.5M
inline constexpr Register kReturnDelay{9, 1};  // unit 2 us
inline constexpr Register kDriveMode{10, 1};
inline constexpr Register kOperatingMode{11, 1};
inline constexpr Register kProtocolType{13, 1};
inline constexpr Register kHomingOffset{20, 4};
inline constexpr Register kTemperatureLimit{31, 1};
inline constexpr Register kMaxVoltage{32, 2};  // 0.1 V
inline constexpr Register kMinVoltage{34, 2};
inline constexpr Register kPwmLimit{36, 2};
inline constexpr Register kCurrentLimit{38, 2};
inline constexpr Register kVelocityLimit{44, 4};
inline constexpr Register kMaxPositionLimit{48, 4};
inline constexpr Register kMinPositionLimit{52, 4};
inline constexpr Register kShutdown{63, 1};  // which hardware errors turn the torque off
inline constexpr Register kTorqueEnable{64, 1};
inline constexpr Register kLed{65, 1};
inline constexpr Register kStatusReturnLevel{68, 1};
inline constexpr Register kRegistered{69, 1};
inline constexpr Register kHardwareErrorStatus{70, 1};
inline constexpr Register kGoalPwm{100, 2};
inline constexpr Register kGoalCurrent{102, 2};
inline constexpr Register kGoalVelocity{104, 4};
inline constexpr Register kProfileAcceleration{108, 4};
inline constexpr Register kProfileVelocity{112, 4};  // 0.229 rpm; 0 = the velocity limit
inline constexpr Register kGoalPosition{116, 4};
inline constexpr Register kRealtimeTick{120, 2};
inline constexpr Register kMoving{122, 1};
inline constexpr Register kMovingStatus{123, 1};
inline constexpr Register kPresentPwm{124, 2};
inline constexpr Register kPresentCurrent{126, 2};  // XL430: Present Load (0.1 %)
inline constexpr Register kPresentVelocity{128, 4};
inline constexpr Register kPresentPosition{132, 4};
inline constexpr Register kVelocityTrajectory{136, 4};
inline constexpr Register kPositionTrajectory{140, 4};
inline constexpr Register kPresentInputVoltage{144, 2};
inline constexpr Register kPresentTemperature{146, 1};
inline constexpr uint16_t kTableSize = 148;
inline constexpr uint16_t kRamStart = 64;  // EEPROM below: writable only with the torque off
/// Operating Mode (11) values the driver accepts as a joint: position and extended position.
inline constexpr uint8_t kPositionMode = 3;
inline constexpr uint8_t kExtendedPositionMode = 4;
}  // namespace xreg

/// What the driver and the simulator need to know of one protocol's control table. A register of
/// size 0 does not exist on that protocol's servos.
struct ControlTableLayout {
  Protocol protocol = Protocol::V1;
  uint16_t table_size = 0;
  uint16_t ram_start = 0;  // EEPROM below
  Register model_number, firmware, id, baud_rate, return_delay;
  Register min_position_limit, max_position_limit;  // 1.0: CW / CCW angle limit
  Register temperature_limit, min_voltage, max_voltage, max_torque;
  Register status_return_level, alarm_shutdown;     // 2.0: Shutdown (63)
  Register torque_enable, led;
  Register goal_position;
  Register moving_speed;  // 1.0: moving speed; 2.0: profile velocity
  Register torque_limit;  // 1.0: torque limit; 2.0: goal PWM (the output limit in position mode)
  Register present_position, present_speed, present_load, present_voltage, present_temperature;
  Register moving, registered;
  Register operating_mode, hardware_error_status;  // 2.0 only
  Block goal_block;   // SYNC_WRITE each cycle
  Block state_block;  // READ (1.0) / SYNC_READ (2.0) each cycle
  std::array<Block, 3> read_only{};  // writes there are refused (range bit / access error)
};

[[nodiscard]] const ControlTableLayout& layout_v1();
[[nodiscard]] const ControlTableLayout& layout_x();
[[nodiscard]] const ControlTableLayout& layout_for(Protocol p);
[[nodiscard]] constexpr int protocol_number(Protocol p) { return p == Protocol::V1 ? 1 : 2; }

/// Large enough for either table (the simulator's memory of a servo).
using ControlTable = std::array<uint8_t, 256>;

/// Little endian, the register's size.
[[nodiscard]] uint32_t read_register(const ControlTable& table, Register r);
void write_register(ControlTable& table, Register r, uint32_t value);
/// A register's value from a block read at `block.address` (bytes = that block's data).
[[nodiscard]] uint32_t field(const uint8_t* block_data, Block block, Register r);
/// Two's complement of a register of `size` bytes (X-series velocities, currents, positions).
[[nodiscard]] int32_t sign_extend(uint32_t raw, uint8_t size);

}  // namespace conbe::hw
