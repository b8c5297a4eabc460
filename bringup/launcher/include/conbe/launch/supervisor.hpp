#pragma once
// Runs the components of a launch file as child processes: each conbe component is started held
// (components/runtime/src/held_start.hpp) and tells its declared topics, the wiring of the whole
// file is checked, and only then are they let go, by the file's start order (`start:`, `after:`);
// output prefixed with each component's name, restarts by policy with backoff, reverse-order shutdown (SIGTERM, then SIGKILL
// after the stop timeout), zombie shared memory cleaned after crashes. Children die with the
// launcher even when it is SIGKILLed (PR_SET_PDEATHSIG: they get SIGTERM and shut down in order).

#include "conbe/launch/launch_file.hpp"
#include "conbe/runtime/interface.hpp"
#include "conbe/runtime/log.hpp"

#include <functional>
#include <string>
#include <vector>

namespace conbe::launch {

/// Checks what the held components told (their declared topics, in file order) before any of them
/// goes on; throws rt::ConfigError to refuse the launch.
using WiringCheck = std::function<void(const LaunchFile&, const std::vector<rt::ComponentInterface>&)>;

class Supervisor {
 public:
  Supervisor(LaunchFile launch, std::string bin_dir, std::string run_dir);
  /// Runs until every component has ended or SIGINT/SIGTERM. Returns 0; 1 when a component failed
  /// for good (could not start, or crashed more often than its policy allows); 2 when a component
  /// could not tell its declared topics or `check` refused them (logged as a configuration error,
  /// and no component went past its parameters).
  int run(const WiringCheck& check);

 private:
  LaunchFile launch_;
  std::string bin_dir_;
  std::string run_dir_;
  rt::Logger log_;
};

/// Finds an executable: an absolute path as is, else next to conbe-launch (bin_dir), else on PATH.
/// Returns "" when there is none.
[[nodiscard]] std::string find_executable(const std::string& name, const std::string& bin_dir);

/// The command line a component is started with: its executable `path`, --params, args, overrides
/// (the supervisor starts it so; read_interfaces asks it for its --interface with the same).
[[nodiscard]] std::vector<std::string> component_command(const ComponentSpec& spec, const std::string& path);

}  // namespace conbe::launch
