#include "conbe/mcap/ros2msg_syntax.hpp"

#include <cctype>
#include <map>
#include <set>
#include <sstream>
#include <vector>

namespace conbe::mcap {

namespace {

const std::set<std::string>& primitives() {
  static const std::set<std::string> p = {"bool",   "byte",   "char",    "float32", "float64", "int8",
                                          "uint8",  "int16",  "uint16",  "int32",   "uint32",  "int64",
                                          "uint64", "string", "wstring", "time",    "duration"};
  return p;
}

bool identifier(const std::string& s) {
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
  for (const char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}

bool digits(const std::string& s) {
  if (s.empty()) return false;
  for (const char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t at = s.find(sep, start);
    parts.push_back(s.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) return parts;
    start = at + 1;
  }
}

/// "pkg/Name", "pkg/msg/Name" or a bare "Name" of `package` -> "pkg/Name"; empty if malformed.
std::string canonical(const std::string& name, const std::string& package) {
  const auto parts = split(name, '/');
  for (const auto& p : parts)
    if (!identifier(p)) return "";
  if (parts.size() == 1) return name == "Header" ? "std_msgs/Header" : package + "/" + name;
  if (parts.size() == 2) return name;
  if (parts.size() == 3 && parts[1] == "msg") return parts[0] + "/" + parts[2];
  return "";
}

/// The base type of `type` ("float64[6]" -> "float64", "string<=16[<=4]" -> "string"), or a problem.
std::optional<std::string> base_type(std::string type, bool& is_array, std::string& problem) {
  is_array = false;
  if (!type.empty() && type.back() == ']') {
    const size_t open = type.rfind('[');
    if (open == std::string::npos) return problem = "'" + type + "' has ']' without '['", std::nullopt;
    std::string bound = type.substr(open + 1, type.size() - open - 2);
    const bool bounded = bound.rfind("<=", 0) == 0;
    if (bounded) bound = bound.substr(2);
    if ((bounded || !bound.empty()) && !digits(bound)) return problem = "'" + type + "' has a malformed array size", std::nullopt;
    is_array = true;
    type = type.substr(0, open);
  }
  if (const size_t le = type.find("<="); le != std::string::npos) {
    if (type.substr(0, le) != "string" && type.substr(0, le) != "wstring")
      return problem = "'" + type + "': only strings have a '<=' bound", std::nullopt;
    if (!digits(type.substr(le + 2))) return problem = "'" + type + "' has a malformed string bound", std::nullopt;
    type = type.substr(0, le);
  }
  if (type.empty()) return problem = "a field has an empty type", std::nullopt;
  return type;
}

}  // namespace

std::optional<std::string> ros2msg_problem(const std::string& text) {
  std::set<std::string> defined;
  std::vector<std::pair<int, std::string>> used;  // (line, canonical type)
  std::string package;  // of the section being read
  bool expect_msg_line = false;
  std::istringstream in(text);
  std::string raw;
  int line = 0;
  auto at = [&line](const std::string& what) { return "line " + std::to_string(line) + ": " + what; };
  while (std::getline(in, raw)) {
    ++line;
    std::string s = trim(raw);
    if (s.size() >= 3 && s.find_first_not_of('=') == std::string::npos) {
      expect_msg_line = true;
      continue;
    }
    if (expect_msg_line) {
      if (s.empty()) continue;
      if (s.rfind("MSG:", 0) != 0) return at("expected 'MSG: pkg/Name' after a line of '=', got '" + s + "'");
      const std::string name = trim(s.substr(4));
      const std::string c = canonical(name, "");
      if (c.empty() || c.front() == '/') return at("'" + name + "' is no package/Name");
      if (!defined.insert(c).second) return at(c + " is defined twice");
      package = c.substr(0, c.find('/'));
      expect_msg_line = false;
      continue;
    }
    if (s.empty() || s[0] == '#') continue;
    // type, then the rest of the line
    const size_t space = s.find_first_of(" \t");
    if (space == std::string::npos) return at("'" + s + "' has a type but no name");
    const std::string type = s.substr(0, space);
    std::string rest = trim(s.substr(space));
    bool is_array = false;
    std::string problem;
    const auto base = base_type(type, is_array, problem);
    if (!base) return at(problem);
    const size_t eq = rest.find('=');
    const size_t hash = rest.find('#');
    if (eq != std::string::npos && (hash == std::string::npos || eq < hash)) {  // a constant NAME=value
      const std::string name = trim(rest.substr(0, eq));
      if (!identifier(name)) return at("constant '" + name + "' is no identifier");
      if (!primitives().count(*base) || is_array) return at("constant " + name + " has the non-primitive type '" + type + "'");
      if (trim(rest.substr(eq + 1)).empty()) return at("constant " + name + " has no value");
      continue;
    }
    const std::string name = rest.substr(0, rest.find_first_of(" \t#"));
    if (!identifier(name)) return at("field '" + name + "' is no identifier");
    if (!primitives().count(*base)) {
      const std::string c = canonical(*base, package);
      if (c.empty() || c.front() == '/') return at("'" + *base + "' is no primitive and no package/Name");
      used.emplace_back(line, c);
    }
  }
  if (expect_msg_line) return at("the text ends after a line of '=' without 'MSG: pkg/Name'");
  for (const auto& [l, type] : used)
    if (!defined.count(type))
      return "line " + std::to_string(l) + ": uses " + type + ", which the schema does not define";
  return std::nullopt;
}

}  // namespace conbe::mcap
