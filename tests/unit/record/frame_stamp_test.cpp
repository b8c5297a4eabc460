#include "conbe/record/frame_stamp.hpp"
#include "conbe/runtime/schema_registry.hpp"

#include <gtest/gtest.h>

using namespace conbe::record;

TEST(FrameStamp, TheRegistrysStampedTypesAreFound) {
  // conbe's pipeline messages start with FrameRef.header.stamp; the ROS types with a Header.
  for (const char* t : {"conbe_msgs/msg/EmotionState", "conbe_msgs/msg/Features", "conbe_msgs/msg/JointTargets",
                        "sensor_msgs/msg/Image", "sensor_msgs/msg/JointState", "diagnostic_msgs/msg/DiagnosticArray",
                        "std_msgs/msg/Header", "builtin_interfaces/msg/Time"}) {
    const auto* s = conbe::rt::find_schema(t);
    ASSERT_NE(s, nullptr) << t;
    EXPECT_TRUE(starts_with_stamp(t, s->text)) << t;
  }
  EXPECT_FALSE(starts_with_stamp("diagnostic_msgs/msg/KeyValue", conbe::rt::find_schema("diagnostic_msgs/msg/KeyValue")->text));
  EXPECT_FALSE(starts_with_stamp("pkg/msg/T", "uint8 A=1\nfloat64 x\n"));
}

TEST(FrameStamp, ReadsBothByteOrders) {
  const std::vector<uint8_t> le = {0, 1, 0, 0, 0x02, 0, 0, 0, 0x05, 0, 0, 0, 9};
  EXPECT_EQ(leading_stamp_ns(le), 2'000'000'005ull);
  const std::vector<uint8_t> be = {0, 0, 0, 0, 0, 0, 0, 0x02, 0, 0, 0, 0x05};
  EXPECT_EQ(leading_stamp_ns(be), 2'000'000'005ull);
  EXPECT_EQ(leading_stamp_ns(std::vector<uint8_t>{0, 1, 0, 0, 1}), std::nullopt);                    // too short
  EXPECT_EQ(leading_stamp_ns(std::vector<uint8_t>{0, 1, 0, 0, 0xff, 0xff, 0xff, 0xff, 0, 0, 0, 0}), std::nullopt);  // negative
  EXPECT_EQ(leading_stamp_ns(std::vector<uint8_t>{0, 7, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0}), std::nullopt);  // not plain CDR
}
