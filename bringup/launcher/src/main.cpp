// conbe-launch FILE.yaml [--dds FILE] [--run-dir DIR] [secure:=true] [argument:=value | name:=value | component.name:=value ...]
// Starts the components of a launch file, each as its own process (see supervisor.hpp).
// --run-dir: use (and keep) DIR as ${run_dir}, e.g. to read the simulator's register dump afterwards;
// by default a private folder in /tmp is made and removed.
// secure:=true (any launch file): every component runs secured, see conbe/launch/security.hpp.
#include "conbe/launch/launch_file.hpp"
#include "conbe/launch/security.hpp"
#include "conbe/launch/supervisor.hpp"
#include "conbe/launch/wiring.hpp"
#include "conbe/runtime/command_line.hpp"

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

int main(int argc, char** argv) {
  conbe::rt::Logger log("launch");
  std::string file;
  std::string dds;
  std::string run_dir;
  conbe::rt::CommandLine cli("conbe-launch",
                             "Starts the components of a launch file, each as its own process, in order; restarts "
                             "them by their policy; stops them in reverse order on SIGINT/SIGTERM");
  cli.overrides_for_components();
  cli.app().add_option("file", file, "launch file (bringup/sim.yaml, robot.yaml, monitor.yaml)")->required()->check(CLI::ExistingFile.description(""));
  cli.app()
      .add_option("--dds", dds, "DDS configuration file for every component (sets $CONBE_DDS_CONFIG)")
      ->check(CLI::ExistingFile.description(""))
      ->type_name("FILE");
  cli.app()
      .add_option("--run-dir", run_dir, "use and keep DIR as ${run_dir} (default: a private folder in /tmp, removed)")
      ->type_name("DIR");
  if (const auto exit_code = cli.parse(argc, argv)) return *exit_code;
  if (!dds.empty()) setenv("CONBE_DDS_CONFIG", std::filesystem::absolute(dds).string().c_str(), 1);  // every component reads it
  if (!run_dir.empty()) run_dir = std::filesystem::absolute(run_dir).lexically_normal().string();
  std::vector<std::string> overrides = cli.overrides();
  const bool keep_run_dir = !run_dir.empty();
  if (keep_run_dir) {
    std::error_code ec;
    std::filesystem::create_directories(run_dir, ec);
    if (ec) {
      log.error("cannot create the run folder ", run_dir, ": ", ec.message());
      return 1;
    }
  } else {
    char run_template[] = "/tmp/conbe-run-XXXXXX";
    if (!mkdtemp(run_template)) {
      log.error("cannot create a run folder in /tmp");
      return 1;
    }
    run_dir = run_template;
  }
  int code = 0;
  try {
    if (conbe::launch::take_secure_argument(overrides)) conbe::launch::enable_security(run_dir, CONBE_DEFAULT_POLICY, log);
    conbe::launch::LaunchFile launch = conbe::launch::load_launch_file(file, run_dir);
    conbe::launch::apply_arguments(launch, overrides);  // record:=true, ...: which components run
    conbe::launch::apply_overrides(launch, overrides);
    const std::string bin_dir = std::filesystem::canonical("/proc/self/exe").parent_path().string();
    // Every subscribed topic has a publisher in the file (or is declared external), before any
    // component goes past its parameters.
    code = conbe::launch::Supervisor(std::move(launch), bin_dir, run_dir)
               .run([&run_dir](const conbe::launch::LaunchFile& l, const std::vector<conbe::rt::ComponentInterface>& graph) {
                 conbe::launch::check_wiring(l, graph);
                 conbe::launch::write_graph(run_dir + "/graph.json", graph);  // replay's graph_file: what lockstep waits for
               });
  } catch (const conbe::rt::ConfigError& e) {
    log.error("configuration error: ", e.what());
    code = 2;
  } catch (const std::exception& e) {
    log.error(e.what());
    code = 1;
  }
  if (!keep_run_dir) {
    std::error_code ignored;
    std::filesystem::remove_all(run_dir, ignored);
  }
  return code;
}
