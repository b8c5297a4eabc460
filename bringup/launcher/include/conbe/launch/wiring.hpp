#pragma once
// The wiring of a launch file, checked before any component goes past its parameters: every
// component declares its topics (conbe/runtime/interface.hpp), resolved for the parameters the
// launch file gives it (told by each held component, supervisor.hpp; or `conbe-X --interface`).
// A topic a component subscribes that no component of the file publishes is a wiring error naming
// the component, the topic and the file, unless the file lists it under `external_topics:` (what
// comes from outside by design, e.g. a monitor host's view of the robot).
// A component that is no conbe component (a simulator, a script) says `interface: none`.

#include "conbe/launch/launch_file.hpp"
#include "conbe/runtime/interface.hpp"

#include <string>
#include <vector>

namespace conbe::launch {

/// Each component's interface (named as in the launch file), from `--interface` runs: for a check
/// of a file without launching it (conbe-launch reads its held components instead). In the file's
/// order; components with `interface: none` and executables that do not exist (the supervisor
/// reports those) are left out. Throws rt::ConfigError naming the component when its --interface
/// fails (a bad parameter).
[[nodiscard]] std::vector<rt::ComponentInterface> read_interfaces(const LaunchFile& launch, const std::string& bin_dir);

/// Throws rt::ConfigError listing every subscription of `graph` that nothing of it publishes (and
/// that `launch.external_topics` does not cover), naming the component, the topic and the file.
void check_wiring(const LaunchFile& launch, const std::vector<rt::ComponentInterface>& graph);

/// Writes `graph` as JSON to `file` (replay's graph_file: what lockstep waits for).
void write_graph(const std::string& file, const std::vector<rt::ComponentInterface>& graph);

}  // namespace conbe::launch
