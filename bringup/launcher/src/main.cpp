// conbe-launch FILE.yaml [--dds FILE] [--run-dir DIR] [name:=value | component.name:=value ...]
// Starts the components of a launch file, each as its own process (see supervisor.hpp).
// --run-dir: use (and keep) DIR as ${run_dir}, e.g. to read the simulator's register dump afterwards;
// by default a private folder in /tmp is made and removed.
#include "conbe/launch/launch_file.hpp"
#include "conbe/launch/supervisor.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

int main(int argc, char** argv) {
  conbe::rt::Logger log("launch");
  std::string file;
  std::string run_dir;
  std::vector<std::string> overrides;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::cout << "usage: conbe-launch FILE.yaml [--dds FILE] [--run-dir DIR] [name:=value | component.name:=value ...]\n";
      return 0;
    }
    if (arg == "--dds" && i + 1 < argc) {
      const std::string dds = std::filesystem::absolute(argv[++i]).string();
      setenv("CONBE_DDS_CONFIG", dds.c_str(), 1);  // every component reads it
    } else if (arg == "--run-dir" && i + 1 < argc) {
      run_dir = std::filesystem::absolute(argv[++i]).lexically_normal().string();
    } else if (arg.find(":=") != std::string::npos) {
      overrides.push_back(arg);
    } else if (file.empty()) {
      file = arg;
    } else {
      log.error("unexpected argument '", arg, "'");
      return 2;
    }
  }
  if (file.empty()) {
    log.error("usage: conbe-launch FILE.yaml [--dds FILE] [name:=value ...]");
    return 2;
  }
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
    conbe::launch::LaunchFile launch = conbe::launch::load_launch_file(file, run_dir);
    conbe::launch::apply_overrides(launch, overrides);
    const std::string bin_dir = std::filesystem::canonical("/proc/self/exe").parent_path().string();
    code = conbe::launch::Supervisor(std::move(launch), bin_dir, run_dir).run();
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
