#include "conbe/record/topic_filter.hpp"

#include <gtest/gtest.h>

using namespace conbe::record;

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
