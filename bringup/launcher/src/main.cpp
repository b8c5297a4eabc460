// conbe-launch FILE.yaml [--dds FILE] [name:=value | component.name:=value ...]
// Starts the components of a launch file, each as its own process (see supervisor.hpp).
#include "conbe/launch/launch_file.hpp"
#include "conbe/launch/supervisor.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

int main(int argc, char** argv) {
  conbe::rt::Logger log("launch");
  std::string file;
  std::vector<std::string> overrides;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::cout << "usage: conbe-launch FILE.yaml [--dds FILE] [name:=value | component.name:=value ...]\n";
      return 0;
    }
    if (arg == "--dds" && i + 1 < argc) {
      const std::string dds = std::filesystem::absolute(argv[++i]).string();
      setenv("CONBE_DDS_CONFIG", dds.c_str(), 1);  // every component reads it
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
  char run_template[] = "/tmp/conbe-run-XXXXXX";
  if (!mkdtemp(run_template)) {
    log.error("cannot create a run folder in /tmp");
    return 1;
  }
  const std::string run_dir = run_template;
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
  std::error_code ignored;
  std::filesystem::remove_all(run_dir, ignored);
  return code;
}
