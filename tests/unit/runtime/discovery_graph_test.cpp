// The discovery records of a Node (discovery_graph.hpp) and how they are fed: the identity a
// participant claims (discovery_listener.hpp) and the ROS node names of ros_discovery_info
// (ros_discovery_info.hpp). No DDS entity: GUIDs are made up.
#include "discovery_graph.hpp"
#include "discovery_listener.hpp"
#include "ros_discovery_info.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace {

using namespace std::chrono_literals;
using conbe::rt::EndpointInfo;
using conbe::rt::ParticipantInfo;
using conbe::rt::Qos;
using conbe::rt::detail::DiscoveryGraph;
using conbe::rt::detail::ParticipantRecord;
using eprosima::fastrtps::rtps::GUID_t;

GUID_t guid(uint8_t participant, uint8_t entity) {
  GUID_t g;
  g.guidPrefix.value[0] = 0x01;
  g.guidPrefix.value[11] = participant;
  g.entityId.value[3] = entity;
  return g;
}
GUID_t participant_guid(uint8_t participant) {
  GUID_t g = guid(participant, 0);
  g.entityId = eprosima::fastrtps::rtps::c_EntityId_RTPSParticipant;
  return g;
}

const EndpointInfo* find(const std::vector<EndpointInfo>& all, const GUID_t& g) {
  const std::string id = conbe::rt::detail::to_string(g);
  const auto it = std::find_if(all.begin(), all.end(), [&](const EndpointInfo& e) { return e.guid == id; });
  return it == all.end() ? nullptr : &*it;
}

TEST(DiscoveryGraph, AnEndpointIsNamedAfterItsParticipantOnceThatIsKnown) {
  DiscoveryGraph graph;
  graph.endpoint_discovered(false, true, guid(2, 1), "rt/conbe/emotion", "EmotionState_", true, true);
  auto all = graph.endpoints();
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].participant, "");  // its participant's announcement has not come yet
  EXPECT_TRUE(all[0].is_publisher);
  EXPECT_TRUE(all[0].transient_local);
  graph.participant_discovered(participant_guid(2), {"emotion", "hostA", 42, ""});
  all = graph.endpoints();
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].participant, "emotion");
  EXPECT_EQ(all[0].host, "hostA");
  EXPECT_EQ(all[0].pid, 42);
  EXPECT_EQ(all[0].topic, "rt/conbe/emotion");
}

TEST(DiscoveryGraph, AParticipantThatLeavesTakesItsEndpointsAndNodeNamesWithIt) {
  DiscoveryGraph graph;
  graph.participant_discovered(participant_guid(2), {"emotion", "h", 1, ""});
  graph.participant_discovered(participant_guid(3), {"behavior", "h", 2, ""});
  graph.endpoint_discovered(false, true, guid(2, 1), "rt/conbe/emotion", "T", true, false);
  graph.endpoint_discovered(false, false, guid(3, 1), "rt/conbe/emotion", "T", true, false);
  graph.set_nodes(participant_guid(3), {{guid(3, 1), "/behavior"}});
  graph.participant_removed(participant_guid(2));
  const auto all = graph.endpoints();
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].participant, "behavior");
  EXPECT_EQ(all[0].node, "/behavior");
  EXPECT_EQ(graph.participants("", false).size(), 1u);
  graph.participant_removed(participant_guid(3));
  EXPECT_TRUE(graph.endpoints().empty());
  // Its node names went too: a participant that reuses the prefix starts unnamed.
  graph.endpoint_discovered(false, false, guid(3, 1), "rt/conbe/emotion", "T", true, false);
  EXPECT_EQ(graph.endpoints().at(0).node, "");
}

