// conbe-report's pure parts: the exact 5-way join, the CSV round trip, the stats, the picture.
#include "conbe/report/timeline_assembler.hpp"
#include "conbe/report/timeline_csv.hpp"
#include "conbe/report/timeline_plot.hpp"
#include "conbe/report/timeline_stats.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

namespace {

using namespace conbe::report;

TimelineRow row(uint64_t seq, double t_s, uint8_t expressed, uint8_t selected, const std::string& phase = "") {
  TimelineRow r;
  r.seq = seq;
  r.stamp_s = t_s;
  r.motivation = 0.1 * static_cast<double>(seq);
  r.dopamine_total = -0.03 * static_cast<double>(seq) + 1.0 / 3.0;
  r.affective = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  r.behavioral = {0.9, 0.8, 0.7, 0.6, 0.5, 0.4, 0.3, 0.2, 0.1};
  r.emotion_p = {0.5, 0.1, 0.1, 0.1, 0.1, 0.1};
  r.behavior_p.fill(1.0 / 9.0);
  r.expressed = expressed;
  r.selected = selected;
  r.phase = phase;
  return r;
}

TEST(Timeline, AssemblerReleasesRowsWhenAllFivePartsArrived) {
  TimelineAssembler a;
  a.add(2, MotivationPart{2.0, 0.5, 0.1});
  a.add(1, MotivationPart{1.0, 0.4, 0.1});
  a.add(1, DopaminePart{0.3, -0.1, 0.2});
  a.add(1, FactorsPart{});
  a.add(1, EmotionPart{{0, 1, 0, 0, 0, 0}, 1});
  EXPECT_TRUE(a.take_complete().empty());
  a.add(1, BehaviorPart{{}, 3});
  const auto rows = a.take_complete();
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].seq, 1u);
  EXPECT_DOUBLE_EQ(rows[0].stamp_s, 1.0);
  EXPECT_DOUBLE_EQ(rows[0].dopamine_total, 0.2);
  EXPECT_EQ(rows[0].expressed, 1);
  EXPECT_EQ(rows[0].selected, 3);
  EXPECT_EQ(a.incomplete(), 1u);
  EXPECT_EQ(a.last_complete_seq(), 1);
}

TEST(Timeline, CsvRoundTripsBitForBit) {
  std::vector<TimelineRow> rows{row(0, 1.0, 0, 0, "search"), row(1, 1.0 + 1.0 / 30.0, 2, 3, "approach")};
  std::stringstream s;
  write_timeline_csv(s, rows);
  const auto back = read_timeline_csv(s, "mem");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].stamp_s, rows[1].stamp_s);
  EXPECT_EQ(back[1].dopamine_total, rows[1].dopamine_total);
  EXPECT_EQ(back[1].expressed, 2);
  EXPECT_EQ(back[1].selected, 3);
  EXPECT_EQ(back[1].phase, "approach");
  EXPECT_EQ(back[0].phase, "search");
}

TEST(Timeline, MalformedCsvNamesTheLine) {
  std::stringstream s;
  s << timeline_csv_header() << "\n1,2,3\n";
  try {
    (void)read_timeline_csv(s, "t.csv");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("t.csv:2"), std::string::npos) << e.what();
  }
}

TEST(Timeline, SharesAndSwitches) {
  std::vector<TimelineRow> rows;
  for (int k = 0; k < 60; ++k) rows.push_back(row(static_cast<uint64_t>(k), k * 1.0, k < 30 ? 0 : 2, k % 2 ? 1 : 0, k < 30 ? "a" : "b"));
  const auto e = emotion_shares(rows, in_phase("b"));
  EXPECT_DOUBLE_EQ(e[2], 1.0);
  const auto all = emotion_shares(rows);
  EXPECT_DOUBLE_EQ(all[0], 0.5);
  EXPECT_NEAR(emotion_switches_per_minute(rows), 1.0 / (59.0 / 60.0), 1e-12);
  EXPECT_NEAR(behavior_switches_per_minute(rows), 59.0 / (59.0 / 60.0), 1e-12);
  const auto w = behavior_shares(rows, in_window(rows, 0.0, 10.0));
  EXPECT_DOUBLE_EQ(w[0], 0.5);
}

TEST(Timeline, PlotDrawsAPicture) {
  std::vector<TimelineRow> rows;
  for (int k = 0; k < 300; ++k) rows.push_back(row(static_cast<uint64_t>(k), k / 30.0, static_cast<uint8_t>(k / 50), static_cast<uint8_t>(k / 34), k < 150 ? "search" : "near"));
  const cv::Mat img = draw_timeline(rows, {1200, "test"});
  EXPECT_EQ(img.cols, 1200);
  EXPECT_GT(img.rows, 500);
  EXPECT_EQ(img.type(), CV_8UC3);
  EXPECT_FALSE(draw_timeline({}, {}).empty());
}

}  // namespace
