#include "conbe/runtime/sequence_gaps.hpp"

#include <gtest/gtest.h>

using conbe::rt::SequenceGaps;

namespace {
SequenceGaps::WriterId writer(uint8_t n) {
  SequenceGaps::WriterId id{};
  id[15] = n;
  return id;
}
}  // namespace

TEST(SequenceGaps, ConsecutiveSamplesMissNothingAndTheFirstSampleStartsTheCount) {
  SequenceGaps gaps;
  for (uint64_t s = 40; s <= 50; ++s) gaps.saw(writer(1), s);  // joined late: 1..39 were not for it
  EXPECT_EQ(gaps.missed(), 0u);
}

TEST(SequenceGaps, AJumpCountsTheSamplesSkippedOver) {
  SequenceGaps gaps;
  gaps.saw(writer(1), 1);
  gaps.saw(writer(1), 2);
  gaps.saw(writer(1), 35);  // 3..34 overwritten in a keep-last history of 32
  gaps.saw(writer(1), 36);
  EXPECT_EQ(gaps.missed(), 32u);
}

TEST(SequenceGaps, WritersAreCountedApartAndARepeatOrOlderSampleIsNoGap) {
  SequenceGaps gaps;
  gaps.saw(writer(1), 1);
  gaps.saw(writer(2), 7);
  gaps.saw(writer(1), 3);  // 2 missed
  gaps.saw(writer(2), 8);
  gaps.saw(writer(1), 3);
  gaps.saw(writer(1), 2);
  gaps.saw(writer(1), 4);
  EXPECT_EQ(gaps.missed(), 1u);
}
