// replay.decode:=reduced (docs/dataset.md) against the thesis's full decode, the whole chain in
// lockstep on the bundled conditions 1 and 2: the same emotions and behaviors in the same order,
// each change at most one frame away from where the full decode has it. Both runs are deterministic
// (lockstep, computed from the stamps), so this holds on every machine.
#include "chain_run.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

namespace {

using conbe::report::TimelineRow;

struct Change {
  size_t row;
  uint8_t to;
};

std::vector<Change> changes(const std::vector<TimelineRow>& rows, uint8_t TimelineRow::*state) {
  std::vector<Change> out;
  for (size_t i = 0; i < rows.size(); ++i)
    if (i == 0 || rows[i].*state != rows[i - 1].*state) out.push_back({i, rows[i].*state});
  return out;
}

void expect_same_states_within_a_frame(int condition) {
  std::string error;
  const auto full = conbe::replay_tests::chain_timeline(condition, "markov", error);
  ASSERT_TRUE(full) << error;
  const auto reduced = conbe::replay_tests::chain_timeline(condition, "markov", error, {"decode:=reduced"});
  ASSERT_TRUE(reduced) << error;
  ASSERT_EQ(reduced->size(), full->size());
  for (auto state : {&TimelineRow::expressed, &TimelineRow::selected}) {
    const auto a = changes(*full, state), b = changes(*reduced, state);
    ASSERT_EQ(a.size(), b.size()) << "condition " << condition << ": a state more or less";
    for (size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].to, b[i].to) << "condition " << condition << ", change " << i;
      EXPECT_LE(std::abs(static_cast<long>(a[i].row) - static_cast<long>(b[i].row)), 1)
          << "condition " << condition << ", change " << i << " at row " << a[i].row << " (full) and " << b[i].row;
    }
  }
}

TEST(ReducedDecode, Condition1GivesTheSameStatesInOrderEachWithinAFrame) {
  if (!conbe::replay_tests::chain_built()) GTEST_SKIP() << "the chain's executables are not all built";
  expect_same_states_within_a_frame(1);
}

TEST(ReducedDecode, Condition2GivesTheSameStatesInOrderEachWithinAFrame) {
  if (!conbe::replay_tests::chain_built()) GTEST_SKIP() << "the chain's executables are not all built";
  expect_same_states_within_a_frame(2);
}

}  // namespace
