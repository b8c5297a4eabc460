#pragma once
// The status packet's error byte (Protocol 1.0): bit 0 input voltage, 1 angle limit, 2 overheating,
// 3 range, 4 checksum, 5 overload, 6 instruction, 7 always 0.

#include <cstdint>
#include <string>
#include <vector>

namespace conbe::hw {

enum class ErrorBit : uint8_t {
  InputVoltage = 1u << 0,
  AngleLimit = 1u << 1,
  Overheating = 1u << 2,
  Range = 1u << 3,
  Checksum = 1u << 4,
  Overload = 1u << 5,
  Instruction = 1u << 6,
};

inline constexpr uint8_t kAllErrorBits = 0x7F;

[[nodiscard]] constexpr bool has(uint8_t error_byte, ErrorBit bit) {
  return (error_byte & static_cast<uint8_t>(bit)) != 0;
}

/// The servo is hurting itself: its torque must go off (overheating or overload).
[[nodiscard]] constexpr bool needs_torque_off(uint8_t error_byte) {
  return has(error_byte, ErrorBit::Overheating) || has(error_byte, ErrorBit::Overload);
}
/// The servo did not take our instruction (corrupted or unknown): worth a bounded retry.
[[nodiscard]] constexpr bool worth_retry(uint8_t error_byte) {
  return has(error_byte, ErrorBit::Checksum) || has(error_byte, ErrorBit::Instruction);
}

/// "input_voltage", "angle_limit", "overheating", "range", "checksum", "overload", "instruction".
[[nodiscard]] const char* error_bit_name(ErrorBit bit);
/// The names of every bit set, in bit order; bit 7 (never set by a servo) as "bit7".
[[nodiscard]] std::vector<std::string> decode_error_bits(uint8_t error_byte);
/// The names joined with '|', or "none".
[[nodiscard]] std::string describe_error_bits(uint8_t error_byte);

}  // namespace conbe::hw
