// Declared topics in the runtime (conbe/runtime/interface.hpp): a Node refuses a publisher or a
// subscription its interface does not declare, with the topic, type and QoS; a real component's
// --interface prints its topics resolved for the parameters it is given, and --help lists them.
#include "conbe/runtime/declared_topics.hpp"
#include "conbe/runtime/interface_query.hpp"
#include "conbe/runtime/node.hpp"
#include "conbe/process/child.hpp"
#include "conbe/testing/process.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <thread>
#include <map>
#include <memory>

using namespace std::chrono_literals;
using conbe::testing::bin;
using conbe::testing::Process;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

std::unique_ptr<conbe::rt::Node> declared_node(conbe::rt::Interface declared) {
  setenv("ROS_DOMAIN_ID", std::to_string(conbe::testing::unique_domain_id()).c_str(), 1);
  std::string name = "declared";
  std::vector<char*> argv{name.data()};
  conbe::rt::NodeOptions options;
  options.install_signal_handlers = false;
  options.heartbeat = false;
  options.interface = std::move(declared);
  return std::make_unique<conbe::rt::Node>(name, conbe::rt::Parameters{}, 1, argv.data(), options);
}

std::vector<std::string> topics(const conbe::rt::ComponentInterface& i, conbe::rt::Direction d) {
  std::vector<std::string> out;
  for (const auto& t : i.topics)
    if (t.direction == d && !t.runtime) out.push_back(t.dds_topic);
  return out;
}

}  // namespace

TEST(DeclaredTopics, ANodeRefusesWhatItsInterfaceDoesNotDeclare) {
  using conbe::rt::Qos;
  using namespace conbe_msgs::msg;
  auto node = declared_node({conbe::rt::publishes<Motivation>("motivation", Qos::Pipeline, "out"),
                             conbe::rt::subscribes<Dopamine>("dopamine", Qos::Pipeline, "in")});
  EXPECT_NO_THROW((void)node->publisher<Motivation>("motivation", Qos::Pipeline));
  EXPECT_NO_THROW(node->subscribe<Dopamine>("dopamine", Qos::Pipeline, [](const Dopamine&) {}));
  try {
    (void)node->publisher<Motivation>("motivation2", Qos::Pipeline);
    FAIL() << "an undeclared publisher was made";
  } catch (const conbe::rt::InterfaceError& e) {
    EXPECT_THAT(e.what(), HasSubstr("component 'declared' publishes rt/conbe/motivation2 (conbe_msgs::msg::dds_::Motivation_, pipeline)"));
  }
  EXPECT_THROW((void)node->publisher<Dopamine>("motivation", Qos::Pipeline), conbe::rt::InterfaceError);      // another type
  EXPECT_THROW((void)node->publisher<Motivation>("motivation", Qos::State), conbe::rt::InterfaceError);       // another QoS
  EXPECT_THROW(node->subscribe<Motivation>("motivation", Qos::Pipeline, [](const Motivation&) {}), conbe::rt::InterfaceError);
  EXPECT_THROW(node->subscribe_raw("rt/conbe/other", "conbe_msgs::msg::dds_::Dopamine_", Qos::Pipeline,
                                   [](const conbe::rt::RawMessage&) {}),
               conbe::rt::InterfaceError);
}

TEST(DeclaredTopics, AComponentPrintsItsTopicsForItsParameters) {
  const auto dopamine = conbe::rt::query_interface({bin("conbe-dopamine"), "output_topic:=elsewhere/dopamine"});
  EXPECT_EQ(dopamine.component, "dopamine");
  EXPECT_EQ(topics(dopamine, conbe::rt::Direction::Publish), std::vector<std::string>{"rt/conbe/elsewhere/dopamine"});
  EXPECT_EQ(topics(dopamine, conbe::rt::Direction::Subscribe), std::vector<std::string>{"rt/conbe/features/hand"});
  const auto head = conbe::rt::query_interface({bin("conbe-camera"), "camera:=head"});
  EXPECT_EQ(topics(head, conbe::rt::Direction::Publish), (std::vector<std::string>{"rt/conbe/features/head", "rt/conbe/image/head"}));
  // replay's cameras are the dataset's unless it lists them.
  const auto replay = conbe::rt::query_interface({bin("conbe-replay"), "cameras:=[hand]", "terminal_topics:=[motion/applied]"});
  EXPECT_EQ(topics(replay, conbe::rt::Direction::Subscribe), std::vector<std::string>{"rt/conbe/motion/applied"});
}

