#include "conbe/runtime/parameters.hpp"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace conbe::rt {
namespace {

const char* type_name(ParamType type) {
  switch (type) {
    case ParamType::Bool: return "bool";
    case ParamType::Int: return "int";
    case ParamType::Double: return "double";
    case ParamType::String: return "string";
    case ParamType::DoubleList: return "[double]";
    case ParamType::StringList: return "[string]";
    case ParamType::Section: return "section";
  }
  return "?";
}

std::string format_value(const ParamValue& v) {
  std::ostringstream out;
  std::visit(
      [&out](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>) {
          out << (x ? "true" : "false");
        } else if constexpr (std::is_same_v<T, std::vector<double>> || std::is_same_v<T, std::vector<std::string>>) {
          out << "[";
          for (size_t i = 0; i < x.size(); ++i) out << (i ? ", " : "") << x[i];
          out << "]";
        } else {
          out << x;
        }
      },
      v);
  return out.str();
}

}  // namespace

Parameters& Parameters::declare(ParamSpec spec) {
  for (const auto& s : specs_)
    if (s.name == spec.name) throw std::logic_error("parameter '" + spec.name + "' declared twice");
  specs_.push_back(std::move(spec));
  return *this;
}

Parameters& Parameters::flag(const std::string& name, bool default_value, const std::string& description) {
  return declare({name, ParamType::Bool, ParamValue(default_value), {}, {}, "", description, {}});
}

Parameters& Parameters::integer(const std::string& name, std::optional<long> default_value, double min, double max,
                                const std::string& unit, const std::string& description) {
  std::optional<ParamValue> d;
  if (default_value) d = ParamValue(*default_value);
  return declare({name, ParamType::Int, d, min, max, unit, description, {}});
}

Parameters& Parameters::number(const std::string& name, std::optional<double> default_value, double min, double max,
                               const std::string& unit, const std::string& description) {
  std::optional<ParamValue> d;
  if (default_value) d = ParamValue(*default_value);
  return declare({name, ParamType::Double, d, min, max, unit, description, {}});
}

Parameters& Parameters::text(const std::string& name, std::optional<std::string> default_value,
                             const std::string& description) {
  std::optional<ParamValue> d;
  if (default_value) d = ParamValue(*default_value);
  return declare({name, ParamType::String, d, {}, {}, "", description, {}});
}

Parameters& Parameters::choice(const std::string& name, const std::string& default_value,
                               std::vector<std::string> choices, const std::string& description) {
  ParamSpec spec{name, ParamType::String, ParamValue(default_value), {}, {}, "", description, std::move(choices)};
  return declare(std::move(spec));
}

Parameters& Parameters::numbers(const std::string& name, std::optional<std::vector<double>> default_value,
                                const std::string& unit, const std::string& description) {
  std::optional<ParamValue> d;
  if (default_value) d = ParamValue(*default_value);
  return declare({name, ParamType::DoubleList, d, {}, {}, unit, description, {}});
}

Parameters& Parameters::texts(const std::string& name, std::optional<std::vector<std::string>> default_value,
                              const std::string& description) {
  std::optional<ParamValue> d;
  if (default_value) d = ParamValue(*default_value);
  return declare({name, ParamType::StringList, d, {}, {}, "", description, {}});
}

Parameters& Parameters::section(const std::string& name, bool required, const std::string& description) {
  std::optional<ParamValue> d;
  if (!required) d = ParamValue(std::string());
  return declare({name, ParamType::Section, d, {}, {}, "", description, {}});
}

