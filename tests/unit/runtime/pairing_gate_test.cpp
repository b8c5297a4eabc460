// The pairing gate's rule (pairing_gate.hpp): every component on the host that reports must list
// every other one as paired. No DDS: the members are made up.
#include "pairing_gate.hpp"

#include <gtest/gtest.h>

namespace {

using namespace std::chrono_literals;
using conbe::rt::detail::GateMember;
using conbe::rt::detail::PairingGate;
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

TEST(PairingGate, StaysShutUntilItsMembersStayedTheSameForTheSettle_TheFirstOnesCountAsSettled) {
  const auto t0 = std::chrono::steady_clock::time_point{} + 1000s;
  PairingGate gate(3000ms);
  const std::vector<GateMember> two{member("replay", 10, std::nullopt, false), member("dopamine", 11, {{10, 12}}),
                                    member("motivation", 12, {{10, 11}})};
  EXPECT_EQ(gate.waits_for(two, t0), std::nullopt);  // there before the gate looked: settled
  // motivation left (the watch restarted it): what is left has paired, and yet the gate stays shut.
  const std::vector<GateMember> one{member("replay", 10, std::nullopt, false), member("dopamine", 11, {{10, 12}})};
  EXPECT_EQ(gate.waits_for(one, t0 + 1s), "the components on this host changed 0 ms ago (one restarting may not be back yet)");
  EXPECT_EQ(gate.waits_for(one, t0 + 3999ms), "the components on this host changed 2999 ms ago (one restarting may not be back yet)");
  // Its new run is back, paired: a change again, then open once it lasted.
  const std::vector<GateMember> back{member("replay", 10, std::nullopt, false), member("dopamine", 11, {{10, 13}}),
                                     member("motivation", 13, {{10, 11}})};
  EXPECT_NE(gate.waits_for(back, t0 + 4s), std::nullopt);
  EXPECT_EQ(gate.waits_for(back, t0 + 7s), std::nullopt);
  // A pair that has not paired is named before any settle.
  const std::vector<GateMember> unpaired{member("replay", 10, std::nullopt, false), member("dopamine", 11, {{10}}),
                                         member("motivation", 13, {{10, 11}})};
  EXPECT_EQ(gate.waits_for(unpaired, t0 + 8s), "dopamine (pid 11) has not paired with motivation (pid 13)");
}

TEST(PairingGate, PidListsRoundTripAndMalformedOnesAreRefused) {
  EXPECT_EQ(format_pids({412, 415, 433}), "412,415,433");
  EXPECT_EQ(parse_pids("412,415,433"), (std::set<long>{412, 415, 433}));
  EXPECT_EQ(parse_pids(""), std::set<long>{});
  EXPECT_EQ(parse_pids(format_pids({})), std::set<long>{});
  for (const char* bad : {"412,", ",412", "41x", "1,,2", "-3", "99999999999"}) EXPECT_EQ(parse_pids(bad), std::nullopt) << bad;
}

}  // namespace