TEST(DiscoveryGraph, ARemovedEndpointGoesAndTheOthersStay) {
  DiscoveryGraph graph;
  graph.endpoint_discovered(false, false, guid(2, 1), "rt/a", "T", false, false);
  graph.endpoint_discovered(false, false, guid(2, 2), "rt/a", "T", true, false);
  EXPECT_EQ(graph.readers_of("rt/a"), 2);
  graph.endpoint_discovered(true, false, guid(2, 1), "rt/a", "T", false, false);
  EXPECT_EQ(graph.readers_of("rt/a"), 1);
  const auto all = graph.endpoints();
  EXPECT_EQ(find(all, guid(2, 1)), nullptr);
  ASSERT_NE(find(all, guid(2, 2)), nullptr);
  EXPECT_TRUE(find(all, guid(2, 2))->reliable);
}

TEST(DiscoveryGraph, LocalEndpointsTakeTheirReliabilityAndDurabilityFromTheQosAndCanBeRemoved) {
  DiscoveryGraph graph;
  const ParticipantRecord self{"camera", "h", 7, ""};
  graph.add_local(guid(1, 1), true, "rt/conbe/image", "Image_", Qos::Sensor, self);
  graph.add_local(guid(1, 2), false, "rt/conbe/mode", "Mode_", Qos::State, self);
  auto all = graph.endpoints();
  ASSERT_EQ(all.size(), 2u);
  EXPECT_FALSE(find(all, guid(1, 1))->reliable);
  EXPECT_FALSE(find(all, guid(1, 1))->transient_local);
  EXPECT_TRUE(find(all, guid(1, 2))->reliable);
  EXPECT_TRUE(find(all, guid(1, 2))->transient_local);
  EXPECT_EQ(find(all, guid(1, 2))->participant, "camera");
  EXPECT_EQ(graph.readers_of("rt/conbe/mode"), 1);
  graph.remove_local(guid(1, 2));
  EXPECT_EQ(graph.readers_of("rt/conbe/mode"), 0);
  EXPECT_EQ(graph.endpoints().size(), 1u);
}

TEST(DiscoveryGraph, ParticipantsLeaveOutSelfAndSayWhetherTheyAuthenticated) {
  using Auth = ParticipantInfo::Authentication;
  DiscoveryGraph graph;
  graph.participant_discovered(participant_guid(1), {"self", "h", 1, ""});
  graph.participant_discovered(participant_guid(2), {"motion", "h", 2, "CN=motion"});
  graph.participant_discovered(participant_guid(3), {"intruder", "h", 3, "CN=x"});
  graph.participant_discovered(participant_guid(4), {"late", "h", 4, "CN=late"});
  graph.participant_authenticated(participant_guid(2), true);
  graph.participant_authenticated(participant_guid(3), false);
  const std::string self = conbe::rt::detail::guid_prefix(participant_guid(1));
  auto by_name = [](std::vector<ParticipantInfo> all, const std::string& name) {
    return *std::find_if(all.begin(), all.end(), [&](const ParticipantInfo& p) { return p.name == name; });
  };
  const auto secured = graph.participants(self, true);
  ASSERT_EQ(secured.size(), 3u);
  EXPECT_EQ(by_name(secured, "motion").authentication, Auth::Authenticated);
  EXPECT_EQ(by_name(secured, "motion").identity, "CN=motion");
  EXPECT_EQ(by_name(secured, "intruder").authentication, Auth::Refused);
  EXPECT_EQ(by_name(secured, "late").authentication, Auth::Pending);
  EXPECT_EQ(by_name(graph.participants(self, false), "late").authentication, Auth::NotChecked);
}

TEST(DiscoveryGraph, AnOriginIsNamedOnlyOnceItsParticipantIsKnown) {
  DiscoveryGraph graph;
  auto o = graph.origin_of(guid(5, 3));
  EXPECT_EQ(o.writer_guid, conbe::rt::detail::to_string(guid(5, 3)));
  EXPECT_EQ(o.participant, "");
  graph.participant_discovered(participant_guid(5), {"motion", "h", 1, ""});
  EXPECT_EQ(graph.origin_of(guid(5, 3)).participant, "motion");
}

