#pragma once
// Declared parameters: every component says up front which parameters it takes (name, type, default,
// range, unit, description), so the runtime can check a parameter file and the command line against
// them, print them (--help), and refuse an unknown or malformed one with file, line and key.

#include "conbe/runtime/config.hpp"

#include <map>
#include <optional>
#include <set>
#include <string>
#include <variant>
#include <vector>

namespace conbe::rt {

enum class ParamType { Bool, Int, Double, String, DoubleList, StringList, Section };

using ParamValue = std::variant<bool, long, double, std::string, std::vector<double>, std::vector<std::string>>;

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::Double;
  std::optional<ParamValue> default_value;  // none: the parameter is required
  std::optional<double> min;                // numbers: inclusive range
  std::optional<double> max;
  std::string unit;                         // "rad/s", "s", "px", "" for none
  std::string description;                  // cite the thesis where it comes from
  std::vector<std::string> choices;         // strings: the allowed values (empty: any)
};

/// The declarations of one component, then (after load) their values.
class Parameters {
 public:
  // Declaration. Each returns *this so declarations chain.
  Parameters& declare(ParamSpec spec);
  Parameters& flag(const std::string& name, bool default_value, const std::string& description);
  Parameters& integer(const std::string& name, std::optional<long> default_value, double min, double max,
                      const std::string& unit, const std::string& description);
  Parameters& number(const std::string& name, std::optional<double> default_value, double min, double max,
                     const std::string& unit, const std::string& description);
  Parameters& text(const std::string& name, std::optional<std::string> default_value, const std::string& description);
  /// A string that must be one of `choices` (a mode, a policy); checked at load like a range.
  Parameters& choice(const std::string& name, const std::string& default_value, std::vector<std::string> choices,
                     const std::string& description);
  Parameters& numbers(const std::string& name, std::optional<std::vector<double>> default_value,
                      const std::string& unit, const std::string& description);
  Parameters& texts(const std::string& name, std::optional<std::vector<std::string>> default_value,
                    const std::string& description);
  /// A structured block (a map or list) that the component validates itself through ConfigNode.
  /// Optional sections that are absent read as a null node.
  Parameters& section(const std::string& name, bool required, const std::string& description);

  /// Loads `file` (may be empty: defaults only), then applies `overrides` ("name:=value", the value
  /// in YAML syntax). Throws ConfigError naming file, line and key for: a YAML syntax error, an
  /// unknown key, a wrong type, a value out of range, a missing required parameter.
  void load(const std::string& file, const std::vector<std::string>& overrides = {});

  [[nodiscard]] bool get_bool(const std::string& name) const;
  [[nodiscard]] long get_int(const std::string& name) const;
  [[nodiscard]] double get_double(const std::string& name) const;
  [[nodiscard]] const std::string& get_string(const std::string& name) const;
  [[nodiscard]] const std::vector<double>& get_doubles(const std::string& name) const;
  [[nodiscard]] const std::vector<std::string>& get_strings(const std::string& name) const;
  [[nodiscard]] ConfigNode get_section(const std::string& name) const;

  /// The file the values came from ("" for defaults only).
  [[nodiscard]] const std::string& file() const { return file_; }
  /// A string parameter that names a file or folder, resolved where its value was written: a
  /// relative path from the parameter file against that file's folder, one from the command line
  /// (`dataset:=build/datasets/condition1`) against the working directory, as a shell user means it.
  [[nodiscard]] std::string get_path(const std::string& name) const;

  /// A human-readable table of the declarations, for --help.
  [[nodiscard]] std::string describe() const;
  [[nodiscard]] const std::vector<ParamSpec>& specs() const { return specs_; }

 private:
  const ParamSpec& spec(const std::string& name) const;
  const ParamValue& value(const std::string& name) const;
  std::vector<ParamSpec> specs_;
  std::map<std::string, ParamValue> values_;
  std::map<std::string, ConfigNode> sections_;
  std::set<std::string> from_command_line_;  // names whose value an override gave
  std::string file_;
};

}  // namespace conbe::rt