TEST(DeclaredTopics, HelpListsThemAndABadParameterFailsTheDump) {
  Process help({bin("conbe-dopamine"), "--help"});
  ASSERT_EQ(help.wait(20s), 0) << help.output();
  EXPECT_THAT(help.output(), HasSubstr("Topics (declared"));
  EXPECT_THAT(help.output(), HasSubstr("publishes  {output_topic}"));
  EXPECT_THAT(help.output(), HasSubstr("--interface"));
  try {
    (void)conbe::rt::query_interface({bin("conbe-dopamine"), "no_such:=1"});
    FAIL() << "a bad parameter gave an interface";
  } catch (const conbe::rt::InterfaceError& e) {
    EXPECT_THAT(e.what(), HasSubstr("conbe-dopamine --interface failed (exited with code 2)"));
    EXPECT_THAT(e.what(), HasSubstr("no_such"));
  }
  // A subcommand after --interface is the component's own (conbe-monitor robot).
  const auto monitor = conbe::rt::query_interface({bin("conbe-monitor"), "robot"});
  EXPECT_THAT(topics(monitor, conbe::rt::Direction::Subscribe), ::testing::Contains("rt/conbe/emotion"));
}

TEST(DeclaredTopics, SeveralExecutablesAreAskedAtOnceAndAnsweredInOrder) {
  const auto answers = conbe::rt::query_interfaces({{bin("conbe-motivation")},
                                                    {bin("conbe-dopamine"), "no_such:=1"},
                                                    {"/nonexistent/conbe-nothing"},
                                                    {bin("conbe-camera"), "camera:=head"},
                                                    {"/bin/echo"}});  // no conbe component: prints "--interface", exits 0
  ASSERT_EQ(answers.size(), 5u);
  ASSERT_TRUE(answers[0].interface) << answers[0].error;
  EXPECT_EQ(answers[0].interface->component, "motivation");
  EXPECT_FALSE(answers[1].interface);
  EXPECT_THAT(answers[1].error, HasSubstr("conbe-dopamine --interface failed (exited with code 2)"));
  EXPECT_THAT(answers[1].error, Not(HasSubstr("is it a conbe component?")));  // it is: it refused its parameters
  EXPECT_FALSE(answers[2].interface);
  EXPECT_THAT(answers[2].error, HasSubstr("/nonexistent/conbe-nothing"));
  ASSERT_TRUE(answers[3].interface) << answers[3].error;
  EXPECT_EQ(topics(*answers[3].interface, conbe::rt::Direction::Publish),
            (std::vector<std::string>{"rt/conbe/features/head", "rt/conbe/image/head"}));
  EXPECT_FALSE(answers[4].interface);
  EXPECT_THAT(answers[4].error, HasSubstr("/bin/echo --interface"));
  EXPECT_THAT(answers[4].error, HasSubstr("is it a conbe component?"));
}

// The runtime's own topics, as an interface lists them (conbe_interface knows no message types),
// name the types the runtime really writes them with.
TEST(DeclaredTopics, TheRuntimesOwnTopicsNameTheTypesItWrites) {
  const auto monitor = conbe::rt::query_interface({bin("conbe-monitor"), "robot"});  // an observer, no heartbeat
  const auto motion = conbe::rt::query_interface({bin("conbe-motion"), "--params", std::string(CONBE_SOURCE_DIR) + "/bringup/config/motion.yaml"});
  std::map<std::string, std::string> types;
  for (const auto* iface : {&monitor, &motion})
    for (const auto& t : iface->topics)
      if (t.runtime) types[t.dds_topic] = t.type_name;
  EXPECT_EQ(types.at("rt/diagnostics"), conbe::rt::type_info<diagnostic_msgs::msg::DiagnosticArray>().name);
  EXPECT_EQ(types.at("rt/conbe/parameters"), conbe::rt::type_info<conbe_msgs::msg::NodeParameters>().name);
  EXPECT_EQ(types.at("ros_discovery_info"), conbe::rt::type_info<rmw_dds_common::msg::ParticipantEntitiesInfo>().name);
}