TEST(DiscoveryGraph, WaitForNeedsAPublisherAndASubscriberOfEveryTopicAndHonoursStop) {
  DiscoveryGraph graph;
  graph.endpoint_discovered(false, true, guid(2, 1), "rt/a", "T", true, false);
  graph.endpoint_discovered(false, false, guid(3, 1), "rt/a", "T", true, false);
  graph.endpoint_discovered(false, true, guid(2, 2), "rt/b", "T", true, false);
  EXPECT_TRUE(graph.wait_for({"rt/a"}, 0ms, [] { return false; }));
  EXPECT_FALSE(graph.wait_for({"rt/a", "rt/b"}, 0ms, [] { return false; }));  // b has no subscriber
  EXPECT_FALSE(graph.wait_for({"rt/a", "rt/b"}, 60s, [] { return true; }));  // stopped: returns at once
  graph.endpoint_discovered(false, false, guid(3, 2), "rt/b", "T", true, false);
  EXPECT_TRUE(graph.wait_for({"rt/a", "rt/b"}, 60s, [] { return false; }));
}

TEST(DiscoveryGraph, AParticipantDroppedByItsLeaseThatAnnouncesItselfAgainCameBack) {
  using Auth = conbe::rt::ParticipantInfo::Authentication;
  DiscoveryGraph graph;
  EXPECT_FALSE(graph.participant_discovered(participant_guid(2), {"talker", "h", 7, "CN=emotion"}));
  graph.participant_authenticated(participant_guid(2), true);
  EXPECT_FALSE(graph.participant_discovered(participant_guid(2), {"talker", "h", 7, "CN=emotion"}));  // renewed
  const auto gone = graph.participant_removed(participant_guid(2), true);
  ASSERT_TRUE(gone.has_value());
  EXPECT_EQ(gone->name, "talker");
  EXPECT_EQ(gone->pid, 7);
  EXPECT_TRUE(graph.participants("", true).empty());
  // Its next announcement: back, and its old handshake's outcome no longer counts.
  EXPECT_TRUE(graph.participant_discovered(participant_guid(2), {"talker", "h", 7, "CN=emotion"}));
  EXPECT_FALSE(graph.participant_discovered(participant_guid(2), {"talker", "h", 7, "CN=emotion"}));
  auto ps = graph.participants("", true);
  ASSERT_EQ(ps.size(), 1u);
  EXPECT_TRUE(ps[0].came_back);
  EXPECT_EQ(ps[0].authentication, Auth::Pending);
  graph.participant_authenticated(participant_guid(2), true);
  EXPECT_EQ(graph.participants("", true).at(0).authentication, Auth::Authenticated);
  // Dropped and back a second time: back again.
  graph.participant_removed(participant_guid(2), true);
  EXPECT_TRUE(graph.participant_discovered(participant_guid(2), {"talker", "h", 7, "CN=emotion"}));
  EXPECT_TRUE(graph.participants("", true).at(0).came_back);

  // One that said goodbye and one never dropped do not count as back; nor does an unknown one.
  EXPECT_FALSE(graph.participant_discovered(participant_guid(3), {"listener", "h", 8, ""}));
  EXPECT_TRUE(graph.participant_removed(participant_guid(3)).has_value());
  EXPECT_FALSE(graph.participant_discovered(participant_guid(3), {"listener", "h", 8, ""}));
  EXPECT_FALSE(graph.participant_removed(participant_guid(4), true).has_value());
  for (const auto& p : graph.participants("", false)) EXPECT_EQ(p.came_back, p.name == "talker") << p.name;
}

TEST(DiscoveryListener, TheIdentityTokensSubjectReadsAsADistinguishedName) {
  EXPECT_EQ(conbe::rt::detail::subject_name("/CN=motion/O=lab"), "CN=motion, O=lab");
  EXPECT_EQ(conbe::rt::detail::subject_name("CN=motion"), "CN=motion");
  EXPECT_EQ(conbe::rt::detail::subject_name(""), "");
}

TEST(RosDiscoveryInfo, AGidRoundTripsToTheGuid) {
  const GUID_t g = guid(9, 4);
  EXPECT_EQ(conbe::rt::detail::guid_of(conbe::rt::detail::gid(g)), g);
}

