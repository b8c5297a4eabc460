// Repeated warnings are rate-limited with a count, and nothing is lost from the count (issue 13:
// a 10 kHz NaN flood wrote a line per sample).
#include "conbe/runtime/throttled_log.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <regex>

using conbe::rt::ThrottledLog;
using namespace std::chrono_literals;

TEST(ThrottledLog, AFloodBecomesALinePerSecondWithCounts) {
  std::vector<std::string> lines;
  ThrottledLog log([&lines](const std::string& l) { lines.push_back(l); }, 1s);
  const auto t0 = ThrottledLog::Clock::time_point{};
  // 10 s of a 10 kHz flood under one key, and one other warning.
  for (int i = 0; i < 100000; ++i) log.warn("nan", "frame " + std::to_string(i) + ": NaN", t0 + i * 100us);
  log.warn("other", "something else", t0 + 5s);
  log.flush();
  EXPECT_EQ(log.total(), 100001u);
  EXPECT_LE(lines.size(), 13u);
  EXPECT_GE(lines.size(), 11u);
  EXPECT_EQ(lines.front(), "frame 0: NaN");  // the first at once, as it is
  // Every warning is either written or counted in a line.
  uint64_t accounted = 0;
  const std::regex more(R"(\+?(\d+) more like it)");
  for (const auto& l : lines) {
    std::smatch m;
    accounted += 1;
    if (std::regex_search(l, m, more)) accounted += std::stoull(m[1].str()) - (l.find("the last of") != std::string::npos ? 1 : 0);
  }
  EXPECT_EQ(accounted, 100001u);
  EXPECT_THAT(lines, ::testing::Contains("something else"));
}
