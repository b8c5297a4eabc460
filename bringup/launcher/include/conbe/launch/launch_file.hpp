#pragma once
// A launch file: which components to start, in which order, with which parameters and policies.
//
//   stop_timeout_s: 5              # per component, then SIGKILL
//   start: in-order                # in-order: each component once the one above it is ready (its
//                                  # default `after:`); parallel: each at once, but after its `after:`
//   arguments:                     # launch arguments, set on the command line as NAME:=VALUE
//     record: false                # a switch: true or false (its default), for `if:`
//     servos:                      # a value: one of its choices (servos:=x)
//       default: thesis
//       choices: {thesis: "", x: _x}   # a map: what ${servos} stands for with each value; a list
//                                      # ([thesis, x]): ${servos} is the value itself
//   components:
//     - name: dxl_sim
//       executable: conbe-dxl-sim   # found next to conbe-launch, else on PATH
//       params: config/dxl_sim.yaml # relative to the launch file; passed as --params
//       args: [--link, "${run_dir}/dxl"]
//       overrides: ["port:=${run_dir}/dxl"]
//       restart: never              # never | on-failure | always (exit code 2, a configuration
//                                   # error, is never restarted)
//       max_restarts: 5             # then it has failed for good
//       backoff_s: 0.5              # first delay before a restart, doubled each time (max 8 s)
//       ready: notify               # started | notify: start the next component only once this one
//                                   # is ready (a conbe component says so once set up, by creating
//                                   # $CONBE_READY_FILE); default: the top-level `ready`, else started
//       wait_for_file: "${run_dir}/dxl"  # or: once this file exists
//       ready_timeout_s: 10
//       after: [dxl_sim]            # start once these (above it in the file) are ready; `all`: every
//                                   # component above it; default: the one above with start: in-order,
//                                   # none with start: parallel. One left out by its `if:` is not waited for.
//       on_exit: continue           # continue | shutdown (a clean exit ends the whole launch)
//       if: record                  # started only when this argument is true (e.g. record:=true)
//       interface: none             # not a conbe component (a simulator, a script): no declared
//                                   # topics to check (default: `EXE --interface` tells them)
//   external_topics: [motivation]   # subscribed here, published outside this file by design (ROS
//                                   # names or shell patterns); every other subscribed topic needs
//                                   # a publisher in the file (wiring.hpp)
//
// ${run_dir} is a private folder the launcher makes for this run (also $CONBE_RUN_DIR in the
// children's environment); ${config_dir} is the launch file's folder; ${NAME} is an argument's text
// (a switch's: true or false), in params, args, overrides, env and wait_for_file alike. A ${NAME}
// that is none of these is an error naming file, line and key.

#include "conbe/runtime/config.hpp"

#include <map>
#include <string>
#include <vector>

namespace conbe::launch {

enum class RestartPolicy { Never, OnFailure, Always };
enum class OnExit { Continue, Shutdown };

struct ComponentSpec {
  std::string name;
  std::string executable;        // as written
  std::string params_file;       // resolved, may be empty
  std::vector<std::string> args;
  std::vector<std::string> overrides;  // name:=value
  RestartPolicy restart = RestartPolicy::Never;
  int max_restarts = 5;
  double backoff_s = 0.5;
  std::string wait_for_file;  // the file whose existence means ready ("" = ready once started)
  // Started once these components are ready (`after:`, names of components above it). With
  // after_previous, the component above it that runs (start: in-order) instead.
  bool after_previous = true;
  std::vector<std::string> after;
  std::string ready_file;     // $CONBE_READY_FILE of this component
  double ready_timeout_s = 10.0;
  OnExit on_exit = OnExit::Continue;
  std::map<std::string, std::string> env;
  std::string condition;  // `if:`: the argument that must be true; empty: always started
  bool declares_interface = true;  // a conbe component: `EXE --interface` prints its topics
};

/// A launch argument as declared under `arguments:`.
struct Argument {
  bool is_switch = false;            // `NAME: true|false`, the only kind `if:` takes
  std::string value;                 // the default until apply_arguments ("true"/"false" for a switch)
  std::vector<std::string> choices;  // the values it takes, in declared order
  std::map<std::string, std::string> text;  // what ${NAME} stands for with each value
  [[nodiscard]] bool on() const { return value == "true"; }
};

struct LaunchFile {
  std::string path;
  std::string run_dir;
  double stop_timeout_s = 5.0;
  std::map<std::string, Argument> arguments;
  std::vector<ComponentSpec> components;
  std::vector<std::string> external_topics;  // subscribed topics published outside the file
  std::vector<std::string> left_out;      // components whose `if:` was false
};

/// Parses and checks a launch file; ${run_dir} and ${config_dir} are substituted. Throws
/// rt::ConfigError naming file, line and key.
[[nodiscard]] LaunchFile load_launch_file(const std::string& path, const std::string& run_dir);

/// Takes the command-line overrides that set a declared argument (NAME:=VALUE) out of `overrides`,
/// loads the file again with their values substituted, and leaves out the components whose `if:`
/// argument is false. Throws rt::ConfigError on a value that is not one of the argument's choices
/// (naming the argument and its choices), and as load_launch_file on the file with those values.
void apply_arguments(LaunchFile& launch, std::vector<std::string>& overrides);

/// Applies command-line overrides: "comp.key:=value" goes to that component; "key:=value" to every
/// component whose parameter file has that top-level key. Throws rt::ConfigError when no component
/// takes it (naming the launch file's arguments). "comp.key:=value" for a component left out by its
/// `if:` is dropped.
void apply_overrides(LaunchFile& launch, const std::vector<std::string>& overrides);

}  // namespace conbe::launch
