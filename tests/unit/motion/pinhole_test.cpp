// The pinhole model that places a blob of the hand camera and steers the head.
#include "conbe/motion/pinhole.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <numbers>

namespace cm = conbe::motion;

TEST(Pinhole, CentreIsTheOpticalAxisAndDistanceIsTheFeelingDistance) {
  const auto cam = cm::PinholeCamera::from_fov(80, 60, std::numbers::pi / 3);
  const auto p = cm::blob_position(cam, {39.5, 29.5, 25.0, 80, 60}, 0.02, 1.0);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x(), 0.25, 1e-12);  // 25 cm
  EXPECT_NEAR(p->y(), 0.0, 1e-12);
  EXPECT_NEAR(p->z(), 0.0, 1e-12);
}

TEST(Pinhole, RightAndDownMapToMinusYAndMinusZ) {
  const auto cam = cm::PinholeCamera::from_fov(80, 60, std::numbers::pi / 3);
  const auto p = cm::blob_position(cam, {79.5, 59.5, 30.0, 80, 60}, 0.02, 1.0);
  ASSERT_TRUE(p);
  EXPECT_LT(p->y(), 0);
  EXPECT_LT(p->z(), 0);
  EXPECT_NEAR(p->norm(), 0.30, 1e-12);
  // The image edge is half the field of view off the axis.
  const auto g = cm::gaze_offset(cam, {79.5, 29.5, 30.0, 80, 60});
  ASSERT_TRUE(g);
  EXPECT_NEAR(g->yaw_rad, -std::numbers::pi / 6, 1e-9);
}

TEST(Pinhole, OtherImageSizesScaleTheIntrinsics) {
  const auto cam = cm::PinholeCamera::from_fov(80, 60, std::numbers::pi / 3);
  const auto a = cm::gaze_offset(cam, {60.0, 20.0, 0, 80, 60});
  const auto b = cm::gaze_offset(cam, {120.5, 40.5, 0, 160, 120});
  ASSERT_TRUE(a && b);
  EXPECT_NEAR(a->yaw_rad, b->yaw_rad, 1e-9);
  EXPECT_NEAR(a->pitch_rad, b->pitch_rad, 1e-9);
}

TEST(Pinhole, AbsentOrBrokenBlobsGiveNothing) {
  const auto cam = cm::PinholeCamera::from_fov(80, 60, std::numbers::pi / 3);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(cm::blob_position(cam, {40, 30, 0.0, 80, 60}, 0.02, 1.0));  // features: 0 = absent
  EXPECT_FALSE(cm::blob_position(cam, {40, 30, -5.0, 80, 60}, 0.02, 1.0));
  EXPECT_FALSE(cm::blob_position(cam, {40, 30, nan, 80, 60}, 0.02, 1.0));
  EXPECT_FALSE(cm::blob_position(cam, {40, 30, inf, 80, 60}, 0.02, 1.0));
  EXPECT_FALSE(cm::blob_position(cam, {nan, 30, 20, 80, 60}, 0.02, 1.0));
  EXPECT_FALSE(cm::blob_position(cam, {1e9, 30, 20, 80, 60}, 0.02, 1.0));
  EXPECT_FALSE(cm::gaze_offset(cam, {40, inf, 20, 80, 60}));
  EXPECT_FALSE(cm::gaze_offset(cam, {40, 30, 20, 0, 60}));
  // A huge feeling distance is clamped to the maximum range.
  const auto far = cm::blob_position(cam, {40, 30, 1e6, 80, 60}, 0.02, 1.0);
  ASSERT_TRUE(far);
  EXPECT_NEAR(far->norm(), 1.0, 1e-12);
}
