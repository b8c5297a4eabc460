// conbe-interface: the topic types and their ROS 2 message definitions (ros2msg), as
// `ros2 interface list/show` prints them; derived from idl/ at build time (schema_registry.hpp).
//   conbe-interface list                 every type: ROS name and DDS type name
//   conbe-interface show TYPE            the .msg text with its dependencies (TYPE: pkg/msg/Name, pkg/Name or the DDS name)
//   conbe-interface show --all --json    every schema as one JSON object (for tools and tests)
#include "conbe/runtime/command_line.hpp"
#include "conbe/runtime/schema_registry.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <iostream>

int main(int argc, char** argv) {
  conbe::rt::CommandLine cli("conbe-interface", "The topic types and their ROS 2 message definitions (ros2msg), from idl/");
  CLI::App& app = cli.app();
  app.require_subcommand(1);
  auto* list = app.add_subcommand("list", "Every type: ROS name and DDS type name");
  auto* show = app.add_subcommand("show", "The .msg text of TYPE with the definitions it uses");
  std::string type;
  bool all = false, json = false;
  show->add_option("type", type, "pkg/msg/Name, pkg/Name or the DDS type name");
  show->add_flag("--all", all, "every type");
  show->add_flag("--json", json, "as JSON: {ros_name: {dds_name, encoding, text}}");
  if (const auto exit_code = cli.parse(argc, argv)) return *exit_code;

  const auto& schemas = conbe::rt::all_schemas();
  if (list->parsed()) {
    for (const auto& s : schemas) std::cout << s.ros_name << "  " << s.dds_name << "\n";
    return 0;
  }
  if (all == !type.empty()) {
    std::cerr << "conbe-interface: show takes a TYPE or --all (see --help)\n";
    return 2;
  }
  std::vector<const conbe::rt::Schema*> chosen;
  if (all) {
    for (const auto& s : schemas) chosen.push_back(&s);
  } else if (const auto* s = conbe::rt::find_schema(type)) {
    chosen.push_back(s);
  } else {
    std::cerr << "conbe-interface: unknown type '" << type << "' (conbe-interface list shows them)\n";
    return 1;
  }
  if (json) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto* s : chosen) out[s->ros_name] = {{"dds_name", s->dds_name}, {"encoding", s->encoding}, {"text", s->text}};
    std::cout << out.dump(1) << "\n";
  } else {
    for (const auto* s : chosen) std::cout << (all ? "# " + s->ros_name + "\n" : "") << s->text;
  }
  return 0;
}
