// DDS Security as real processes on a test domain (docs/security.md): a keystore of conbe-keystore
// with enclaves from the robot's own policy (derived from the declared topics). The test talker runs
// as the `emotion` enclave (it publishes rt/conbe/emotion), the test listener as `behavior` (it
// subscribes to it). Asserted: a participant without certificates neither sees nor is heard; the
// monitor's permissions do not let it publish; Enforce without an enclave refuses to start (exit 2,
// naming what is missing); an enclave of another CA, an expired certificate and a tampered
// permissions file are refused; a participant not granted a topic receives nothing of it, even when
// it forged permissions its own plugin accepts (the writer's side refuses it); conbe-monitor list tells who
// authenticated.
#include "conbe/testing/process.hpp"
#include "secured.hpp"
#include "conbe/testing/temp_dir.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <thread>
#include <vector>

using namespace std::chrono_literals;
using conbe::testing::bin;
using conbe::testing::secured;
using conbe::testing::Process;
using conbe::testing::TempDir;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

// The intruders' steps start here, so a listener's log tells whose samples it heard.
constexpr long kIntruderFirstStep = 1'000'000;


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

void openssl(const std::vector<std::string>& args) {
  std::vector<std::string> argv{"/usr/bin/openssl"};
  argv.insert(argv.end(), args.begin(), args.end());
  Process p(argv);
  ASSERT_EQ(p.wait(60s), 0) << p.output();
}
std::string read(const std::string& file) {
  std::stringstream text;
  text << std::ifstream(file).rdbuf();
  return text.str();
}

class Security : public ::testing::Test {
 protected:
  // One robot keystore and one of another CA for the whole suite: making them costs a few seconds.
  static void SetUpTestSuite() {
    dir_ = std::make_unique<TempDir>();
    conbe::testing::make_keystore(robot(), {"emotion", "behavior", "monitor", "camera"});
    conbe::testing::make_keystore(foreign(), {"emotion"});
  }
  static void TearDownTestSuite() { dir_.reset(); }

  static std::string robot() { return dir_->file("robot"); }
  static std::string foreign() { return dir_->file("foreign"); }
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
  // The secured monitor's participants: the talker authenticated with its enclave's certificate.
  const auto pid_only = [](const Process& p) { return "pid " + std::to_string(p.pid()) + "  "; };
  EXPECT_THAT(secured_monitor.output(), HasSubstr(pid_only(secured_talker) + "authenticated as CN=emotion\n"));
  EXPECT_THAT(secured_monitor.output(), HasSubstr(pid_only(secured_listener) + "authenticated as CN=behavior\n"));
  // The plain one checks nobody; the intruder has no certificate.
  EXPECT_THAT(intruder_monitor.output(),
              HasSubstr(pid_only(intruder_talker) + "unchecked: this monitor runs without security (no certificate)"));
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
  std::string doc = read(p7s);
  const auto at = doc.find("<topic>rt/conbe/emotion</topic>");
  ASSERT_NE(at, std::string::npos) << doc;
  doc.replace(at, std::string("<topic>rt/conbe/emotion</topic>").size(), "<topic>rt/conbe/joint_targets/*</topic>");
  std::ofstream(p7s) << doc;

  Process p = talker("emotion", 0, secured(tampered));
  EXPECT_EQ(p.wait(20s), 2) << p.output();
  EXPECT_THAT(p.output(), HasSubstr("security: the participant of enclave 'emotion' was refused"));
}

TEST_F(Security, AnExpiredCertificateIsRefusedSayingWhen) {
  // The emotion enclave again, its certificate re-issued by the robot's own identity CA for 2020
  // only (openssl ca takes back-dated -startdate/-enddate; x509 -days cannot).
  const std::string expired = dir_->file("expired");
  std::filesystem::create_directories(expired + "/enclaves");
  std::filesystem::copy(robot() + "/enclaves/emotion", expired + "/enclaves/emotion");
  const std::string ca_dir = dir_->file("expired_ca");
  std::filesystem::create_directories(ca_dir);
  std::ofstream(ca_dir + "/index.txt").close();
  std::ofstream(ca_dir + "/serial") << "01\n";
  std::ofstream(ca_dir + "/ca.cnf") << "[ca]\ndefault_ca = conbe\n[conbe]\ndatabase = " << ca_dir << "/index.txt\nnew_certs_dir = "
                                     << ca_dir << "\nserial = " << ca_dir
                                     << "/serial\ndefault_md = sha256\npolicy = any\n[any]\ncommonName = supplied\n";
  const std::string cert = expired + "/enclaves/emotion/cert.pem";
  openssl({"req", "-new", "-key", expired + "/enclaves/emotion/key.pem", "-subj", "/CN=emotion", "-out", ca_dir + "/emotion.csr"});
  openssl({"ca", "-batch", "-config", ca_dir + "/ca.cnf", "-cert", robot() + "/public/identity_ca.cert.pem", "-keyfile",
           robot() + "/private/identity_ca.key.pem", "-in", ca_dir + "/emotion.csr", "-out", cert, "-notext", "-startdate",
           "20200101000000Z", "-enddate", "20210101000000Z"});

  for (const char* strategy : {"Enforce", "Permissive"}) {  // unusable files are no reason to run unsecured
    Process p = talker("emotion", 0, secured(expired, strategy));
    EXPECT_EQ(p.wait(20s), 2) << p.output();
    EXPECT_THAT(p.output(), HasSubstr("security: enclave 'emotion': the certificate " + cert +
                                      " expired on Jan  1 00:00:00 2021 GMT (make a new one with 'conbe-keystore enclave " +
                                      expired + " emotion')"));
    EXPECT_THAT(p.output(), Not(HasSubstr("running WITHOUT security")));
  }
}

