// DDS Security as real processes on a test domain (docs/security.md): a keystore of conbe-keystore
// with enclaves from the robot's own policy (bringup/security/policy.yaml). The test talker runs
// as the `emotion` enclave (it publishes rt/conbe/emotion), the test listener as `behavior` (it
// subscribes to it). Asserted: a participant without certificates neither sees nor is heard; the
// monitor's permissions do not let it publish; Enforce without an enclave refuses to start (exit 2,
// naming what is missing); an enclave of another CA and a tampered permissions file are refused.
#include "conbe/testing/process.hpp"
#include "conbe/testing/temp_dir.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <vector>

using namespace std::chrono_literals;
using conbe::testing::bin;
using conbe::testing::Process;
using conbe::testing::TempDir;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

// The intruders' steps start here, so a listener's log tells whose samples it heard.
constexpr long kIntruderFirstStep = 1'000'000;

void keystore(const std::vector<std::string>& args) {
  std::vector<std::string> argv{bin("conbe-keystore")};
  argv.insert(argv.end(), args.begin(), args.end());
  Process p(argv);
  ASSERT_EQ(p.wait(60s), 0) << p.output();
}

/// Every step a listener logged ("heard step N").
std::vector<long> heard_steps(const std::string& output) {
  static const std::regex heard(R"(heard step (\d+))");
  std::vector<long> steps;
  for (auto it = std::sregex_iterator(output.begin(), output.end(), heard); it != std::sregex_iterator(); ++it)
    steps.push_back(std::stol((*it)[1].str()));
  return steps;
}

bool heard_at_least(Process& listener, long step) {
  for (const long s : heard_steps(listener.output()))
    if (s >= step) return true;
  return false;
}

class Security : public ::testing::Test {
 protected:
  // One robot keystore and one of another CA for the whole suite: making them costs a few seconds.
  static void SetUpTestSuite() {
    dir_ = std::make_unique<TempDir>();
    keystore({"create", robot()});
    for (const char* enclave : {"emotion", "behavior", "monitor"}) keystore({"enclave", robot(), enclave});
    keystore({"create", foreign()});
    keystore({"enclave", foreign(), "emotion"});
  }
  static void TearDownTestSuite() { dir_.reset(); }

  static std::string robot() { return dir_->file("robot"); }
  static std::string foreign() { return dir_->file("foreign"); }
  static std::map<std::string, std::string> secured(const std::string& keystore, const std::string& strategy = "Enforce") {
    return {{"ROS_SECURITY_ENABLE", "true"}, {"ROS_SECURITY_STRATEGY", strategy}, {"ROS_SECURITY_KEYSTORE", keystore}};
  }
  static Process talker(const std::string& enclave, long first_step, const std::map<std::string, std::string>& env) {
    return Process({bin("conbe-test-talker"), "--enclave", enclave, "first_step:=" + std::to_string(first_step)}, env);
  }
  static Process listener(const std::map<std::string, std::string>& env) {
    return Process({bin("conbe-test-listener"), "--enclave", "behavior"}, env);
  }

  static inline std::unique_ptr<TempDir> dir_;
};

TEST_F(Security, KeystoreHasSros2sLayout) {
  for (const char* f : {"cert.pem", "key.pem", "identity_ca.cert.pem", "permissions_ca.cert.pem", "governance.p7s",
                        "permissions.p7s"})
    EXPECT_TRUE(std::filesystem::exists(robot() + "/enclaves/emotion/" + f)) << f;
  std::ifstream in(robot() + "/enclaves/monitor/permissions.xml");
  std::stringstream xml;
  xml << in.rdbuf();
  // The monitor reads everything and publishes only what the runtime itself publishes.
  EXPECT_THAT(xml.str(), HasSubstr("<subscribe><topics><topic>*</topic>"));
  EXPECT_THAT(xml.str(), Not(HasSubstr("<topic>rt/conbe/joint_targets")));
  EXPECT_THAT(xml.str(), HasSubstr("<subject_name>CN=monitor</subject_name>"));
}

TEST_F(Security, AnIntruderWithoutCertificatesNeitherSeesNorIsHeard) {
  Process secured_listener = listener(secured(robot()));
  Process secured_talker = talker("emotion", 0, secured(robot()));
  ASSERT_TRUE(conbe::testing::wait_until([&] { return heard_at_least(secured_listener, 3); }, 30s))
      << "the secured pair never talked:\n" << secured_listener.output() << secured_talker.output();

  Process intruder_talker = talker("emotion", kIntruderFirstStep, {});
  Process intruder_listener = listener({});
  // The intruders talk to each other (plain DDS works on this domain) while the secured pair goes on.
  ASSERT_TRUE(conbe::testing::wait_until([&] { return heard_at_least(intruder_listener, kIntruderFirstStep + 10); }, 30s))
      << intruder_listener.output();
  Process intruder_monitor({bin("conbe-monitor"), "list", "--wait", "3"});
  Process secured_monitor({bin("conbe-monitor"), "list", "--wait", "3"}, secured(robot()));
  ASSERT_EQ(intruder_monitor.wait(30s), 0) << intruder_monitor.output();
  ASSERT_EQ(secured_monitor.wait(30s), 0) << secured_monitor.output();
  const long secured_heard_before = static_cast<long>(heard_steps(secured_listener.output()).size());
  ASSERT_TRUE(conbe::testing::wait_until(
      [&] { return static_cast<long>(heard_steps(secured_listener.output()).size()) > secured_heard_before + 5; }, 30s));

  for (const long step : heard_steps(secured_listener.output())) EXPECT_LT(step, kIntruderFirstStep) << "heard the intruder";
  for (const long step : heard_steps(intruder_listener.output())) EXPECT_GE(step, kIntruderFirstStep) << "read a secured sample";
  const auto pid = [](const Process& p) { return "pid " + std::to_string(p.pid()) + "\n"; };
  // Discovery is encrypted and unauthenticated participants are refused: each side sees only its own.
  EXPECT_THAT(intruder_monitor.output(), HasSubstr(pid(intruder_talker)));
  EXPECT_THAT(intruder_monitor.output(), Not(HasSubstr(pid(secured_talker))));
  EXPECT_THAT(intruder_monitor.output(), Not(HasSubstr(pid(secured_listener))));
  EXPECT_THAT(secured_monitor.output(), HasSubstr(pid(secured_talker)));
  EXPECT_THAT(secured_monitor.output(), Not(HasSubstr(pid(intruder_talker))));
}

