#pragma once
// Reading YAML configuration with errors that name the file, the line and the key.
//
// Every user-facing config problem throws ConfigError, whose message reads
//   "FILE:LINE: key 'a.b[2].c': expected a number in [0, 1], got '7'"
// so a user can go straight to the fault. Tests match these messages.

#include <yaml-cpp/yaml.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace conbe::rt {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A YAML node plus where it came from (file and key path), so any error can say where it is.
class ConfigNode {
 public:
  ConfigNode(YAML::Node node, std::string file, std::string key_path = "");

  /// Parses a whole file; a syntax error names the file and the line.
  static ConfigNode load_file(const std::string& path);
  /// Parses text (command-line values, tests); `origin` stands in for the file name in errors.
  static ConfigNode load_string(const std::string& text, const std::string& origin);

  [[nodiscard]] bool has(const std::string& key) const;
  [[nodiscard]] ConfigNode child(const std::string& key) const;  // throws if missing
  [[nodiscard]] std::vector<ConfigNode> elements() const;        // of a sequence; throws if not one
  [[nodiscard]] std::vector<std::string> keys() const;           // of a map; throws if not one
  [[nodiscard]] bool is_map() const { return node_.IsMap(); }
  [[nodiscard]] bool is_sequence() const { return node_.IsSequence(); }
  [[nodiscard]] bool is_null() const { return !node_ || node_.IsNull(); }

  /// Typed scalars: T is bool, int, long, unsigned, double or std::string. Throws ConfigError on a
  /// missing key or a value of the wrong type.
  template <class T> [[nodiscard]] T get(const std::string& key) const;
  template <class T> [[nodiscard]] T get_or(const std::string& key, T fallback) const {
    return has(key) ? get<T>(key) : fallback;
  }
  /// A number checked against [min, max].
  [[nodiscard]] double get_in(const std::string& key, double min, double max) const;
  /// A list of numbers, optionally of a fixed size.
  [[nodiscard]] std::vector<double> get_doubles(const std::string& key, std::optional<size_t> size = {}) const;
  /// This node's own scalar value.
  template <class T> [[nodiscard]] T as() const;

  /// Throws on any key of this map that is not in `allowed` ("unknown key 'x'").
  void expect_only(const std::vector<std::string>& allowed) const;

  [[noreturn]] void fail(const std::string& message) const;                 // about this node
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;  // about a child

  [[nodiscard]] const YAML::Node& yaml() const { return node_; }
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] const std::string& key_path() const { return key_path_; }
  [[nodiscard]] int line() const;  // 1-based, 0 when unknown

 private:
  [[nodiscard]] std::string child_path(const std::string& key) const;
  YAML::Node node_;
  std::string file_;
  std::string key_path_;
};

}  // namespace conbe::rt
