#include "conbe/runtime/topic_filter.hpp"

#include <gtest/gtest.h>

using namespace conbe::rt;

TEST(TopicFilter, NoPatternsKeepEverything) { EXPECT_TRUE(TopicFilter({}).matches("/anything")); }

TEST(TopicFilter, PatternsAreShellWildcardsRelativeToConbe) {
  const TopicFilter f({"features/*", "/diagnostics", "/conbe/emo?ion"});
  EXPECT_TRUE(f.matches("/conbe/features/head"));
  EXPECT_TRUE(f.matches("/diagnostics"));
  EXPECT_TRUE(f.matches("/conbe/emotion"));
  EXPECT_FALSE(f.matches("/conbe/behavior"));
  EXPECT_FALSE(f.matches("/rosout"));
}

TEST(TopicFilter, RosTopicOfDdsTopic) {
  EXPECT_EQ(ros_topic_of("rt/conbe/emotion"), "/conbe/emotion");
  EXPECT_EQ(ros_topic_of("ros_discovery_info"), "");
}

TEST(TopicFilter, AnnouncedAsOneTextAndBack) {
  const TopicFilter f({"features/*", "/diagnostics"});
  EXPECT_EQ(f.announced(), "/conbe/features/*\n/diagnostics");
  const TopicFilter back = TopicFilter::from_announced(f.announced());
  EXPECT_EQ(back.patterns(), f.patterns());
  EXPECT_TRUE(back.matches("/conbe/features/hand"));
  EXPECT_FALSE(back.matches("/conbe/emotion"));
  // Every topic: "*", which matches every topic again.
  EXPECT_EQ(TopicFilter({}).announced(), "*");
  EXPECT_TRUE(TopicFilter::from_announced("*").matches("/conbe/emotion"));
  EXPECT_TRUE(TopicFilter::from_announced("*").matches("/diagnostics"));
}
