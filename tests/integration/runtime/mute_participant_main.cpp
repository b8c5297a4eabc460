// A participant that announces itself as a conbe component (conbe.pid) and then never has an
// endpoint: to its peers it looks like the one half of a pair that Fast DDS left unpaired (the
// stalled handshake or endpoint discovery of issue 13), which no real fault can be made to do on
// demand. Not restartable (conbe.restartable 0). Runs until SIGINT/SIGTERM. For the pairing tests
// (pairing_test.cpp) only; it uses the runtime's internal DdsEntities so that its transports,
// domain and discovery are a component's.
//   --reports-no-pairs: named "aloof", it does have an endpoint, a heartbeat on /diagnostics, which
//   says every 250 ms that it has paired with nobody (paired_pids empty): to a component that gates
//   on every pair (pairing_gate.hpp) it is a pair that has not paired, which replay does not see itself.
#include "dds_entities.hpp"
#include "pairing_gate.hpp"
#include "conbe/runtime/type_support.hpp"

#include "conbe/runtime/command_line.hpp"
#include "conbe/runtime/dds_config.hpp"
#include "conbe/runtime/parameters.hpp"
#include "conbe/runtime/time.hpp"

#include <CLI/CLI.hpp>

#include <signal.h>
#include <unistd.h>

#include <DiagnosticArray.h>

#include <cstdio>
#include <ctime>
#include <optional>

int main(int argc, char** argv) {
  // No parameters; --help, --version and usage errors as every conbe executable has them.
  conbe::rt::Parameters none;
  conbe::rt::CommandLine cli("conbe-test-mute-participant",
                             "A participant that claims to be a conbe component and never has an endpoint (pairing tests)");
  cli.parameters(none);
  bool reports_no_pairs = false;
  cli.app().add_flag("--reports-no-pairs", reports_no_pairs, "a heartbeat that says it has paired with nobody");
  if (const auto exit_code = cli.parse(argc, argv)) return *exit_code;

  sigset_t stop;
  sigemptyset(&stop);
  sigaddset(&stop, SIGINT);
  sigaddset(&stop, SIGTERM);
  sigprocmask(SIG_BLOCK, &stop, nullptr);  // before any DDS thread, which inherits the mask

  conbe::rt::detail::ParticipantRecord self;
  self.name = reports_no_pairs ? "aloof" : "mute";
  char host[256] = {};
  gethostname(host, sizeof(host) - 1);
  self.host = host;  // the components' own host: the same host as they are
  self.pid = static_cast<long>(getpid());
  self.started_ns = conbe::rt::wall_clock_ns();
  eprosima::fastdds::dds::DomainParticipantListener no_listener;
  conbe::rt::detail::DdsEntities entities(self.name, conbe::rt::DdsConfig::load(""), false,
                                          conbe::rt::detail::ReceiveBuffers::Default, self, std::nullopt,
                                          &no_listener);
  eprosima::fastdds::dds::DataWriter* heartbeat = nullptr;
  diagnostic_msgs::msg::DiagnosticArray array;
  if (reports_no_pairs) {
    heartbeat = entities.create_writer("rt/diagnostics", conbe::rt::Qos::Diagnostics,
                                       conbe::rt::type_info<diagnostic_msgs::msg::DiagnosticArray>());
    diagnostic_msgs::msg::DiagnosticStatus status;
    status.name("aloof");
    status.hardware_id(self.host);
    diagnostic_msgs::msg::KeyValue pid, paired;
    pid.key("pid");
    pid.value(std::to_string(self.pid));
    paired.key(conbe::rt::detail::kPairedPidsKey);
    paired.value("");
    status.values({pid, paired});
    array.status({status});
  }
  std::printf("%s participant up (pid %d)\n", self.name.c_str(), static_cast<int>(getpid()));
  std::fflush(stdout);
  const timespec period{0, 250'000'000};
  while (true) {
    if (heartbeat) heartbeat->write(&array);
    if (sigtimedwait(&stop, nullptr, &period) > 0) return 0;
  }
}