TEST(RosDiscoveryInfo, OurSampleNamesOneNodeWhoseEndpointsAnObserverNames) {
  const auto info = conbe::rt::detail::entities_info(participant_guid(2), "cognition", {guid(2, 1), guid(2, 2)}, {guid(2, 3)});
  EXPECT_EQ(conbe::rt::detail::guid_of(info.gid()), participant_guid(2));
  ASSERT_EQ(info.node_entities_info_seq().size(), 1u);
  EXPECT_EQ(info.node_entities_info_seq()[0].reader_gid_seq().size(), 2u);
  const auto nodes = conbe::rt::detail::node_of_endpoints(info);
  ASSERT_EQ(nodes.size(), 3u);
  for (const auto& [endpoint, node] : nodes) EXPECT_EQ(node, "/cognition");
  EXPECT_TRUE(nodes.count(guid(2, 3)));
  DiscoveryGraph graph;
  graph.endpoint_discovered(false, true, guid(2, 3), "rt/conbe/behavior", "T", true, false);
  graph.set_nodes(conbe::rt::detail::guid_of(info.gid()), nodes);
  EXPECT_EQ(graph.endpoints().at(0).node, "/cognition");
}

TEST(RosDiscoveryInfo, ANodeInANamespaceGetsTheFullName) {
  rmw_dds_common::msg::ParticipantEntitiesInfo info;
  rmw_dds_common::msg::NodeEntitiesInfo n;
  n.node_namespace("/robot");
  n.node_name("driver");
  n.writer_gid_seq().push_back(conbe::rt::detail::gid(guid(2, 1)));
  info.node_entities_info_seq().push_back(n);
  EXPECT_EQ(conbe::rt::detail::node_of_endpoints(info).at(guid(2, 1)), "/robot/driver");
}

// The pairing view (pairing_watch.hpp): times are made up.
const auto t0 = std::chrono::steady_clock::time_point{} + 1000s;

TEST(DiscoveryGraphPairing, APeerKeepsItsFirstSightingAndIsPairedOnceAnEndpointOfItWasShown) {
  DiscoveryGraph graph;
  ParticipantRecord rec;
  rec.name = "cognition";
  rec.pid = 7;
  rec.conbe = true;
  rec.restartable = true;
  rec.started_ns = 123;
  graph.participant_discovered(guid(2, 0), rec, t0);
  graph.participant_discovered(guid(2, 0), rec, t0 + 5s);  // its announcement, renewed
  ParticipantRecord other = rec;
  other.name = "replay";
  graph.participant_discovered(guid(3, 0), other, t0 + 1s);
  graph.endpoint_discovered(false, true, guid(3, 1), "rt/conbe/features/hand", "T", true, false);

  const auto peers = graph.pairing_peers(conbe::rt::detail::guid_prefix(guid(9, 0)), false);
  ASSERT_EQ(peers.size(), 2u);
  EXPECT_EQ(peers[0].name, "cognition");
  EXPECT_EQ(peers[0].discovered, t0);
  EXPECT_FALSE(peers[0].paired);
  EXPECT_TRUE(peers[0].restartable);
  EXPECT_EQ(peers[0].started_ns, 123);
  EXPECT_EQ(peers[1].name, "replay");
  EXPECT_TRUE(peers[1].paired);
  // A peer whose endpoints all went (it is shutting down) paired once: no stall.
  graph.endpoint_discovered(true, true, guid(3, 1), "rt/conbe/features/hand", "T", true, false);
  EXPECT_TRUE(graph.pairing_peers("", false)[1].paired);

  // Authenticated (what a stall report then says); refused by the handshake; and gone, then back: a
  // new first sighting, not paired yet.
  EXPECT_FALSE(graph.pairing_peers("", true)[0].authenticated);
  graph.participant_authenticated(guid(2, 0), true);
  EXPECT_TRUE(graph.pairing_peers("", true)[0].authenticated);
  EXPECT_FALSE(graph.pairing_peers("", true)[0].refused);
  graph.participant_authenticated(guid(2, 0), false);
  EXPECT_TRUE(graph.pairing_peers("", true)[0].refused);
  EXPECT_FALSE(graph.pairing_peers("", true)[0].authenticated);
  graph.participant_removed(guid(2, 0));
  graph.participant_removed(guid(3, 0));
  graph.participant_discovered(guid(2, 0), rec, t0 + 9s);
  graph.participant_discovered(guid(3, 0), other, t0 + 9s);
  const auto again = graph.pairing_peers("", true);
  ASSERT_EQ(again.size(), 2u);
  EXPECT_EQ(again[0].discovered, t0 + 9s);
  EXPECT_FALSE(again[0].refused);
  EXPECT_FALSE(again[0].authenticated);
  EXPECT_FALSE(again[1].paired);
  // Itself is never its own peer.
  EXPECT_EQ(graph.pairing_peers(conbe::rt::detail::guid_prefix(guid(3, 0)), true).size(), 1u);
}

