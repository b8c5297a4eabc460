#include "conbe/hw_dynamixel/status_error2.hpp"

#include <array>

namespace conbe::hw::p2 {

std::string describe_status_error(uint8_t err) {
  static constexpr std::array<const char*, 8> kNames = {"none",      "result_fail", "instruction", "crc",
                                                        "data_range", "data_length", "data_limit", "access"};
  const unsigned n = err & 0x7F;
  std::string out = n < kNames.size() ? kNames[n] : "error " + std::to_string(n);
  if (alert(err)) out = n == 0 ? "alert" : out + "|alert";
  return out;
}

std::string describe_hardware_error(uint8_t bits) {
  static constexpr std::array<const char*, 8> kNames = {"input_voltage",    "hall_sensor", "overheating", "motor_encoder",
                                                        "electrical_shock", "overload",    "bit6",        "bit7"};
  std::string out;
  for (unsigned b = 0; b < 8; ++b) {
    if (!(bits & (1u << b))) continue;
    if (!out.empty()) out += '|';
    out += kNames[b];
  }
  return out.empty() ? "none" : out;
}

}  // namespace conbe::hw::p2