namespace {

/// conbe-dopamine started as conbe-launch starts it (held_start.hpp): with a socket to us.
struct HeldDopamine {
  int ours = -1;
  std::optional<conbe::process::Child> child;
  explicit HeldDopamine(const std::string& domain) {
    int sockets[2];
    EXPECT_EQ(::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets), 0);
    ours = sockets[0];
    conbe::process::SpawnOptions options;
    options.argv = {bin("conbe-dopamine")};
    options.env = {{"CONBE_HELD_START_FD", std::to_string(sockets[1])}, {"ROS_DOMAIN_ID", domain}, {"ROS_LOCALHOST_ONLY", "1"}};
    options.inherited_fds = {sockets[1]};
    options.output = conbe::process::Output::Pipe;
    options.stop_grace = std::chrono::milliseconds(5000);
    child.emplace(std::move(options));
    ::close(sockets[1]);
  }
  ~HeldDopamine() {
    if (ours >= 0) ::close(ours);
  }
  /// What it tells before it waits: everything up to its end of the socket.
  std::string told() const {
    std::string text;
    char buffer[4096];
    for (ssize_t n; (n = ::read(ours, buffer, sizeof(buffer))) > 0;) text.append(buffer, static_cast<std::size_t>(n));
    return text;
  }
};

bool has_participant(const conbe::rt::Node& node, long pid) {
  const auto all = node.participants();
  return std::any_of(all.begin(), all.end(), [pid](const conbe::rt::ParticipantInfo& p) { return p.pid == pid; });
}

}  // namespace

// conbe-launch runs each component once: held, it tells its declared topics and has no DDS
// participant until its go; the go's pids become its CONBE_LAUNCH_PEERS. A launcher that closes
// the socket instead (a wiring error elsewhere) ends it at once, with code 0.
TEST(HeldStart, AHeldComponentTellsItsTopicsAndHasNoParticipantUntilItsGo) {
  auto observer = declared_node({});
  const std::string domain = std::getenv("ROS_DOMAIN_ID");
  HeldDopamine held(domain);
  const auto interfaces = conbe::rt::interfaces_from_json(held.told(), "conbe-dopamine's declared topics");
  ASSERT_EQ(interfaces.size(), 1u);
  EXPECT_THAT(topics(interfaces.front(), conbe::rt::Direction::Publish), ::testing::Contains("rt/conbe/dopamine"));
  EXPECT_THAT(topics(interfaces.front(), conbe::rt::Direction::Subscribe), ::testing::Contains("rt/conbe/features/hand"));
  const long pid = held.child->pid();
  // Held: no participant, however long we look (a participant is discovered here within 0.1-0.5 s).
  EXPECT_FALSE(conbe::testing::wait_until([&] { return has_participant(*observer, pid); }, 3s));
  const std::string go = "start 4242\n";
  ASSERT_EQ(::write(held.ours, go.data(), go.size()), static_cast<ssize_t>(go.size()));
  EXPECT_TRUE(conbe::testing::wait_until([&] { return has_participant(*observer, pid); }, 20s));
  held.child->signal(SIGTERM);
  const auto status = held.child->wait(20s);
  ASSERT_TRUE(status);
  EXPECT_EQ(status->exit_code(), 0);

  HeldDopamine refused(domain);
  (void)refused.told();
  ::close(refused.ours);
  refused.ours = -1;
  const auto refused_status = refused.child->wait(20s);
  ASSERT_TRUE(refused_status);
  EXPECT_EQ(refused_status->exit_code(), 0);
  std::string output;
  while (refused.child->read_output(output)) std::this_thread::sleep_for(10ms);
  EXPECT_THAT(output, Not(HasSubstr("[dopamine]"))) << output;  // it logged nothing: it never ran
}

// The launcher's list of peers is read, never guessed: a malformed one is a clear error.
TEST(HeldStart, AMalformedListOfLaunchPeersIsAConfigurationError) {
  Process dopamine({bin("conbe-dopamine")}, {{"CONBE_LAUNCH_PEERS", "12,x"}});
  EXPECT_EQ(dopamine.wait(20s), 2) << dopamine.output();
  EXPECT_THAT(dopamine.output(), HasSubstr("$CONBE_LAUNCH_PEERS: expected pids separated by commas, got '12,x'"));
}