TEST_F(Security, AParticipantNotGrantedATopicReceivesNothingOfItEvenWithForgedPermissions) {
  Process talking = talker("emotion", 0, secured(robot()));
  // camera's permissions grant it no topic to read: its own access control refuses the reader.
  Process refused({bin("conbe-test-listener"), "--enclave", "camera"}, secured(robot()));
  EXPECT_EQ(refused.wait(30s), 2) << refused.output();
  EXPECT_THAT(refused.output(), HasSubstr("cannot create a reader on rt/conbe/emotion: refused for enclave 'camera'"));

  // A participant that gets past its own check: camera's certificate (it authenticates), with
  // permissions it signed itself granting every topic, and a permissions CA of its own that its
  // enclave trusts (so its plugin signs off the reader). The writer's side verifies the reader's
  // permissions with the robot's permissions CA: refused, it receives nothing. The control, the
  // robot's behavior enclave at the same time, hears the talker.
  const std::string forged = dir_->file("forged");
  const std::string enclave = forged + "/enclaves/camera";
  std::filesystem::create_directories(enclave);
  for (const char* f : {"cert.pem", "key.pem", "identity_ca.cert.pem"})
    std::filesystem::copy_file(robot() + "/enclaves/camera/" + f, enclave + "/" + f);
  openssl({"genpkey", "-algorithm", "EC", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-out", forged + "/ca.key.pem"});
  openssl({"req", "-x509", "-new", "-key", forged + "/ca.key.pem", "-subj", "/CN=conbe permissions CA", "-days", "30", "-out",
           enclave + "/permissions_ca.cert.pem"});
  std::string permissions = read(robot() + "/enclaves/camera/permissions.xml");
  // camera subscribes nothing (its declared topics): its grant has no subscribe rule; the forgery adds one for every topic.
  ASSERT_EQ(permissions.find("<subscribe>"), std::string::npos) << permissions;
  const std::string publish_end = "</publish>";
  ASSERT_NE(permissions.find(publish_end), std::string::npos) << permissions;
  permissions.insert(permissions.find(publish_end) + publish_end.size(), "<subscribe><topics><topic>*</topic></topics></subscribe>");
  std::ofstream(enclave + "/permissions.xml") << permissions;
  const auto sign = [&](const std::string& in, const std::string& out) {
    openssl({"smime", "-sign", "-text", "-in", in, "-out", out, "-signer", enclave + "/permissions_ca.cert.pem", "-inkey",
             forged + "/ca.key.pem"});
  };
  sign(enclave + "/permissions.xml", enclave + "/permissions.p7s");
  sign(robot() + "/enclaves/governance.xml", enclave + "/governance.p7s");

  Process unchecked({bin("conbe-test-listener"), "--enclave", "camera"}, secured(forged));
  Process control = listener(secured(robot()));
  ASSERT_TRUE(unchecked.wait_for_output("secured: enclave 'camera'", 20s)) << unchecked.output();
  ASSERT_TRUE(conbe::testing::wait_until([&] { return heard_at_least(control, 20); }, 30s))
      << "the control never heard the talker:\n" << control.output() << talking.output();
  EXPECT_TRUE(unchecked.running()) << unchecked.output();  // its reader exists: nothing refused it locally
  EXPECT_TRUE(heard_steps(unchecked.output()).empty()) << unchecked.output();
  EXPECT_THAT(talking.output(), HasSubstr("Error validating remote permissions"));
}

}  // namespace

// A secured peer silent longer than the plain lease (4 s; the talker is stopped for 6 s) stays
// authenticated: with DDS Security the lease is 20 s. With 4 s, a monitor that dropped the talker
// while the talker kept the monitor listed it "NOT authenticated" for good in 3 of 4 runs: Fast DDS
// 2.9.1 ignores a new handshake while the peer holds the old session (docs/security.md).
TEST_F(Security, APeerSilentLongerThanThePlainLeaseStaysAuthenticated) {
  Process secured_talker = talker("emotion", 0, secured(robot()));
  ASSERT_TRUE(secured_talker.wait_for_output("secured: enclave 'emotion'", 30s)) << secured_talker.output();
  Process list({bin("conbe-monitor"), "list", "--wait", "12"}, secured(robot()));
  std::this_thread::sleep_for(4s);  // the monitor has had time to authenticate it
  secured_talker.signal(SIGSTOP);
  std::this_thread::sleep_for(6s);
  secured_talker.signal(SIGCONT);
  ASSERT_EQ(list.wait(60s), 0) << list.output();
  EXPECT_THAT(list.output(), HasSubstr("pid " + std::to_string(secured_talker.pid()) + "  authenticated as CN=emotion\n"));
  EXPECT_THAT(list.output(), Not(HasSubstr("lost talker")));
  EXPECT_EQ(secured_talker.stop(), 0) << secured_talker.output();
}
