#include "conbe/hw_dynamixel/servo_model.hpp"

#include "conbe/hw_dynamixel/protocol1.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace conbe::hw {

namespace {
constexpr double kRpmToRadS = 2.0 * std::numbers::pi / 60.0;
constexpr double kDegToRad = std::numbers::pi / 180.0;

constexpr ControlTable factory_table(uint16_t model_number) {
  ControlTable t{};
  auto put = [&t](Register r, uint16_t v) {
    t[r.address] = static_cast<uint8_t>(v & 0xFF);
    if (r.size == 2) t[r.address + 1] = static_cast<uint8_t>(v >> 8);
  };
  put(reg::kModelNumber, model_number);
  put(reg::kFirmware, 24);
  put(reg::kId, 1);
  put(reg::kBaudRate, 34);
  put(reg::kReturnDelay, 250);
  put(reg::kCwAngleLimit, 0);
  put(reg::kCcwAngleLimit, 1023);
  put(reg::kTemperatureLimit, 80);
  put(reg::kMinVoltage, 60);
  put(reg::kMaxVoltage, 190);
  put(reg::kMaxTorque, 1023);
  put(reg::kStatusReturnLevel, 2);
  put(reg::kAlarmLed, 36);
  put(reg::kAlarmShutdown, 36);
  put(reg::kCwComplianceMargin, 1);
  put(reg::kCcwComplianceMargin, 1);
  put(reg::kCwComplianceSlope, 32);
  put(reg::kCcwComplianceSlope, 32);
  put(reg::kGoalPosition, 512);
  put(reg::kTorqueLimit, 1023);
  put(reg::kPresentPosition, 512);
  put(reg::kPresentVoltage, 148);
  put(reg::kPresentTemperature, 30);
  put(reg::kPunch, 32);
  return t;
}

struct ModelList {
  std::array<ServoModel, 2> models;
};

const ModelList& model_list() {
  static const ModelList list{{{
      ServoModel{"DX-117", 117, 1023, 300.0 * kDegToRad, 0.111 * kRpmToRadS,
                 85.0 * kRpmToRadS,  // Table 3.1: 85 rpm no load at 18.5 V
                 3.7,                // Table 3.1: stall torque at 18.5 V
                 80.0, factory_table(117)},
      ServoModel{"RX-64", 64, 1023, 300.0 * kDegToRad, 0.111 * kRpmToRadS,
                 (60.0 * kDegToRad) / 0.162,  // Table 3.2: 0.162 s / 60 deg at 18 V
                 6.3,                         // Table 3.2: 64 kg cm
                 85.0, factory_table(64)},
  }}};
  return list;
}
}  // namespace

double ServoModel::position_rad(uint16_t ticks) const {
  return (static_cast<double>(ticks) - centre_ticks()) * rad_per_tick();
}

uint16_t ServoModel::position_ticks(double servo_rad) const {
  const double t = std::round(servo_rad / rad_per_tick()) + centre_ticks();
  return static_cast<uint16_t>(std::clamp(t, 0.0, static_cast<double>(max_position_ticks)));
}

uint16_t ServoModel::moving_speed_units(double speed_rad_s) const {
  if (!(speed_rad_s > 0)) return 1;
  return static_cast<uint16_t>(std::clamp(std::round(speed_rad_s / speed_rad_s_per_unit), 1.0, 1023.0));
}

double ServoModel::moving_speed_rad_s(uint16_t units) const {
  if (units == 0) return no_load_speed_rad_s;
  return std::min(units * speed_rad_s_per_unit, no_load_speed_rad_s);
}

double ServoModel::present_speed_rad_s(uint16_t raw) const {
  const double mag = (raw & 0x3FF) * speed_rad_s_per_unit;
  return (raw & 0x400) ? -mag : mag;
}

double ServoModel::load_ratio(uint16_t raw) {
  const double mag = (raw & 0x3FF) / 1023.0;
  return (raw & 0x400) ? -mag : mag;
}

uint16_t ServoModel::encode_signed_10bit(double magnitude_units) {
  const auto mag = static_cast<uint16_t>(std::clamp(std::round(std::fabs(magnitude_units)), 0.0, 1023.0));
  return magnitude_units < 0 ? static_cast<uint16_t>(mag | 0x400) : mag;
}

uint16_t ServoModel::torque_limit_units(double ratio) {
  if (!(ratio >= 0)) return 0;
  return static_cast<uint16_t>(std::clamp(std::round(ratio * 1023.0), 0.0, 1023.0));
}

uint8_t ServoModel::return_delay_units(double delay_s) {
  if (!(delay_s > 0)) return 0;
  return static_cast<uint8_t>(std::clamp(std::round(delay_s / 2e-6), 0.0, 254.0));
}

std::span<const ServoModel> known_models() { return model_list().models; }

const ServoModel* find_model(std::string_view name) {
  for (const ServoModel& m : known_models())
    if (m.name == name) return &m;
  return nullptr;
}

const ServoModel* find_model(uint16_t model_number) {
  for (const ServoModel& m : known_models())
    if (m.model_number == model_number) return &m;
  return nullptr;
}

double baud_bps_from_register(uint8_t value) { return 2'000'000.0 / (value + 1.0); }

std::optional<uint8_t> baud_register_for(double bps) {
  if (!(bps > 0)) return std::nullopt;
  const double v = std::round(2'000'000.0 / bps - 1.0);
  if (v < 0 || v > 254) return std::nullopt;
  const auto reg_value = static_cast<uint8_t>(v);
  if (std::fabs(baud_bps_from_register(reg_value) - bps) / bps > 0.03) return std::nullopt;
  return reg_value;
}

uint16_t read_register(const ControlTable& table, Register r) {
  if (r.size == 2) return make_word(table[r.address], table[r.address + 1u]);
  return table[r.address];
}

void write_register(ControlTable& table, Register r, uint16_t value) {
  table[r.address] = lo_byte(value);
  if (r.size == 2) table[r.address + 1u] = hi_byte(value);
}

}  // namespace conbe::hw
