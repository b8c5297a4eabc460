// Which of two participants that never paired leaves to be restarted (pairing_watch.hpp). No DDS,
// no clock: times are made up. The pairing view of the discovery records it reads is tested with
// the rest of DiscoveryGraph (discovery_graph_test.cpp).
#include "pairing_watch.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>

namespace {

using namespace std::chrono_literals;
using conbe::rt::detail::PairingPeer;
using conbe::rt::detail::PairingSelf;
using conbe::rt::detail::PairingVerdict;
using conbe::rt::detail::PairingWatch;
using Action = PairingVerdict::Action;

const auto t0 = std::chrono::steady_clock::time_point{} + 1000s;

PairingPeer unpaired(const std::string& prefix, bool restartable, int64_t started_ns) {
  PairingPeer p;
  p.prefix = prefix;
  p.name = "peer_" + prefix;
  p.host = "robot";
  p.pid = 42;
  p.conbe = true;
  p.restartable = restartable;
  p.started_ns = started_ns;
  p.discovered = t0;
  return p;
}

PairingSelf me(const std::string& prefix, bool restartable, int64_t started_ns, bool observer = false) {
  return {prefix, "robot", observer, restartable, started_ns};
}

TEST(PairingWatch, APeerWithEndpointsOrNotYetOverdueIsNoStall) {
  PairingWatch watch(6s);
  const PairingSelf self = me("aa", true, 200);
  PairingPeer paired = unpaired("bb", true, 100);
  paired.paired = true;
  EXPECT_EQ(watch.look(self, {paired}, t0 + 60s).action, Action::None);
  EXPECT_EQ(watch.look(self, {unpaired("cc", false, 100)}, t0 + 5900ms).action, Action::None);
}

TEST(PairingWatch, APairedPeerWithAnEndpointPairThatNeverMatchedIsAStallCountedFromWhenBothWereThere) {
  PairingWatch watch(6s);
  const PairingSelf self = me("aa", true, 200);
  PairingPeer peer = unpaired("bb", true, 100);
  peer.paired = true;
  peer.unmatched_since = t0 + 30s;
  peer.unmatched = "its writer on rt/conbe/behavior and our reader";
  EXPECT_EQ(watch.look(self, {peer}, t0 + 35s).action, Action::None);  // 5 s: matching may take that long
  const auto v = watch.look(self, {peer}, t0 + 36s);
  EXPECT_EQ(v.action, Action::RestartSelf);  // the later-started side, as for a pair that never paired
  EXPECT_DOUBLE_EQ(v.waited_s, 6.0);
  EXPECT_EQ(v.peer.unmatched, "its writer on rt/conbe/behavior and our reader");
}

TEST(PairingWatch, OfTwoRestartableSidesTheLaterStartedOneGoes) {
  PairingWatch younger(6s), older(6s);
  // Both sides see the same stall at the same time; exactly one of them goes.
  const PairingSelf a = me("aa", true, 200), b = me("bb", true, 100);
  const auto va = younger.look(a, {unpaired("bb", true, 100)}, t0 + 6s);
  const auto vb = older.look(b, {unpaired("aa", true, 200)}, t0 + 6s);
  EXPECT_EQ(va.action, Action::RestartSelf);
  EXPECT_EQ(va.peer.prefix, "bb");
  EXPECT_DOUBLE_EQ(va.waited_s, 6.0);
  EXPECT_EQ(vb.action, Action::WaitForPeer);
}

TEST(PairingWatch, StartedTogetherTheGreaterPrefixGoes) {
  PairingWatch watch_a(6s), watch_b(6s);
  EXPECT_EQ(watch_a.look(me("aa", true, 100), {unpaired("bb", true, 100)}, t0 + 6s).action, Action::WaitForPeer);
  EXPECT_EQ(watch_b.look(me("bb", true, 100), {unpaired("aa", true, 100)}, t0 + 6s).action, Action::RestartSelf);
}

TEST(PairingWatch, ARestartableSideGoesForAPeerThatIsNot) {
  // The stall detector (restart: never) started after behavior: behavior goes.
  PairingWatch watch(6s);
  EXPECT_EQ(watch.look(me("aa", true, 100), {unpaired("bb", false, 200)}, t0 + 6s).action, Action::RestartSelf);
}

TEST(PairingWatch, ASideThatIsNotRestartableWaitsAndSaysSoOnce) {
  PairingWatch watch(6s);
  const PairingSelf self = me("aa", false, 200);
  EXPECT_EQ(watch.look(self, {unpaired("bb", true, 100)}, t0 + 6s).action, Action::WaitForPeer);
  EXPECT_EQ(watch.look(self, {unpaired("bb", true, 100)}, t0 + 7s).action, Action::None);
  // Nor does it go after the second timeout: its launcher would not bring it back.
  EXPECT_EQ(watch.look(self, {unpaired("bb", true, 100)}, t0 + 20s).action, Action::None);
}

TEST(PairingWatch, NeitherSideRestartableIsStuckReportedOnce) {
  PairingWatch watch(6s);
  const PairingSelf self = me("aa", false, 200);
  const auto v = watch.look(self, {unpaired("bb", false, 100)}, t0 + 6s);
  EXPECT_EQ(v.action, Action::Stuck);
  EXPECT_EQ(v.peer.name, "peer_bb");
  EXPECT_EQ(watch.look(self, {unpaired("bb", false, 100)}, t0 + 8s).action, Action::None);
}

TEST(PairingWatch, AStallOnlyThisSideSeesIsItsToEndAfterTwiceTheTimeout) {
  // The peer has this side's endpoints, so it waits for nothing; this side is the older one.
  PairingWatch watch(6s);
  const PairingSelf self = me("aa", true, 100);
  EXPECT_EQ(watch.look(self, {unpaired("bb", true, 200)}, t0 + 6s).action, Action::WaitForPeer);
  EXPECT_EQ(watch.look(self, {unpaired("bb", true, 200)}, t0 + 11s).action, Action::None);
  EXPECT_EQ(watch.look(self, {unpaired("bb", true, 200)}, t0 + 12s).action, Action::RestartSelf);
}

TEST(PairingWatch, WatchingTheRobotNeverRestartsAPartOfIt) {
  // conbe-monitor on the robot (an observer nobody restarts) and motion never paired: motion stays,
  // even past twice the timeout; a bridge that its launcher restarts goes instead.
  PairingWatch motion(6s), bridge(6s);
  PairingPeer monitor = unpaired("mm", false, 300);
  monitor.observer = true;
  const auto v = motion.look(me("aa", true, 100), {monitor}, t0 + 6s);
  EXPECT_EQ(v.action, Action::Stuck);
  EXPECT_EQ(motion.look(me("aa", true, 100), {monitor}, t0 + 30s).action, Action::None);
  EXPECT_EQ(bridge.look(me("bb", true, 50, true), {unpaired("aa", true, 100)}, t0 + 6s).action, Action::RestartSelf);
}

TEST(PairingWatch, APeerOnAnotherHostNeverRestartsThisSide) {
  // A laptop whose network loses discovery traffic must not restart the robot.
  PairingWatch watch(6s);
  PairingPeer remote = unpaired("bb", true, 100);
  remote.host = "laptop";
  EXPECT_EQ(watch.look(me("aa", true, 200), {remote}, t0 + 6s).action, Action::Stuck);
  EXPECT_EQ(watch.look(me("aa", true, 200), {remote}, t0 + 30s).action, Action::None);
}

TEST(PairingWatch, ForeignParticipantsRefusedOnesAndItselfAreNeverStalls) {
  // A participant that is no conbe component may have no endpoints at all; one the DDS Security
  // handshake refused never pairs by design.
  PairingWatch watch(6s);
  PairingPeer foreign = unpaired("bb", false, 100);
  foreign.conbe = false;
  PairingPeer refused = unpaired("cc", false, 100);
  refused.refused = true;
  PairingPeer self_seen = unpaired("aa", false, 100);
  EXPECT_EQ(watch.look(me("aa", true, 200), {foreign, refused, self_seen}, t0 + 60s).action, Action::None);
}

TEST(PairingWatch, APeerThatPairedAfterAReportIsReportedAgainIfItStallsAnew) {
  PairingWatch watch(6s);
  const PairingSelf self = me("aa", false, 200);
  EXPECT_EQ(watch.look(self, {unpaired("bb", false, 100)}, t0 + 6s).action, Action::Stuck);
  PairingPeer paired = unpaired("bb", false, 100);
  paired.paired = true;
  EXPECT_EQ(watch.look(self, {paired}, t0 + 7s).action, Action::None);
  EXPECT_EQ(watch.look(self, {unpaired("bb", false, 100)}, t0 + 8s).action, Action::Stuck);
}

TEST(PairingWatch, TheTimeoutComesFromTheEnvironmentOrIsRefusedNamingIt) {
  ::unsetenv("CONBE_PAIRING_TIMEOUT_S");
  EXPECT_EQ(conbe::rt::detail::pairing_timeout_from_environment(6s), 6s);
  ::setenv("CONBE_PAIRING_TIMEOUT_S", "1.5", 1);
  EXPECT_EQ(conbe::rt::detail::pairing_timeout_from_environment(6s), 1500ms);
  for (const char* bad : {"0", "-1", "soon", "2s"}) {
    ::setenv("CONBE_PAIRING_TIMEOUT_S", bad, 1);
    try {
      (void)conbe::rt::detail::pairing_timeout_from_environment(6s);
      ADD_FAILURE() << bad << " was taken";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("CONBE_PAIRING_TIMEOUT_S"), std::string::npos) << e.what();
    }
  }
  ::unsetenv("CONBE_PAIRING_TIMEOUT_S");
}

}  // namespace
