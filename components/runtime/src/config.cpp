#include "conbe/runtime/config.hpp"

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

namespace conbe::rt {
namespace {

std::string describe_value(const YAML::Node& node) {
  if (!node) return "nothing";
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a map";
  return "null";
}

template <class T> const char* type_word();
template <> const char* type_word<bool>() { return "true or false"; }
template <> const char* type_word<int>() { return "an integer"; }
template <> const char* type_word<long>() { return "an integer"; }
template <> const char* type_word<unsigned>() { return "a non-negative integer"; }
template <> const char* type_word<double>() { return "a number"; }
template <> const char* type_word<std::string>() { return "a string"; }

template <class T> bool convert_scalar(const YAML::Node& node, T& out) {
  if (!node || !node.IsScalar()) return false;
  if constexpr (std::is_same_v<T, std::string>) {
    out = node.Scalar();
    return true;
  } else {
    try {
      out = node.as<T>();
    } catch (const YAML::Exception&) {
      return false;
    }
    if constexpr (std::is_same_v<T, double>) {
      if (!std::isfinite(out)) return false;
    }
    return true;
  }
}

/// YAML forbids a key twice in one map, but yaml-cpp keeps both and lookups see only one: refuse it,
/// naming both lines (a second `alpha:` that silently loses is a wrong experiment).
void check_duplicate_keys(const YAML::Node& node, const std::string& file, const std::string& path) {
  if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) check_duplicate_keys(node[i], file, path + "[" + std::to_string(i) + "]");
  } else if (node.IsMap()) {
    std::map<std::string, int> first_line;
    for (const auto& kv : node) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string();
      const std::string child = path.empty() ? key : path + "." + key;
      if (kv.first.IsScalar()) {
        const int line = kv.first.Mark().line + 1;
        if (auto [it, inserted] = first_line.emplace(key, line); !inserted) {
          std::ostringstream msg;
          msg << file << ":" << line << ": key '" << child << "': duplicate key (first at line " << it->second << ")";
          throw ConfigError(msg.str());
        }
      }
      check_duplicate_keys(kv.second, file, child);
    }
  }
}

}  // namespace

ConfigNode::ConfigNode(YAML::Node node, std::string file, std::string key_path)
    : node_(std::move(node)), file_(std::move(file)), key_path_(std::move(key_path)) {}

ConfigNode ConfigNode::load_file(const std::string& path) {
  try {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw ConfigError(path + ": is a folder, not a YAML file");
    const YAML::Node root = YAML::LoadFile(path);
    check_duplicate_keys(root, path, "");
    return ConfigNode(root, path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path + ": cannot open the file");
  } catch (const YAML::ParserException& e) {
    std::ostringstream msg;
    msg << path << ":" << e.mark.line + 1 << ": YAML syntax error: " << e.msg;
    throw ConfigError(msg.str());
  }
}

ConfigNode ConfigNode::load_string(const std::string& text, const std::string& origin) {
  try {
    const YAML::Node root = YAML::Load(text);
    check_duplicate_keys(root, origin, "");
    return ConfigNode(root, origin);
  } catch (const YAML::ParserException& e) {
    std::ostringstream msg;
    msg << origin << ":" << e.mark.line + 1 << ": YAML syntax error: " << e.msg;
    throw ConfigError(msg.str());
  }
}

