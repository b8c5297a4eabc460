#pragma once
// The one command line of every conbe executable (components, tools and benchmarks), on CLI11:
//
//   conbe::rt::CommandLine cli("conbe-som", "Trains the behavior and emotion maps ...");
//   cli.parameters(params);                  // --params FILE and name:=value, listed by --help
//   cli.app().add_flag("--json", json, "print JSON");
//   if (auto exit_code = cli.parse(argc, argv)) return *exit_code;
//   params.load(cli.params_file(), cli.overrides());
//
// Conventions it keeps for all of them:
//   --help      lists the subcommands, the flags and every declared parameter (unit, range, default);
//   --version   prints the version and the git commit of the build;
//   an unknown flag, a missing or malformed value, a malformed `name:=value`: one line on stderr and
//   exit code 2 (the same code as a configuration error).
// `name:=value` arguments (the value in YAML syntax) may stand anywhere, also after a subcommand;
// `component.name:=value` is for conbe-launch, which hands `name:=value` to that component.

#include "conbe/runtime/parameters.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace conbe::rt {

/// "0.1.0 (commit 1a2b3c4d5e6f)", "-dirty" when the tree had uncommitted changes at build time.
[[nodiscard]] std::string version_string();

class CommandLine {
 public:
  CommandLine(std::string program, std::string description);
  ~CommandLine();
  CommandLine(const CommandLine&) = delete;
  CommandLine& operator=(const CommandLine&) = delete;

  /// The CLI11 app, for the executable's own options, flags, positionals and subcommands.
  [[nodiscard]] CLI::App& app();

  /// Takes `--params FILE` and `name:=value` overrides for `declared`, and lists them under --help.
  /// `declared` must outlive parse().
  void parameters(const Parameters& declared);
  /// Takes `name:=value` and `component.name:=value` without a parameter list (conbe-launch).
  void overrides_for_components();

  /// Parses the command line. Returns nothing when the program should go on, or the exit code it
  /// should return now: 0 after --help or --version (printed on stdout), 2 after a usage error
  /// (one line on stderr).
  [[nodiscard]] std::optional<int> parse(int argc, const char* const* argv);

  [[nodiscard]] const std::string& params_file() const { return params_file_; }
  /// The `name:=value` arguments, in order. With parameters(), each names a declared parameter.
  [[nodiscard]] const std::vector<std::string>& overrides() const { return overrides_; }
  [[nodiscard]] const std::string& program() const { return program_; }

 private:
  void check_override(const std::string& arg) const;
  std::string program_;
  std::unique_ptr<CLI::App> app_;
  const Parameters* declared_ = nullptr;
  bool component_overrides_ = false;
  std::string params_file_;
  std::vector<std::string> overrides_;
};

}  // namespace conbe::rt