// A recorder subscribes to a topic only once it has seen a writer of it: until its reader matched
// each of our writers on a topic it records (conbe.records), it is unrecorded.
TEST(DiscoveryGraphPairing, ARecorderWaitsForItsReaderOfEachOfOurWritersOnATopicItRecords) {
  DiscoveryGraph graph;
  ParticipantRecord self_rec, recorder_rec, monitor_rec;
  self_rec.name = "replay";
  recorder_rec.name = "record";
  recorder_rec.conbe = true;
  recorder_rec.records = conbe::rt::TopicFilter({"features/*", "/diagnostics"});
  monitor_rec.name = "monitor";
  monitor_rec.conbe = true;
  const std::string self = conbe::rt::detail::guid_prefix(guid(9, 0));
  const std::string features = "conbe_msgs::msg::dds_::Features_";
  graph.add_local(guid(9, 1), true, "rt/conbe/features/hand", features, Qos::Pipeline, self_rec);
  graph.add_local(guid(9, 2), true, "rt/conbe/features/head", features, Qos::Pipeline, self_rec);
  graph.add_local(guid(9, 3), true, "rt/conbe/dopamine", "conbe_msgs::msg::dds_::Dopamine_", Qos::Pipeline, self_rec);
  // Neither a ROS topic nor a type the recorder has a schema for: it records neither.
  graph.add_local(guid(9, 4), true, "ros_discovery_info", "rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_", Qos::State, self_rec);
  graph.add_local(guid(9, 5), true, "rt/conbe/features/other", "NoSchema_", Qos::Pipeline, self_rec);
  graph.add_local(guid(9, 6), false, "rt/conbe/features/input", features, Qos::Pipeline, self_rec);
  graph.participant_discovered(guid(4, 0), recorder_rec, t0);
  graph.participant_discovered(guid(5, 0), monitor_rec, t0);

  auto peers = graph.pairing_peers(self, false);
  ASSERT_EQ(peers.size(), 2u);
  EXPECT_EQ(peers[0].unrecorded, "rt/conbe/features/hand");  // no endpoint of it yet: nothing subscribed
  EXPECT_EQ(peers[1].unrecorded, "");                        // not a recorder
  // What conbe-monitor list shows of them.
  const auto shown = graph.participants(self, false);
  ASSERT_EQ(shown.size(), 2u);
  EXPECT_EQ(shown[0].records, "/conbe/features/*, /diagnostics");
  EXPECT_EQ(shown[1].records, "");
  // Its reader of features/hand matched; one of features/head discovered but not matched yet.
  graph.endpoint_discovered(false, false, guid(4, 1), "rt/conbe/features/hand", features, true, false);
  graph.endpoint_matched(guid(9, 1), guid(4, 1), true);
  graph.endpoint_discovered(false, false, guid(4, 2), "rt/conbe/features/head", features, true, false);
  EXPECT_EQ(graph.pairing_peers(self, false)[0].unrecorded, "rt/conbe/features/head");
  // Another participant's reader matched does not count for the recorder's.
  graph.endpoint_matched(guid(9, 2), guid(5, 1), true);
  EXPECT_EQ(graph.pairing_peers(self, false)[0].unrecorded, "rt/conbe/features/head");
  graph.endpoint_matched(guid(9, 2), guid(4, 2), true);
  EXPECT_EQ(graph.pairing_peers(self, false)[0].unrecorded, "");  // dopamine is not one it records
  // A recorder of every topic ("*") also waits for dopamine.
  recorder_rec.records = conbe::rt::TopicFilter::from_announced("*");
  graph.participant_discovered(guid(4, 0), recorder_rec, t0);
  EXPECT_EQ(graph.pairing_peers(self, false)[0].unrecorded, "rt/conbe/dopamine");
  EXPECT_EQ(graph.participants(self, false)[0].records, "*");
  // Its reader of dopamine asks for more than our writer offers (transient local): it will never
  // match, and is no reason to wait.
  graph.endpoint_discovered(false, false, guid(4, 3), "rt/conbe/dopamine", "conbe_msgs::msg::dds_::Dopamine_", true, true);
  EXPECT_EQ(graph.pairing_peers(self, false)[0].unrecorded, "");
}

