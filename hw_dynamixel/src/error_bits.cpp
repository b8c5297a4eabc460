#include "conbe/hw_dynamixel/error_bits.hpp"

namespace conbe::hw {

const char* error_bit_name(ErrorBit bit) {
  switch (bit) {
    case ErrorBit::InputVoltage: return "input_voltage";
    case ErrorBit::AngleLimit: return "angle_limit";
    case ErrorBit::Overheating: return "overheating";
    case ErrorBit::Range: return "range";
    case ErrorBit::Checksum: return "checksum";
    case ErrorBit::Overload: return "overload";
    case ErrorBit::Instruction: return "instruction";
  }
  return "?";
}

std::vector<std::string> decode_error_bits(uint8_t error_byte) {
  std::vector<std::string> names;
  for (unsigned b = 0; b < 7; ++b) {
    if (error_byte & (1u << b)) names.emplace_back(error_bit_name(static_cast<ErrorBit>(1u << b)));
  }
  if (error_byte & 0x80) names.emplace_back("bit7");
  return names;
}

std::string describe_error_bits(uint8_t error_byte) {
  std::string out;
  for (const std::string& n : decode_error_bits(error_byte)) {
    if (!out.empty()) out += '|';
    out += n;
  }
  return out.empty() ? "none" : out;
}

}  // namespace conbe::hw
