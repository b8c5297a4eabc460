#pragma once
// Protocol 2.0's errors (X series). Unlike Protocol 1.0's error byte (error_bits.hpp), a 2.0 status
// packet's ERR is an error number in bits 0..6 plus the alert bit 7, and the servo's own faults are
// not in it: the alert bit says "read Hardware Error Status (70)", whose bits name them
// (e-Manual, Protocol 2.0 status packet and the X series control table).
//
//   ERR numbers: 1 result fail, 2 instruction, 3 CRC, 4 data range, 5 data length, 6 data limit,
//                7 access.
//   Hardware error status bits: 0 input voltage, 1 motor hall sensor, 2 overheating, 3 motor
//                encoder, 4 electrical shock, 5 overload.

#include <cstdint>
#include <string>

namespace conbe::hw::p2 {

inline constexpr uint8_t kAlertBit = 0x80;

enum class StatusError : uint8_t {
  None = 0,
  ResultFail = 1,
  Instruction = 2,
  Crc = 3,
  DataRange = 4,
  DataLength = 5,
  DataLimit = 6,
  Access = 7,
};

[[nodiscard]] constexpr StatusError error_number(uint8_t err) { return static_cast<StatusError>(err & 0x7F); }
[[nodiscard]] constexpr bool alert(uint8_t err) { return (err & kAlertBit) != 0; }
/// The servo did not take our instruction (corrupted or unknown): worth a bounded retry.
[[nodiscard]] constexpr bool worth_retry(uint8_t err) {
  return error_number(err) == StatusError::Instruction || error_number(err) == StatusError::Crc;
}
/// "result_fail", "instruction", "crc", "data_range", "data_length", "data_limit", "access", or
/// "error N" for a number the manual does not define; with "|alert" when bit 7 is set; "none".
[[nodiscard]] std::string describe_status_error(uint8_t err);

enum class HardwareErrorBit : uint8_t {
  InputVoltage = 1u << 0,
  HallSensor = 1u << 1,
  Overheating = 1u << 2,
  MotorEncoder = 1u << 3,
  ElectricalShock = 1u << 4,
  Overload = 1u << 5,
};

[[nodiscard]] constexpr bool has(uint8_t hardware_error, HardwareErrorBit bit) {
  return (hardware_error & static_cast<uint8_t>(bit)) != 0;
}
/// A fault that leaves the servo unsafe to drive: its torque goes off and stays off (the firmware
/// itself needs a REBOOT before it takes torque again). Input voltage alone is reported only, as on
/// Protocol 1.0.
[[nodiscard]] constexpr bool needs_torque_off(uint8_t hardware_error) {
  return (hardware_error & static_cast<uint8_t>(~static_cast<uint8_t>(HardwareErrorBit::InputVoltage))) != 0;
}
/// "input_voltage", "hall_sensor", "overheating", "motor_encoder", "electrical_shock", "overload"
/// (bits 6, 7 as "bit6", "bit7") joined with '|', or "none".
[[nodiscard]] std::string describe_hardware_error(uint8_t hardware_error);

}  // namespace conbe::hw::p2