// A secured participant never pairs with this unsecured one: its identity token says so.
TEST(DiscoveryGraphPairing, AnEndpointPairThatShouldMatchAndHasNotIsUnmatchedUntilItMatches) {
  DiscoveryGraph graph;
  ParticipantRecord self_rec, peer_rec;
  self_rec.name = "stall_detector";
  peer_rec.name = "behavior";
  peer_rec.conbe = true;
  const std::string self = conbe::rt::detail::guid_prefix(guid(9, 0));
  graph.add_local(guid(9, 1), false, "rt/conbe/behavior", "BehaviorState_", Qos::Pipeline, self_rec);
  graph.participant_discovered(guid(3, 0), peer_rec, t0);
  graph.endpoint_discovered(false, true, guid(3, 1), "rt/conbe/behavior", "BehaviorState_", true, true);
  // Not what DDS would match: another type, a best-effort writer for our reliable reader.
  graph.endpoint_discovered(false, true, guid(3, 2), "rt/conbe/behavior", "Other_", true, true);
  graph.add_local(guid(9, 2), false, "rt/conbe/emotion", "EmotionState_", Qos::Pipeline, self_rec);
  graph.endpoint_discovered(false, true, guid(3, 3), "rt/conbe/emotion", "EmotionState_", false, false);

  auto peer = graph.pairing_peers(self, false).at(0);
  EXPECT_TRUE(peer.paired);
  ASSERT_TRUE(peer.unmatched_since.has_value());
  EXPECT_EQ(peer.unmatched, "its writer on rt/conbe/behavior and our reader");

  graph.endpoint_matched(guid(9, 1), guid(3, 1), true);
  peer = graph.pairing_peers(self, false).at(0);
  EXPECT_FALSE(peer.unmatched_since.has_value()) << peer.unmatched;
  // Unmatched again (its writer went from our reader's view, not from discovery): a stall again.
  graph.endpoint_matched(guid(9, 1), guid(3, 1), false);
  EXPECT_TRUE(graph.pairing_peers(self, false).at(0).unmatched_since.has_value());
  // The writer gone from discovery: nothing left to match.
  graph.endpoint_discovered(true, true, guid(3, 1), "rt/conbe/behavior", "BehaviorState_", true, true);
  EXPECT_FALSE(graph.pairing_peers(self, false).at(0).unmatched_since.has_value());
}

TEST(DiscoveryGraphPairing, ASecuredPeerOfAnUnsecuredParticipantIsRefusedNotAStall) {
  DiscoveryGraph graph;
  ParticipantRecord rec;
  rec.name = "motion";
  rec.conbe = true;
  rec.identity = "CN=motion";
  graph.participant_discovered(guid(2, 0), rec, t0);
  EXPECT_TRUE(graph.pairing_peers("", false)[0].refused);
  EXPECT_FALSE(graph.pairing_peers("", true)[0].refused);  // secured too: the handshake decides
}

}  // namespace
