// The whole recognition chain in one process (no DDS): generator scene -> vision -> dopamine ->
// motivation, on the thesis's two conditions (§4.4 experiments I and II): the liking object raises
// the motivation, the disliking object lowers it and it recovers once the object is withdrawn.

#include "conbe/testing/recognition_chain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace {

struct Sample {
  std::string phase;
  double dopamine, motivation;
  conbe::dopamine::Condition condition;
};

std::vector<Sample> run(int condition) {
  std::vector<Sample> out;
  for (const auto& f : conbe::testing::run_recognition_chain(condition))
    out.push_back({f.phase, f.dopamine.total, f.motivation.value, f.dopamine.condition});
  return out;
}

double last_of(const std::vector<Sample>& s, const std::string& phase, double Sample::*field) {
  double v = NAN;
  for (const auto& x : s)
    if (x.phase == phase) v = x.*field;
  return v;
}

TEST(RecognitionChain, Condition1LikingBallRaisesMotivation) {
  const auto s = run(1);
  EXPECT_EQ(last_of(s, "search", &Sample::motivation), 0.0);
  std::map<conbe::dopamine::Condition, int> seen;
  for (const auto& x : s) {
    ++seen[x.condition];
    EXPECT_GE(x.dopamine, 0.0);  // no blue object in condition 1
  }
  EXPECT_EQ(seen[conbe::dopamine::Condition::LikingFirstSeen], 1);
  EXPECT_GT(seen[conbe::dopamine::Condition::LikingDistanceChanged], 10);
  EXPECT_GT(seen[conbe::dopamine::Condition::LikingUnmoved], 100);
  EXPECT_GT(last_of(s, "approach", &Sample::motivation), 0.5);
  // Held (grasped): the dopamine keeps rising towards 1, the motivation towards 2 (4-19).
  EXPECT_GT(last_of(s, "grasped", &Sample::dopamine), 0.95);
  EXPECT_NEAR(last_of(s, "grasped", &Sample::motivation), 2.0, 0.1);
}

TEST(RecognitionChain, Condition2DislikingObjectLowersMotivationUntilWithdrawn) {
  const auto s = run(2);
  for (const auto& x : s) EXPECT_LE(x.dopamine, 0.0);  // no green object in condition 2
  const double near = last_of(s, "near", &Sample::motivation);
  EXPECT_LT(near, -0.3);
  EXPECT_LT(last_of(s, "withdraw", &Sample::motivation), 0.0);
  // Gone: the negative dopamine falls (4-7) and the motivation returns towards 0.
  EXPECT_GT(last_of(s, "gone", &Sample::motivation), 0.5 * last_of(s, "withdraw", &Sample::motivation));
  EXPECT_GT(last_of(s, "gone", &Sample::dopamine), -0.05);
}

}  // namespace
