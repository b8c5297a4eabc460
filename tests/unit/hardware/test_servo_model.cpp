// Servo models as data: model numbers, control table defaults, unit conversions to SI.
#include "conbe/hw_dynamixel/servo_model.hpp"
#include "conbe/hw_dynamixel/wire_timing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace conbe::hw;

TEST(HwServoModel, KnownModels) {
  const ServoModel* dx = find_model("DX-117");
  const ServoModel* rx = find_model("RX-64");
  ASSERT_NE(dx, nullptr);
  ASSERT_NE(rx, nullptr);
  EXPECT_EQ(dx->model_number, 117);
  EXPECT_EQ(rx->model_number, 64);
  EXPECT_EQ(find_model(uint16_t{117}), dx);
  EXPECT_EQ(find_model(uint16_t{64}), rx);
  EXPECT_EQ(find_model("AX-12"), nullptr);
  EXPECT_EQ(find_model(uint16_t{12}), nullptr);
}

TEST(HwServoModel, FactoryTable) {
  const ControlTable& t = find_model("DX-117")->defaults;
  EXPECT_EQ(read_register(t, reg::kModelNumber), 117);
  EXPECT_EQ(read_register(t, reg::kBaudRate), 34);
  EXPECT_EQ(read_register(t, reg::kReturnDelay), 250);
  EXPECT_EQ(read_register(t, reg::kCcwAngleLimit), 1023);
  EXPECT_EQ(read_register(t, reg::kTemperatureLimit), 80);
  EXPECT_EQ(read_register(t, reg::kStatusReturnLevel), 2);
  EXPECT_EQ(read_register(t, reg::kTorqueEnable), 0);
  EXPECT_EQ(read_register(find_model("RX-64")->defaults, reg::kModelNumber), 64);
}

TEST(HwServoModel, PositionTicksSpan300Degrees) {
  const ServoModel& m = *find_model("DX-117");
  EXPECT_DOUBLE_EQ(m.position_rad(512), 0.0);
  EXPECT_NEAR(m.position_rad(1023) - m.position_rad(0), 300.0 * std::numbers::pi / 180.0, 1e-12);
  EXPECT_NEAR(m.rad_per_tick() * 180.0 / std::numbers::pi, 0.29, 0.005);  // Table 3.1 resolution
  EXPECT_EQ(m.position_ticks(0.0), 512);
  EXPECT_EQ(m.position_ticks(10.0), 1023);   // clamped
  EXPECT_EQ(m.position_ticks(-10.0), 0);
  for (uint16_t t : {0, 1, 300, 512, 777, 1023}) EXPECT_EQ(m.position_ticks(m.position_rad(t)), t);
}

TEST(HwServoModel, Speed) {
  const ServoModel& m = *find_model("DX-117");
  const double unit = 0.111 * 2 * std::numbers::pi / 60;
  EXPECT_NEAR(m.speed_rad_s_per_unit, unit, 1e-12);
  EXPECT_EQ(m.moving_speed_units(100 * unit), 100);
  EXPECT_EQ(m.moving_speed_units(0.0), 1);      // never 0: 0 means "no speed control"
  EXPECT_EQ(m.moving_speed_units(NAN), 1);
  EXPECT_EQ(m.moving_speed_units(1e9), 1023);
  EXPECT_NEAR(m.present_speed_rad_s(100), 100 * unit, 1e-12);
  EXPECT_NEAR(m.present_speed_rad_s(0x400 | 100), -100 * unit, 1e-12);
  EXPECT_NEAR(m.no_load_speed_rad_s, 85 * 2 * std::numbers::pi / 60, 1e-9);  // Table 3.1
  EXPECT_DOUBLE_EQ(m.moving_speed_rad_s(0), m.no_load_speed_rad_s);
}

TEST(HwServoModel, LoadVoltageTemperatureReturnDelay) {
  EXPECT_NEAR(ServoModel::load_ratio(1023), 1.0, 1e-12);
  EXPECT_NEAR(ServoModel::load_ratio(0x400 | 512), -512 / 1023.0, 1e-12);
  EXPECT_EQ(ServoModel::encode_signed_10bit(-100.0), 0x400 | 100);
  EXPECT_EQ(ServoModel::encode_signed_10bit(5000.0), 1023);
  EXPECT_DOUBLE_EQ(ServoModel::voltage_v(148), 14.8);
  EXPECT_DOUBLE_EQ(ServoModel::temperature_c(45), 45.0);
  EXPECT_DOUBLE_EQ(ServoModel::return_delay_s(250), 500e-6);
  EXPECT_EQ(ServoModel::return_delay_units(500e-6), 250);
  EXPECT_EQ(ServoModel::return_delay_units(0.0), 0);
  EXPECT_EQ(ServoModel::return_delay_units(1.0), 254);
  EXPECT_EQ(ServoModel::torque_limit_units(0.5), 512);
  EXPECT_EQ(ServoModel::torque_limit_units(2.0), 1023);
  EXPECT_EQ(ServoModel::torque_limit_units(NAN), 0);
}

TEST(HwServoModel, BaudRegister) {
  EXPECT_DOUBLE_EQ(baud_bps_from_register(1), 1e6);
  EXPECT_DOUBLE_EQ(baud_bps_from_register(3), 500e3);
  EXPECT_NEAR(baud_bps_from_register(34), 57142.857, 0.01);
  EXPECT_EQ(baud_register_for(1e6), 1);
  EXPECT_EQ(baud_register_for(57600), 34);  // within 3 %
  EXPECT_FALSE(baud_register_for(3e6).has_value());
}

TEST(HwServoModel, RegisterWordsAreLittleEndian) {
  ControlTable t{};
  write_register(t, reg::kGoalPosition, 0x0302);
  EXPECT_EQ(t[30], 0x02);
  EXPECT_EQ(t[31], 0x03);
  EXPECT_EQ(read_register(t, reg::kGoalPosition), 0x0302);
}

TEST(HwWireTiming, ReferenceNumbersAt1Mbps) {
  EXPECT_NEAR(wire_time_s(35, 1e6), 350e-6, 1e-12);
  // READ of present position: 8 out + 8 back.
  EXPECT_NEAR(reply_timeout_s(8, 8, 1e6, 0.0, 0.0), 160e-6, 1e-12);
  EXPECT_NEAR(reply_timeout_s(8, 8, 1e6, 500e-6, 0.0), 660e-6, 1e-12);
  EXPECT_NEAR(wire_time_s(35, 1e6) + 9 * reply_timeout_s(8, 8, 1e6, 0.0, 0.0), 1.79e-3, 1e-9);
  EXPECT_NEAR(wire_time_s(35, 1e6) + 9 * reply_timeout_s(8, 8, 1e6, 500e-6, 0.0), 6.29e-3, 1e-9);
}