TEST_F(Security, TheMonitorsPermissionsDoNotLetItPublish) {
  Process secured_listener = listener(secured(robot()));
  Process refused = talker("monitor", kIntruderFirstStep, secured(robot()));
  EXPECT_EQ(refused.wait(30s), 2) << refused.output();
  EXPECT_THAT(refused.output(), HasSubstr("cannot create a writer on rt/conbe/emotion: refused for enclave 'monitor'"));
  // The listener was listening: the emotion enclave's samples reach it, the monitor's never did.
  Process allowed = talker("emotion", 0, secured(robot()));
  ASSERT_TRUE(conbe::testing::wait_until([&] { return heard_at_least(secured_listener, 3); }, 30s))
      << secured_listener.output();
  for (const long step : heard_steps(secured_listener.output())) EXPECT_LT(step, kIntruderFirstStep);
}

TEST_F(Security, EnforceWithoutAnEnclaveRefusesToStart) {
  Process no_enclave = talker("nobody", 0, secured(robot()));
  EXPECT_EQ(no_enclave.wait(20s), 2) << no_enclave.output();
  EXPECT_THAT(no_enclave.output(), HasSubstr("enclave 'nobody': " + robot() + "/enclaves/nobody does not exist"));

  Process no_keystore = talker("emotion", 0, {{"ROS_SECURITY_ENABLE", "true"}, {"ROS_SECURITY_STRATEGY", "Enforce"}});
  EXPECT_EQ(no_keystore.wait(20s), 2) << no_keystore.output();
  EXPECT_THAT(no_keystore.output(), HasSubstr("$ROS_SECURITY_KEYSTORE is not set"));

  // Permissive (ROS 2's default) says so and runs unsecured: a plain listener hears it.
  Process permissive = talker("nobody", 0, secured(robot(), "Permissive"));
  Process plain_listener = listener({});
  EXPECT_TRUE(permissive.wait_for_output("running WITHOUT security", 20s)) << permissive.output();
  EXPECT_TRUE(conbe::testing::wait_until([&] { return heard_at_least(plain_listener, 1); }, 30s))
      << plain_listener.output();
  EXPECT_EQ(permissive.stop(), 0) << permissive.output();
}

TEST_F(Security, AnEnclaveOfAnotherCaIsNotHeard) {
  Process secured_listener = listener(secured(robot()));
  Process foreign_talker = talker("emotion", kIntruderFirstStep, secured(foreign()));
  ASSERT_TRUE(foreign_talker.wait_for_output("secured: enclave 'emotion'", 20s)) << foreign_talker.output();
  Process robot_talker = talker("emotion", 0, secured(robot()));
  // Both talkers publish while the listener hears the robot's for a while.
  ASSERT_TRUE(conbe::testing::wait_until([&] { return heard_at_least(secured_listener, 15); }, 30s))
      << secured_listener.output();
  EXPECT_TRUE(foreign_talker.running()) << foreign_talker.output();
  for (const long step : heard_steps(secured_listener.output())) EXPECT_LT(step, kIntruderFirstStep) << "heard the foreign CA's";
}

TEST_F(Security, ATamperedPermissionsDocumentIsRefused) {
  // A copy of the emotion enclave whose signed permissions now also grant joint_targets.
  const std::string tampered = dir_->file("tampered");
  std::filesystem::create_directories(tampered + "/enclaves");
  std::filesystem::copy(robot() + "/enclaves/emotion", tampered + "/enclaves/emotion");
  const std::string p7s = tampered + "/enclaves/emotion/permissions.p7s";
  std::stringstream text;
  text << std::ifstream(p7s).rdbuf();
  std::string doc = text.str();
  const auto at = doc.find("<topic>rt/conbe/emotion</topic>");
  ASSERT_NE(at, std::string::npos) << doc;
  doc.replace(at, std::string("<topic>rt/conbe/emotion</topic>").size(), "<topic>rt/conbe/joint_targets/*</topic>");
  std::ofstream(p7s) << doc;

  Process p = talker("emotion", 0, secured(tampered));
  EXPECT_EQ(p.wait(20s), 2) << p.output();
  EXPECT_THAT(p.output(), HasSubstr("security: the participant of enclave 'emotion' was refused"));
}

}  // namespace
