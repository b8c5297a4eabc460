// Experiment II (§4.4.2, Figs. 4-37, 4-42) on the generated condition 1 and 2 datasets, the whole
// chain in lockstep: each phase of the ground truth (docs/dataset.md) is checked by the share of
// its frames that express an emotion / select a behavior, never by exact frames.
//   condition 1: search: look around / interest (flesh) with Neutral; approach: interest (green) and
//                approach with Neutral -> Hope and Happiness; grasped: catch with Happiness.
//   condition 2: approach: look around (blue) / alert with Sadness and Fear; near: alert / avoid with
//                Disgust; withdraw / gone: Hope comes back.
#include "chain_run.hpp"
#include "conbe/report/timeline_stats.hpp"

#include <gtest/gtest.h>

namespace {

using namespace conbe;
using behavior::BehaviorClass;
using emotion::EmotionClass;

double share(const std::array<double, emotion::kEmotionCount>& s, std::initializer_list<EmotionClass> which) {
  double sum = 0.0;
  for (auto e : which) sum += s[emotion::index(e)];
  return sum;
}
double share(const std::array<double, behavior::kBehaviorCount>& s, std::initializer_list<BehaviorClass> which) {
  double sum = 0.0;
  for (auto b : which) sum += s[behavior::index(b)];
  return sum;
}

std::vector<report::TimelineRow> timeline(int condition) {
  std::string error;
  auto rows = replay_tests::chain_timeline(condition, "markov", error);
  EXPECT_TRUE(rows) << error;
  return rows ? *rows : std::vector<report::TimelineRow>{};
}

TEST(ExperimentII, Condition1LikingBehavior) {
  if (!replay_tests::chain_built()) GTEST_SKIP() << "the chain's executables are not all built";
  const auto rows = timeline(1);
  ASSERT_GT(rows.size(), 300u);
  const auto e_search = report::emotion_shares(rows, report::in_phase("search"));
  const auto b_search = report::behavior_shares(rows, report::in_phase("search"));
  const auto e_approach = report::emotion_shares(rows, report::in_phase("approach"));
  const auto b_approach = report::behavior_shares(rows, report::in_phase("approach"));
  const auto e_grasped = report::emotion_shares(rows, report::in_phase("grasped"));
  const auto b_grasped = report::behavior_shares(rows, report::in_phase("grasped"));

  EXPECT_GE(share(e_search, {EmotionClass::Neutral}), 0.8);
  EXPECT_GE(share(b_search, {BehaviorClass::LookAroundGreen, BehaviorClass::InterestFlesh, BehaviorClass::LookAroundBlue}), 0.6);

  EXPECT_GE(share(e_approach, {EmotionClass::Neutral, EmotionClass::Hope, EmotionClass::Happiness}), 0.95);
  EXPECT_GE(share(e_approach, {EmotionClass::Hope, EmotionClass::Happiness}), 0.3);
  EXPECT_GE(share(b_approach, {BehaviorClass::InterestGreen, BehaviorClass::ApproachGreen}), 0.4);

  EXPECT_GE(share(e_grasped, {EmotionClass::Happiness}), 0.8);
  EXPECT_GE(share(b_grasped, {BehaviorClass::CatchGreen}), 0.7);
  EXPECT_EQ(share(b_grasped, {BehaviorClass::AvoidBlue, BehaviorClass::AlertBlue}), 0.0);
}

TEST(ExperimentII, Condition2DislikingBehavior) {
  if (!replay_tests::chain_built()) GTEST_SKIP() << "the chain's executables are not all built";
  const auto rows = timeline(2);
  ASSERT_GT(rows.size(), 300u);
  const auto e_approach = report::emotion_shares(rows, report::in_phase("approach"));
  const auto b_approach = report::behavior_shares(rows, report::in_phase("approach"));
  const auto e_near = report::emotion_shares(rows, report::in_phase("near"));
  const auto b_near = report::behavior_shares(rows, report::in_phase("near"));
  const auto e_after = report::emotion_shares(rows, [](const report::TimelineRow& r) {
    return r.phase == "withdraw" || r.phase == "gone";
  });

  const auto e_gone = report::emotion_shares(rows, report::in_phase("gone"));
  const std::initializer_list<BehaviorClass> disliking{BehaviorClass::LookAroundBlue, BehaviorClass::AlertBlue,
                                                       BehaviorClass::AvoidBlue, BehaviorClass::AlertFlesh};
  EXPECT_GE(share(e_approach, {EmotionClass::Sadness, EmotionClass::Fear, EmotionClass::Disgust}), 0.8);
  EXPECT_GE(share(e_approach, {EmotionClass::Sadness, EmotionClass::Fear}), 0.4);
  EXPECT_GE(share(b_approach, disliking), 0.9);
  EXPECT_GE(share(b_approach, {BehaviorClass::LookAroundBlue, BehaviorClass::AlertBlue}), 0.4);
  EXPECT_GE(share(e_near, {EmotionClass::Disgust}), 0.6);
  EXPECT_GE(share(b_near, {BehaviorClass::AlertBlue, BehaviorClass::AvoidBlue}), 0.8);
  EXPECT_GE(share(b_near, {BehaviorClass::AvoidBlue}), 0.4);
  // the object withdrawn and gone: Hope comes back
  EXPECT_GE(share(e_gone, {EmotionClass::Hope}), 0.4);
  EXPECT_GT(share(e_after, {EmotionClass::Hope}), 0.1);
}

}  // namespace
