// Our enums (conbe/emotion/emotion_class.hpp, conbe/behavior/behavior_class.hpp) and cognition's
// (conbe/cognition/classes.hpp) index the topics the same way.
#include "conbe/behavior/behavior_class.hpp"
#include "conbe/cognition/classes.hpp"
#include "conbe/emotion/emotion_class.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <string>

namespace {

std::string snake(std::string_view camel) {
  std::string out;
  for (char c : camel) {
    if (std::isupper(static_cast<unsigned char>(c)) && !out.empty()) out += '_';
    out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

TEST(ExpressionClasses, AgreeWithCognition) {
  static_assert(conbe::emotion::kEmotionCount == conbe::cognition::kEmotionCount);
  static_assert(conbe::behavior::kBehaviorCount == conbe::cognition::kBehaviorCount);
  for (std::size_t i = 0; i < conbe::emotion::kEmotionCount; ++i)
    EXPECT_EQ(conbe::emotion::kEmotionNames[i], snake(conbe::cognition::kEmotionNames[i]));
  for (std::size_t i = 0; i < conbe::behavior::kBehaviorCount; ++i)
    EXPECT_EQ(conbe::behavior::kBehaviorNames[i], snake(conbe::cognition::kBehaviorNames[i]));
}

}  // namespace
