#pragma once
// Asks executables for their declared interfaces: runs `EXE --interface ARGS...` (its parameters as
// it will be started with) and reads the JSON it prints (interface.hpp). conbe-keystore's policy and
// the check of the shipped launch files use it (conbe-launch itself reads the same JSON from its held
// components, components/runtime/src/held_start.hpp); nothing of DDS starts in the child.

#include "conbe/runtime/interface.hpp"

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace conbe::rt {

/// Said of an executable that could not tell its interface other than by refusing its parameters.
inline constexpr const char* kNotAConbeComponentHint =
    " (is it a conbe component? a launch file says 'interface: none' for one that is not)";

/// One executable's answer: its interface, or why there is none.
struct InterfaceAnswer {
  std::optional<ComponentInterface> interface;
  std::string error;  // names the executable: it cannot start, exits non-zero (with its last line),
                      // does not answer in time, or prints no interface
};

/// `commands`: each an executable's path, then its arguments (--params FILE, name:=value, ...);
/// --interface goes right after the path, so that it stays the top-level command's flag even when
/// a subcommand follows. All run at once (a component's start is mostly its shared libraries'
/// loading: sim.yaml's 11 took 0.87 s one after the other on a quiet 2-core machine, 3.5 s under
/// load, 0.65 s at once), each within `timeout`; the answers are in the order of `commands`.
[[nodiscard]] std::vector<InterfaceAnswer> query_interfaces(const std::vector<std::vector<std::string>>& commands,
                                                            std::chrono::milliseconds timeout = std::chrono::seconds(20));

/// One executable's interface; throws InterfaceError with the answer's error.
[[nodiscard]] ComponentInterface query_interface(const std::vector<std::string>& command,
                                                 std::chrono::milliseconds timeout = std::chrono::seconds(20));

}  // namespace conbe::rt
