#pragma once
// conbe-launch's held start: the launcher runs each conbe component once, not once for
// `--interface` and once more to run it (the second load of its shared libraries was a third of
// the robot's start-up). A component started with $CONBE_HELD_START_FD, a socket to the launcher,
// writes there its declared topics resolved for its parameters (the JSON of --interface), then
// waits, before any DDS entity exists and before its setup touches anything, until the launcher has
// checked the whole file's wiring and sends "start PIDS\n": the pids of the conbe components
// running already, for $CONBE_LAUNCH_PEERS (node_impl.cpp). A socket closed without it (a wiring
// error elsewhere, the launcher stopped) ends the component at once, with code 0.

#include "conbe/runtime/interface.hpp"

#include <optional>

namespace conbe::rt::detail {

inline constexpr const char* kHeldStartFdVariable = "CONBE_HELD_START_FD";

/// Nothing without $CONBE_HELD_START_FD. Throws ExitRequested(0) when the launcher closes the socket
/// without a start, ConfigError when the variable names no descriptor.
void hold_until_launched(const std::optional<ComponentInterface>& declared);

}  // namespace conbe::rt::detail
