#include "conbe/hw_dynamixel/control_table.hpp"

namespace conbe::hw {

namespace {

ControlTableLayout make_v1() {
  ControlTableLayout l;
  l.protocol = Protocol::V1;
  l.table_size = reg::kTableSize;
  l.ram_start = reg::kRamStart;
  l.model_number = reg::kModelNumber;
  l.firmware = reg::kFirmware;
  l.id = reg::kId;
  l.baud_rate = reg::kBaudRate;
  l.return_delay = reg::kReturnDelay;
  l.min_position_limit = reg::kCwAngleLimit;
  l.max_position_limit = reg::kCcwAngleLimit;
  l.temperature_limit = reg::kTemperatureLimit;
  l.min_voltage = reg::kMinVoltage;
  l.max_voltage = reg::kMaxVoltage;
  l.max_torque = reg::kMaxTorque;
  l.status_return_level = reg::kStatusReturnLevel;
  l.alarm_shutdown = reg::kAlarmShutdown;
  l.torque_enable = reg::kTorqueEnable;
  l.led = reg::kLed;
  l.goal_position = reg::kGoalPosition;
  l.moving_speed = reg::kMovingSpeed;
  l.torque_limit = reg::kTorqueLimit;
  l.present_position = reg::kPresentPosition;
  l.present_speed = reg::kPresentSpeed;
  l.present_load = reg::kPresentLoad;
  l.present_voltage = reg::kPresentVoltage;
  l.present_temperature = reg::kPresentTemperature;
  l.moving = reg::kMoving;
  l.registered = reg::kRegistered;
  l.operating_mode = Register{0, 0};
  l.hardware_error_status = Register{0, 0};
  l.goal_block = Block{reg::kGoalBlockStart, reg::kGoalBlockLength};
  l.state_block = Block{reg::kStateBlockStart, reg::kStateBlockLength};
  // Model number and firmware; the present-state block 36..46 (registered, 44, too: only
  // REG_WRITE and ACTION change it).
  l.read_only = {Block{0, 3}, Block{36, 11}, Block{}};
  return l;
}

ControlTableLayout make_x() {
  ControlTableLayout l;
  l.protocol = Protocol::V2;
  l.table_size = xreg::kTableSize;
  l.ram_start = xreg::kRamStart;
  l.model_number = xreg::kModelNumber;
  l.firmware = xreg::kFirmware;
  l.id = xreg::kId;
  l.baud_rate = xreg::kBaudRate;
  l.return_delay = xreg::kReturnDelay;
  l.min_position_limit = xreg::kMinPositionLimit;
  l.max_position_limit = xreg::kMaxPositionLimit;
  l.temperature_limit = xreg::kTemperatureLimit;
  l.min_voltage = xreg::kMinVoltage;
  l.max_voltage = xreg::kMaxVoltage;
  l.max_torque = xreg::kPwmLimit;
  l.status_return_level = xreg::kStatusReturnLevel;
  l.alarm_shutdown = xreg::kShutdown;
  l.torque_enable = xreg::kTorqueEnable;
  l.led = xreg::kLed;
  l.goal_position = xreg::kGoalPosition;
  l.moving_speed = xreg::kProfileVelocity;
  l.torque_limit = xreg::kGoalPwm;
  l.present_position = xreg::kPresentPosition;
  l.present_speed = xreg::kPresentVelocity;
  l.present_load = xreg::kPresentCurrent;
  l.present_voltage = xreg::kPresentInputVoltage;
  l.present_temperature = xreg::kPresentTemperature;
  l.moving = xreg::kMoving;
  l.registered = xreg::kRegistered;
  l.operating_mode = xreg::kOperatingMode;
  l.hardware_error_status = xreg::kHardwareErrorStatus;
  // Profile velocity + goal position: 8 bytes per servo. The goal PWM (the torque ratio) is outside
  // it and written only when it changes (it rarely does), so the cycle's SYNC_WRITE stays short.
  l.goal_block = Block{xreg::kProfileVelocity.address, 8};
  // Present current .. present temperature (126..146): one SYNC_READ of 21 bytes per servo.
  l.state_block = Block{xreg::kPresentCurrent.address, 21};
  // Model number, model information, firmware; registered instruction and hardware error status;
  // realtime tick .. present temperature.
  l.read_only = {Block{0, 7}, Block{69, 2}, Block{120, 28}};
  return l;
}

}  // namespace

const ControlTableLayout& layout_v1() {
  static const ControlTableLayout l = make_v1();
  return l;
}

const ControlTableLayout& layout_x() {
  static const ControlTableLayout l = make_x();
  return l;
}

const ControlTableLayout& layout_for(Protocol p) { return p == Protocol::V1 ? layout_v1() : layout_x(); }

uint32_t read_register(const ControlTable& table, Register r) {
  uint32_t v = 0;
  for (unsigned i = r.size; i-- > 0;) v = (v << 8) | table[r.address + i];
  return v;
}

void write_register(ControlTable& table, Register r, uint32_t value) {
  for (unsigned i = 0; i < r.size; ++i) table[r.address + i] = static_cast<uint8_t>(value >> (8 * i));
}

uint32_t field(const uint8_t* block_data, Block block, Register r) {
  uint32_t v = 0;
  const unsigned at = r.address - block.address;
  for (unsigned i = r.size; i-- > 0;) v = (v << 8) | block_data[at + i];
  return v;
}

int32_t sign_extend(uint32_t raw, uint8_t size) {
  if (size >= 4) return static_cast<int32_t>(raw);
  const uint32_t sign = 1u << (8 * size - 1);
  const uint32_t mask = (1u << (8 * size)) - 1;
  raw &= mask;
  return static_cast<int32_t>(raw ^ sign) - static_cast<int32_t>(sign);
}

}  // namespace conbe::hw