int ConfigNode::line() const {
  if (!node_) return 0;
  const auto mark = node_.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

std::string ConfigNode::child_path(const std::string& key) const {
  return key_path_.empty() ? key : key_path_ + "." + key;
}

void ConfigNode::fail(const std::string& message) const {
  std::ostringstream msg;
  msg << file_;
  if (line() > 0) msg << ":" << line();
  msg << ": ";
  if (!key_path_.empty()) msg << "key '" << key_path_ << "': ";
  msg << message;
  throw ConfigError(msg.str());
}

void ConfigNode::fail(const std::string& key, const std::string& message) const {
  // A missing key has no line of its own: report the line of the map that should hold it.
  const YAML::Node child = node_.IsMap() ? node_[key] : YAML::Node();
  const int where = (child && child.Mark().line >= 0) ? child.Mark().line + 1 : line();
  std::ostringstream msg;
  msg << file_;
  if (where > 0) msg << ":" << where;
  msg << ": key '" << child_path(key) << "': " << message;
  throw ConfigError(msg.str());
}

bool ConfigNode::has(const std::string& key) const {
  return node_ && node_.IsMap() && node_[key] && !node_[key].IsNull();
}

ConfigNode ConfigNode::child(const std::string& key) const {
  if (!node_ || !node_.IsMap()) fail("expected a map holding '" + key + "', got " + describe_value(node_));
  const YAML::Node c = node_[key];
  if (!c) fail(key, "missing required key");
  return ConfigNode(c, file_, child_path(key));
}

std::vector<ConfigNode> ConfigNode::elements() const {
  if (!node_ || !node_.IsSequence()) fail("expected a list, got " + describe_value(node_));
  std::vector<ConfigNode> out;
  for (size_t i = 0; i < node_.size(); ++i)
    out.emplace_back(node_[i], file_, key_path_ + "[" + std::to_string(i) + "]");
  return out;
}

std::vector<std::string> ConfigNode::keys() const {
  if (!node_ || !node_.IsMap()) fail("expected a map, got " + describe_value(node_));
  std::vector<std::string> out;
  for (const auto& kv : node_) out.push_back(kv.first.Scalar());
  return out;
}

template <class T> T ConfigNode::as() const {
  T out{};
  if (!convert_scalar(node_, out)) fail(std::string("expected ") + type_word<T>() + ", got " + describe_value(node_));
  return out;
}

template <class T> T ConfigNode::get(const std::string& key) const { return child(key).as<T>(); }

double ConfigNode::get_in(const std::string& key, double min, double max) const {
  const ConfigNode c = child(key);
  const double v = c.as<double>();
  if (v < min || v > max) {
    std::ostringstream msg;
    msg << "expected a number in [" << min << ", " << max << "], got " << describe_value(c.node_);
    c.fail(msg.str());
  }
  return v;
}

std::vector<double> ConfigNode::get_doubles(const std::string& key, std::optional<size_t> size) const {
  const ConfigNode list = child(key);
  std::vector<double> out;
  for (const auto& e : list.elements()) out.push_back(e.as<double>());
  if (size && out.size() != *size)
    list.fail("expected a list of " + std::to_string(*size) + " numbers, got " + std::to_string(out.size()));
  return out;
}

void ConfigNode::expect_only(const std::vector<std::string>& allowed) const {
  if (!node_ || !node_.IsMap()) return;
  const std::set<std::string> ok(allowed.begin(), allowed.end());
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (!ok.count(key)) {
      std::ostringstream msg;
      msg << file_ << ":" << kv.first.Mark().line + 1 << ": key '" << child_path(key) << "': unknown key (known: ";
      bool first = true;
      for (const auto& k : allowed) {
        msg << (first ? "" : ", ") << k;
        first = false;
      }
      msg << ")";
      throw ConfigError(msg.str());
    }
  }
}

template bool ConfigNode::as<bool>() const;
template int ConfigNode::as<int>() const;
template long ConfigNode::as<long>() const;
template unsigned ConfigNode::as<unsigned>() const;
template double ConfigNode::as<double>() const;
template std::string ConfigNode::as<std::string>() const;
template bool ConfigNode::get<bool>(const std::string&) const;
template int ConfigNode::get<int>(const std::string&) const;
template long ConfigNode::get<long>(const std::string&) const;
template unsigned ConfigNode::get<unsigned>(const std::string&) const;
template double ConfigNode::get<double>(const std::string&) const;
template std::string ConfigNode::get<std::string>(const std::string&) const;

}  // namespace conbe::rt
