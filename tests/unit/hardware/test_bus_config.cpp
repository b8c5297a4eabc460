// The bus config and joints.yaml: the defaults parse, and every mistake names file, line and key.
#include "conbe/hw_dynamixel/bus_config.hpp"

#include <gtest/gtest.h>

using namespace conbe::hw;

namespace {
std::string error_of(const std::string& yaml) {
  try {
    (void)parse_servos(conbe::rt::ConfigNode::load_string(yaml, "hw.yaml").child("servos"));
  } catch (const conbe::rt::ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(HwBusConfig, TheXSeriesChainHasTheSameJointsAndIdsOnProtocol2) {
  const auto thesis = load_servos(std::string(CONBE_SOURCE_DIR) + "/bringup/config/hw_dynamixel.yaml");
  const auto x = load_servos(std::string(CONBE_SOURCE_DIR) + "/bringup/config/hw_dynamixel_x.yaml");
  ASSERT_EQ(x.size(), thesis.size());
  for (size_t i = 0; i < x.size(); ++i) {
    EXPECT_EQ(x[i].joint, thesis[i].joint);
    EXPECT_EQ(x[i].id, thesis[i].id);
    EXPECT_EQ(x[i].model->protocol(), Protocol::V2) << x[i].joint;
  }
  const auto params = conbe::rt::ConfigNode::load_file(std::string(CONBE_SOURCE_DIR) + "/bringup/config/hw_dynamixel_x.yaml");
  EXPECT_EQ(params.get<int>("protocol"), 2);
}

TEST(HwBusConfig, DefaultFilesParse) {
  const auto servos = load_servos(std::string(CONBE_SOURCE_DIR) + "/bringup/config/hw_dynamixel.yaml");
  ASSERT_EQ(servos.size(), 9u);
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(servos[i].id, i + 1);
    EXPECT_EQ(servos[i].model->name, "DX-117");  // §3.1.1.1
  }
  EXPECT_EQ(servos[7].joint, "head_yaw");
  EXPECT_EQ(servos[7].model->name, "RX-64");  // §3.1.2.1
  EXPECT_EQ(servos[8].joint, "head_pitch");
  EXPECT_EQ(servos[8].model->name, "DX-117");
  const auto limits = load_joint_limits(std::string(CONBE_SOURCE_DIR) + "/bringup/config/joints.yaml");
  for (const auto& s : servos) EXPECT_TRUE(limits.count(s.joint)) << s.joint;
}

TEST(HwBusConfig, ErrorsNameFileLineAndKey) {
  EXPECT_EQ(error_of("servos:\n  - {joint: a, id: 1, model: AX-12}\n"),
            "hw.yaml:2: key 'servos[0].model': expected one of DX-117, RX-64, XM430-W350, XL430-W250, XM540-W270, XH430-W350, got 'AX-12'");
  EXPECT_EQ(error_of("servos:\n  - {joint: a, id: 300, model: DX-117}\n"),
            "hw.yaml:2: key 'servos[0].id': expected an integer in [0, 253], got '300'");
  EXPECT_EQ(error_of("servos:\n  - {joint: a, id: 1, model: DX-117}\n  - {joint: b, id: 1, model: DX-117}\n"),
            "hw.yaml:3: key 'servos[1].id': id 1 used twice");
  EXPECT_EQ(error_of("servos:\n  - {joint: a, id: 1, model: DX-117, direction: 2}\n"),
            "hw.yaml:2: key 'servos[0].direction': expected 1 or -1, got '2'");
  EXPECT_EQ(error_of("servos:\n  - {joint: a, id: 1, model: DX-117, colour: red}\n").rfind(
                "hw.yaml:2: key 'servos[0].colour': unknown key", 0),
            0u);
  EXPECT_NE(error_of("servos:\n  - {id: 1, model: DX-117}\n").find("hw.yaml:2: key 'servos[0].joint': missing"),
            std::string::npos);
  EXPECT_EQ(error_of("servos:\n  - {joint: a, id: 1, model: DX-117, torque_limit_ratio: 2}\n"),
            "hw.yaml:2: key 'servos[0].torque_limit_ratio': expected a number in [0, 1], got '2'");
  EXPECT_NE(error_of("servos: []\n").find("expected a non-empty list"), std::string::npos);
}

TEST(HwBusConfig, AnUnknownKeyInJointsYamlIsRefused) {
  // Issue 13: a misspelt limit (max_rads) was ignored by the hardware (motion refuses it too).
  try {
    static_cast<void>(parse_joint_limits(conbe::rt::ConfigNode::load_string(
        "joints:\n  - {name: a, min_rad: -1, max_rad: 1, max_velocity_rad_s: 1}\n"
        "  - {name: b, min_rad: -1, max_rads: 1, max_rad: 1, max_velocity_rad_s: 1}\n",
        "joints.yaml").child("joints")));
    FAIL() << "no error";
  } catch (const conbe::rt::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("joints.yaml:3: key 'joints[1].max_rads': unknown key", 0), 0u) << e.what();
  }
}
