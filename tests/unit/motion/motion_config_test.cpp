// bringup/config/{motion,joints}.yaml: they load, agree with the library's documented defaults, and
// bad values are refused with file, line and key.
#include "conbe/runtime/config.hpp"
#include "conbe/testing/temp_dir.hpp"
#include "motion_params.hpp"

#include <gtest/gtest.h>

namespace cm = conbe::motion;

namespace {
const std::string kDir = std::string(CONBE_SOURCE_DIR) + "/bringup/config/";

cm::MotionConfig load(const std::string& file, const std::vector<std::string>& overrides = {}) {
  conbe::rt::Parameters params;
  cm::declare_motion_parameters(params);
  params.load(file, overrides);
  return cm::motion_config(params);
}

std::string error_of(const std::string& file, const std::vector<std::string>& overrides) {
  try {
    (void)load(file, overrides);
  } catch (const conbe::rt::ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(MotionConfig, ShippedFilesLoadAndMatchTheDocumentedDefaults) {
  const cm::MotionConfig c = load(kDir + "motion.yaml");
  const cm::MotionConfig d = cm::MotionConfig::defaults();
  EXPECT_NEAR(c.arm.total_m(), 0.450, 1e-12);
  EXPECT_EQ(c.arm_joints.size(), 7u);
  EXPECT_EQ(c.head_joints.size(), 2u);
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_EQ(c.arm_joints[i].name, d.arm_joints[i].name);
    EXPECT_DOUBLE_EQ(c.arm_joints[i].min_rad, d.arm_joints[i].min_rad) << d.arm_joints[i].name;
    EXPECT_DOUBLE_EQ(c.arm_joints[i].max_rad, d.arm_joints[i].max_rad) << d.arm_joints[i].name;
    EXPECT_DOUBLE_EQ(c.arm_joints[i].max_velocity_rad_s, d.arm_joints[i].max_velocity_rad_s);
    EXPECT_DOUBLE_EQ(c.arm_joints[i].home_rad, d.arm_joints[i].home_rad) << d.arm_joints[i].name;
  }
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(c.head_joints[i].name, d.head_joints[i].name);
    EXPECT_DOUBLE_EQ(c.head_joints[i].min_rad, d.head_joints[i].min_rad);
    EXPECT_DOUBLE_EQ(c.head_joints[i].max_rad, d.head_joints[i].max_rad);
  }
  EXPECT_NEAR(c.hand_camera.fx_px, d.hand_camera.fx_px, 0.01);
  EXPECT_NEAR(c.head_camera.fx_px, d.head_camera.fx_px, 0.01);
  EXPECT_EQ(c.withdrawn_rad, d.withdrawn_rad);
  EXPECT_EQ(c.emotion_speed_scale, d.emotion_speed_scale);
}

TEST(MotionConfig, WrongListSizesNameTheKey) {
  EXPECT_NE(error_of(kDir + "motion.yaml", {"link_lengths_m:=[0.1, 0.1]"}).find("key 'link_lengths_m': expected 5 numbers"),
            std::string::npos);
  EXPECT_NE(error_of(kDir + "motion.yaml", {"emotion_speed_scale:=[1, 1, 1, 0, 1, 1]"}).find("speed scales"),
            std::string::npos);
}

TEST(MotionConfig, JointsFileErrorsNameFileLineAndKey) {
  conbe::testing::TempDir dir;
  const std::string twice = dir.write("twice.yaml",
                                      "joints:\n"
                                      "  - {name: a, min_rad: -1, max_rad: 1, max_velocity_rad_s: 1, home_rad: 0}\n"
                                      "  - {name: a, min_rad: -1, max_rad: 1, max_velocity_rad_s: 1, home_rad: 0}\n");
  try {
    (void)cm::load_joints(twice);
    FAIL() << "accepted a joint listed twice";
  } catch (const conbe::rt::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("twice.yaml:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("listed twice"), std::string::npos) << e.what();
  }
  const std::string missing = dir.write("missing.yaml",
                                        "joints:\n"
                                        "  - {name: arm_joint1, min_rad: -1, max_rad: 1, max_velocity_rad_s: 1, home_rad: 0}\n");
  const std::string msg = error_of(kDir + "motion.yaml", {"joints_file:=" + missing});
  EXPECT_NE(msg.find("arm_joint2"), std::string::npos) << msg;
  const std::string home = dir.write("home.yaml",
                                     "joints:\n"
                                     "  - {name: j, min_rad: -1, max_rad: 1, max_velocity_rad_s: 1, home_rad: 2}\n");
  try {
    (void)cm::load_joints(home);
    FAIL() << "accepted a home outside the range";
  } catch (const conbe::rt::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("home_rad"), std::string::npos) << e.what();
  }
}
