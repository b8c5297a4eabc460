// The pairing gate's rule (pairing_gate.hpp): every component on the host that reports must list
// every other one as paired. No DDS: the members are made up.
#include "pairing_gate.hpp"

#include <gtest/gtest.h>

namespace {

using conbe::rt::detail::GateMember;
using conbe::rt::detail::format_pids;
using conbe::rt::detail::parse_pids;
using conbe::rt::detail::unpaired_pair;

GateMember member(const std::string& name, long pid, std::optional<std::set<long>> paired, bool reports = true) {
  return GateMember{name, pid, reports, std::move(paired)};
}

TEST(PairingGate, OpensWhenEveryReportingMemberListsEveryOther) {
  const std::vector<GateMember> members{member("replay", 10, std::nullopt, false), member("dopamine", 11, {{10, 12}}),
                                        member("motivation", 12, {{10, 11, 99}})};
  EXPECT_EQ(unpaired_pair(members), std::nullopt);
}

TEST(PairingGate, NamesAPairOneSideOfWhichHasNotPaired) {
  const std::vector<GateMember> members{member("replay", 10, std::nullopt, false), member("dopamine", 11, {{10, 12}}),
                                        member("motivation", 12, {{10}})};
  EXPECT_EQ(unpaired_pair(members), "motivation (pid 12) has not paired with dopamine (pid 11)");
}

TEST(PairingGate, WaitsForTheFirstReportOfAMemberThatReports) {
  const std::vector<GateMember> members{member("replay", 10, std::nullopt, false), member("dopamine", 11, std::nullopt)};
  EXPECT_EQ(unpaired_pair(members), "dopamine (pid 11) has not reported its pairs yet");
}

TEST(PairingGate, AMemberWithoutAHeartbeatIsOnlyCheckedFromTheOthersSide) {
  // Paired with by dopamine: nothing else to wait for.
  EXPECT_EQ(unpaired_pair({member("tool", 13, std::nullopt, false), member("dopamine", 11, {{13}})}), std::nullopt);
  EXPECT_EQ(unpaired_pair({member("tool", 13, std::nullopt, false), member("dopamine", 11, {{}})}),
            "dopamine (pid 11) has not paired with tool (pid 13)");
}

TEST(PairingGate, PidListsRoundTripAndMalformedOnesAreRefused) {
  EXPECT_EQ(format_pids({412, 415, 433}), "412,415,433");
  EXPECT_EQ(parse_pids("412,415,433"), (std::set<long>{412, 415, 433}));
  EXPECT_EQ(parse_pids(""), std::set<long>{});
  EXPECT_EQ(parse_pids(format_pids({})), std::set<long>{});
  for (const char* bad : {"412,", ",412", "41x", "1,,2", "-3", "99999999999"}) EXPECT_EQ(parse_pids(bad), std::nullopt) << bad;
}

}  // namespace