void Parameters::load(const std::string& file, const std::vector<std::string>& overrides) {
  file_ = file;
  values_.clear();
  sections_.clear();
  from_command_line_.clear();

  // Each source is a map of name -> value; later sources win.
  std::vector<ConfigNode> sources;
  if (!file.empty()) {
    ConfigNode root = ConfigNode::load_file(file);
    if (!root.is_null() && !root.is_map()) root.fail("expected a map of parameter names to values");
    sources.push_back(root);
  }
  for (const auto& o : overrides) {
    const auto pos = o.find(":=");
    if (pos == std::string::npos || pos == 0)
      throw ConfigError("command line: '" + o + "': expected name:=value");
    const std::string name = o.substr(0, pos);
    const std::string text = o.substr(pos + 2);
    ConfigNode value = ConfigNode::load_string(text.empty() ? "''" : text, "command line");
    YAML::Node map;
    map[name] = value.yaml();
    sources.emplace_back(map, "command line (" + o + ")");
  }

  std::vector<std::string> known;
  for (const auto& s : specs_) known.push_back(s.name);
  for (const auto& src : sources) src.expect_only(known);

  for (const auto& s : specs_) {
    const ConfigNode* from = nullptr;
    for (const auto& src : sources)
      if (src.has(s.name)) from = &src;
    if (!from) {
      if (!s.default_value) {
        const std::string where = file.empty() ? std::string("parameters") : file;
        throw ConfigError(where + ": key '" + s.name + "': missing required parameter (" + s.description + ")");
      }
      if (s.type == ParamType::Section) {
        sections_.emplace(s.name, ConfigNode(YAML::Node(), file, s.name));
      } else {
        values_[s.name] = *s.default_value;
      }
      continue;
    }
    if (file.empty() || from != &sources.front()) from_command_line_.insert(s.name);
    const ConfigNode node = from->child(s.name);
    auto check_range = [&](double v) {
      if ((s.min && v < *s.min) || (s.max && v > *s.max)) {
        std::ostringstream msg;
        msg << "expected a value in [" << s.min.value_or(-1e308) << ", " << s.max.value_or(1e308) << "]";
        if (!s.unit.empty()) msg << " " << s.unit;
        msg << ", got " << v;
        node.fail(msg.str());
      }
    };
    switch (s.type) {
      case ParamType::Bool: values_[s.name] = node.as<bool>(); break;
      case ParamType::Int: {
        const long v = node.as<long>();
        check_range(static_cast<double>(v));
        values_[s.name] = v;
        break;
      }
      case ParamType::Double: {
        const double v = node.as<double>();
        check_range(v);
        values_[s.name] = v;
        break;
      }
      case ParamType::String: {
        const std::string v = node.as<std::string>();
        if (!s.choices.empty() && std::find(s.choices.begin(), s.choices.end(), v) == s.choices.end()) {
          std::string list;
          for (size_t i = 0; i < s.choices.size(); ++i) list += (i ? (i + 1 == s.choices.size() ? " or " : ", ") : "") + s.choices[i];
          node.fail("expected " + list + ", got '" + v + "'");
        }
        values_[s.name] = v;
        break;
      }
      case ParamType::DoubleList: {
        std::vector<double> v;
        for (const auto& e : node.elements()) v.push_back(e.as<double>());
        values_[s.name] = v;
        break;
      }
      case ParamType::StringList: {
        std::vector<std::string> v;
        for (const auto& e : node.elements()) v.push_back(e.as<std::string>());
        values_[s.name] = v;
        break;
      }
      case ParamType::Section: sections_.emplace(s.name, node); break;
    }
  }
}

const ParamSpec& Parameters::spec(const std::string& name) const {
  for (const auto& s : specs_)
    if (s.name == name) return s;
  throw std::logic_error("parameter '" + name + "' was never declared");
}

const ParamValue& Parameters::value(const std::string& name) const {
  static_cast<void>(spec(name));
  const auto it = values_.find(name);
  if (it == values_.end()) throw std::logic_error("parameter '" + name + "' read before load()");
  return it->second;
}

bool Parameters::get_bool(const std::string& name) const { return std::get<bool>(value(name)); }
long Parameters::get_int(const std::string& name) const { return std::get<long>(value(name)); }
double Parameters::get_double(const std::string& name) const { return std::get<double>(value(name)); }
const std::string& Parameters::get_string(const std::string& name) const { return std::get<std::string>(value(name)); }
const std::vector<double>& Parameters::get_doubles(const std::string& name) const {
  return std::get<std::vector<double>>(value(name));
}
const std::vector<std::string>& Parameters::get_strings(const std::string& name) const {
  return std::get<std::vector<std::string>>(value(name));
}

ConfigNode Parameters::get_section(const std::string& name) const {
  static_cast<void>(spec(name));
  const auto it = sections_.find(name);
  if (it == sections_.end()) throw std::logic_error("section '" + name + "' read before load()");
  return it->second;
}

std::string Parameters::get_path(const std::string& name) const {
  const std::string& path = get_string(name);
  if (path.empty() || std::filesystem::path(path).is_absolute() || file_.empty() || from_command_line_.count(name))
    return path;
  return (std::filesystem::path(file_).parent_path() / path).lexically_normal().string();
}

std::string Parameters::describe() const {
  std::ostringstream out;
  for (const auto& s : specs_) {
    out << "  " << std::left << std::setw(27) << s.name << " " << std::setw(9) << type_name(s.type) << " ";
    if (s.type == ParamType::Section) {
      out << (s.default_value ? "optional" : "required");
    } else if (s.default_value) {
      out << "default " << format_value(*s.default_value);
    } else {
      out << "required";
    }
    if (s.min || s.max) out << "  in [" << s.min.value_or(-1e308) << ", " << s.max.value_or(1e308) << "]";
    if (!s.choices.empty()) {
      out << "  one of";
      for (const auto& c : s.choices) out << " " << c;
    }
    if (!s.unit.empty()) out << " " << s.unit;
    out << "\n      " << s.description << "\n";
  }
  return out.str();
}

}  // namespace conbe::rt
