#include "conbe/runtime/command_line.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>
#include <regex>

namespace conbe::rt {
namespace {

// name:=value, or component.name:=value; names as the parameter files spell them.
const std::regex& override_syntax() {
  static const std::regex syntax(R"(^([A-Za-z_][A-Za-z0-9_]*)(\.([A-Za-z_][A-Za-z0-9_]*))?:=(.+)$)");
  return syntax;
}

bool looks_like_override(const std::string& arg) { return arg.find(":=") != std::string::npos && arg.front() != '-'; }

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

}  // namespace

CommandLine::CommandLine(std::string program, std::string description)
    : program_(std::move(program)), app_(std::make_unique<CLI::App>(std::move(description), program_)) {
  app_->set_version_flag("--version", program_ + " " + version_string(), "Print the version and git commit, then exit");
  app_->set_help_all_flag("--help-all", "Print the help of every subcommand, then exit");
}

CommandLine::~CommandLine() = default;

CLI::App& CommandLine::app() { return *app_; }

void CommandLine::parameters(const Parameters& declared) {
  declared_ = &declared;
  app_->add_option("--params", params_file_, "Parameter file (YAML) of the parameters listed below")
      ->check(CLI::ExistingFile.description(""))
      ->type_name("FILE");
  app_->footer([this] {
    const std::string table = declared_->describe();
    return table.empty() ? std::string("Parameters: none (a --params file must be empty).")
                         : "Parameters (in --params FILE, or name:=value on the command line, the value in YAML):\n" + table;
  });
}

void CommandLine::overrides_for_components() {
  component_overrides_ = true;
  app_->footer(
      "Overrides: name:=value sets a parameter of every component that declares it, component.name:=value of that "
      "component only (the value in YAML).");
}

void CommandLine::check_override(const std::string& arg) const {
  std::smatch m;
  if (!std::regex_match(arg, m, override_syntax()))
    throw UsageError("malformed override '" + arg + "': expected name:=value" +
                     (component_overrides_ ? " or component.name:=value" : ""));
  const bool scoped = m[2].matched;
  if (scoped && !component_overrides_)
    throw UsageError("'" + arg + "': component.name:=value is for conbe-launch; give a component name:=value");
  if (component_overrides_) return;  // the launcher checks them against its components
  if (!declared_ || declared_->specs().empty()) throw UsageError("'" + arg + "': " + program_ + " takes no parameters");
  const auto& specs = declared_->specs();
  const std::string name = m[1].str();
  if (std::none_of(specs.begin(), specs.end(), [&](const ParamSpec& s) { return s.name == name; }))
    throw UsageError("unknown parameter '" + name + "' in '" + arg + "'");
}

std::optional<int> CommandLine::parse(int argc, const char* const* argv) {
  // name:=value may stand anywhere (also after a subcommand), so it is taken out before CLI11 sees it.
  std::vector<std::string> rest;
  overrides_.clear();
  try {
    for (int i = argc - 1; i >= 1; --i) {  // CLI11 takes its arguments in reverse order
      const std::string arg = argv[i];
      if (looks_like_override(arg)) {
        check_override(arg);
        overrides_.insert(overrides_.begin(), arg);
      } else {
        rest.push_back(arg);
      }
    }
    app_->parse(rest);
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app_->exit(e);  // --help, --version
    // CLI11 checks required arguments before it complains about unknown ones; a typo is the more
    // useful message ("--parmas" rather than "--out is required").
    if (auto unknown = app_->remaining(true); !unknown.empty() && e.get_name() != "ExtrasError") {
      // The value after an unknown flag is left over too: name the flags when there are any.
      if (std::any_of(unknown.begin(), unknown.end(), [](const std::string& a) { return a.front() == '-'; }))
        unknown.erase(std::remove_if(unknown.begin(), unknown.end(), [](const std::string& a) { return a.front() != '-'; }),
                      unknown.end());
      std::string list;
      for (const auto& arg : unknown) list += (list.empty() ? "" : " ") + arg;
      std::cerr << program_ << ": unknown argument" << (unknown.size() > 1 ? "s " : " ") << list << " (see --help)\n";
    } else {
      std::cerr << program_ << ": " << one_line(e.what()) << " (see --help)\n";
    }
  } catch (const UsageError& e) {
    std::cerr << program_ << ": " << e.what() << " (see --help)\n";
  }
  return 2;
}

}  // namespace conbe::rt
