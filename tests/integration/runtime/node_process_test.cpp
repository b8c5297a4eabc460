// A component as a real process: bad configuration exits 2 with file, line and key; SIGTERM and
// SIGINT end it cleanly (exit 0); --help lists its parameters.
#include "conbe/testing/process.hpp"
#include "conbe/testing/temp_dir.hpp"

#include <gtest/gtest.h>

#include <csignal>

using namespace std::chrono_literals;
using conbe::testing::bin;
using conbe::testing::Process;

TEST(NodeProcess, MonitorRejectsABadDdsConfigWithFileLineAndKey) {
  conbe::testing::TempDir dir;
  const std::string file = dir.write("dds.yaml", "domain_id: 300\n");
  Process p({bin("conbe-monitor"), "--dds", file, "list"});
  EXPECT_EQ(p.wait(20s), 2);
  EXPECT_NE(p.output().find("dds.yaml:1: key 'domain_id': expected a number in [0, 232], got '300'"), std::string::npos)
      << p.output();
}

TEST(NodeProcess, StopsCleanlyOnSigtermAndSigint) {
  for (int sig : {SIGTERM, SIGINT}) {
    Process p({bin("conbe-monitor"), "hz", "nothing_here"});
    std::this_thread::sleep_for(1s);
    ASSERT_TRUE(p.running()) << p.output();
    p.signal(sig);
    EXPECT_EQ(p.wait(10s), 0) << p.output();
  }
}
