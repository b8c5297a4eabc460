#include "node_command_line.hpp"

#include "conbe/runtime/command_line.hpp"
#include "held_start.hpp"
#include "interface_command_line.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>

namespace conbe::rt::detail {

std::string program_name(int argc, char** argv, std::string component) {
  if (argc > 0 && argv[0] && *argv[0]) return std::filesystem::path(argv[0]).filename().string();
  std::replace(component.begin(), component.end(), '_', '-');
  return "conbe-" + component;
}

NodeCommandLine parse_node_command_line(const std::string& name, Parameters& params, int argc, char** argv,
                                        const NodeOptions& options) {
  CommandLine cli(program_name(argc, argv, name), options.description.empty() ? "conbe component " + name : options.description);
  cli.parameters(params);
  NodeCommandLine out;
  out.enclave = name;
  cli.app()
      .add_option("--enclave", out.enclave, "DDS Security enclave of $ROS_SECURITY_KEYSTORE (default: the component's name)")
      ->type_name("NAME");
  cli.app()
      .add_option("--dds", out.dds_file, "DDS configuration file (discovery, transports); default $CONBE_DDS_CONFIG")
      ->check(CLI::ExistingFile.description(""))
      ->type_name("FILE");
  if (options.command_line) options.command_line(cli.app());
  InterfaceCommandLine interface_cli(cli.app(), options.interface);
  if (const auto exit_code = cli.parse(argc, argv)) throw ExitRequested(*exit_code);
  params.load(cli.params_file(), cli.overrides());
  out.declared = interface_cli.resolve(name, params, {options.heartbeat, options.observer, options.gates_pairing});
  if (interface_cli.printed()) throw ExitRequested(0);
  hold_until_launched(out.declared);  // started by conbe-launch: its go after the wiring check
  return out;
}

}  // namespace conbe::rt::detail
