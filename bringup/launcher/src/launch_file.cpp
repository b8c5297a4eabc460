#include "conbe/launch/launch_file.hpp"

#include <algorithm>
#include <filesystem>
#include <set>

namespace conbe::launch {
namespace {

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& i : items) out += (out.empty() ? "" : ", ") + i;
  return out;
}

/// ${key} -> vars[key] in the text of `node` (a launch file's string); a ${...} left over names
/// nothing this file defines: an error naming file, line and key.
std::string substitute(const rt::ConfigNode& node, const std::map<std::string, std::string>& vars) {
  std::string text = node.as<std::string>();
  std::string out;
  for (size_t pos = 0; pos < text.size();) {
    const size_t open = text.find("${", pos);
    if (open == std::string::npos) {
      out += text.substr(pos);
      break;
    }
    const size_t close = text.find('}', open);
    const std::string key = close == std::string::npos ? "" : text.substr(open + 2, close - open - 2);
    const auto var = vars.find(key);
    if (var == vars.end()) {
      std::vector<std::string> known;
      for (const auto& [name, value] : vars) known.push_back("${" + name + "}");
      node.fail("'" + text.substr(open, close == std::string::npos ? std::string::npos : close - open + 1) +
                "' names nothing of this file (it has " + joined(known) + ")");
    }
    out += text.substr(pos, open - pos) + var->second;
    pos = close + 1;
  }
  return out;
}

std::vector<std::string> strings(const rt::ConfigNode& parent, const std::string& key,
                                 const std::map<std::string, std::string>& vars) {
  std::vector<std::string> out;
  if (!parent.has(key)) return out;
  for (const auto& e : parent.child(key).elements()) out.push_back(substitute(e, vars));
  return out;
}

/// One entry of `arguments:`: a switch (true or false), or {default: V, choices: [...] | {V: text}}.
Argument parse_argument(const rt::ConfigNode& node) {
  Argument a;
  if (!node.is_map()) {
    if (!node.yaml().IsScalar() || (node.as<std::string>() != "true" && node.as<std::string>() != "false"))
      node.fail("expected true or false (a switch), or {default: VALUE, choices: [...]}");
    a.is_switch = true;
    a.value = node.as<std::string>();
    a.choices = {"false", "true"};
    a.text = {{"false", "false"}, {"true", "true"}};
    return a;
  }
  node.expect_only({"default", "choices"});
  a.value = node.get<std::string>("default");
  const rt::ConfigNode choices = node.child("choices");
  if (choices.is_map()) {
    for (const std::string& c : choices.keys()) {
      a.choices.push_back(c);
      a.text[c] = choices.get<std::string>(c);
    }
  } else {
    for (const rt::ConfigNode& c : choices.elements()) {
      a.choices.push_back(c.as<std::string>());
      a.text[a.choices.back()] = a.choices.back();
    }
  }
  if (a.choices.empty()) choices.fail("no choices");
  if (!a.text.count(a.value)) node.child("default").fail("'" + a.value + "' is none of its choices");
  return a;
}

/// A component's `after:`: `all` (every component above it) or a list of components above it.
std::vector<std::string> start_after(const rt::ConfigNode& node, const std::vector<ComponentSpec>& above,
                                     const std::string& name) {
  std::vector<std::string> names;
  if (!node.is_sequence()) {
    if (node.as<std::string>() != "all")
      node.fail("expected all or a list of components above '" + name + "', got '" + node.as<std::string>() + "'");
    for (const auto& c : above) names.push_back(c.name);
    return names;
  }
  for (const auto& element : node.elements()) {
    const std::string other = element.as<std::string>();
    const bool is_above = std::any_of(above.begin(), above.end(), [&](const ComponentSpec& c) { return c.name == other; });
    if (!is_above)
      element.fail("'" + other + "' is no component above '" + name + "' (a component starts after components listed before it)");
    names.push_back(other);
  }
  return names;
}

/// The whole file, with `values` (argument -> value, each one of its choices) in place of the
/// arguments' defaults.
LaunchFile parse(const std::string& path, const std::string& run_dir, const std::map<std::string, std::string>& values) {
  const rt::ConfigNode root = rt::ConfigNode::load_file(path);
  root.expect_only({"stop_timeout_s", "components", "description", "ready", "arguments", "external_topics", "start"});
  const std::string config_dir = std::filesystem::absolute(path).parent_path().lexically_normal().string();
  std::map<std::string, std::string> vars = {{"run_dir", run_dir}, {"config_dir", config_dir}};

  LaunchFile launch;
  launch.path = path;
  launch.run_dir = run_dir;
  if (root.has("stop_timeout_s")) launch.stop_timeout_s = root.get_in("stop_timeout_s", 0.1, 120);
  if (root.has("external_topics"))
    for (const auto& t : root.child("external_topics").elements()) launch.external_topics.push_back(t.as<std::string>());
  auto ready_mode = [](const rt::ConfigNode& node) {
    const std::string mode = node.get<std::string>("ready");
    if (mode != "started" && mode != "notify") node.child("ready").fail("expected started or notify, got '" + mode + "'");
    return mode;
  };
  const std::string default_ready = root.has("ready") ? ready_mode(root) : "started";
  bool in_order = true;
  if (root.has("start")) {
    const std::string start = root.get<std::string>("start");
    if (start != "in-order" && start != "parallel") root.child("start").fail("expected in-order or parallel, got '" + start + "'");
    in_order = start == "in-order";
  }
  if (root.has("arguments"))
    for (const auto& key : root.child("arguments").keys()) {
      const rt::ConfigNode node = root.child("arguments").child(key);
      if (vars.count(key)) node.fail("'" + key + "' is the launcher's own ${" + key + "}: name the argument otherwise");
      Argument a = parse_argument(node);
      if (const auto v = values.find(key); v != values.end()) a.value = v->second;
      vars[key] = a.text.at(a.value);
      launch.arguments[key] = std::move(a);
    }
  std::set<std::string> names;
  for (const auto& c : root.child("components").elements()) {
    c.expect_only({"name", "executable", "params", "args", "overrides", "restart", "max_restarts", "backoff_s",
                   "wait_for_file", "ready_timeout_s", "on_exit", "env", "ready", "if", "interface", "after"});
    ComponentSpec spec;
    spec.name = c.get<std::string>("name");
    if (!names.insert(spec.name).second) c.child("name").fail("component name '" + spec.name + "' used twice");
    spec.executable = c.get<std::string>("executable");
    if (c.has("params")) {
      const std::string p = substitute(c.child("params"), vars);
      spec.params_file = std::filesystem::path(p).is_absolute() ? p : config_dir + "/" + p;
      if (!std::filesystem::exists(spec.params_file))
        c.child("params").fail("parameter file '" + spec.params_file + "' does not exist");
    }
    spec.args = strings(c, "args", vars);
    spec.overrides = strings(c, "overrides", vars);
    for (const auto& o : spec.overrides)
      if (o.find(":=") == std::string::npos) c.child("overrides").fail("expected name:=value, got '" + o + "'");
    if (c.has("restart")) {
      const std::string r = c.get<std::string>("restart");
      if (r == "never") spec.restart = RestartPolicy::Never;
      else if (r == "on-failure") spec.restart = RestartPolicy::OnFailure;
      else if (r == "always") spec.restart = RestartPolicy::Always;
      else c.child("restart").fail("expected never, on-failure or always, got '" + r + "'");
    }
    if (c.has("max_restarts")) spec.max_restarts = static_cast<int>(c.get_in("max_restarts", 0, 1000));
    if (c.has("backoff_s")) spec.backoff_s = c.get_in("backoff_s", 0.0, 60.0);
    spec.ready_file = run_dir + "/" + spec.name + ".ready";
    if ((c.has("ready") ? ready_mode(c) : default_ready) == "notify") spec.wait_for_file = spec.ready_file;
    if (c.has("wait_for_file")) spec.wait_for_file = substitute(c.child("wait_for_file"), vars);
    if (c.has("ready_timeout_s")) spec.ready_timeout_s = c.get_in("ready_timeout_s", 0.1, 600);
    spec.after_previous = in_order && !c.has("after");
    if (c.has("after")) spec.after = start_after(c.child("after"), launch.components, spec.name);
    if (c.has("on_exit")) {
      const std::string e = c.get<std::string>("on_exit");
      if (e == "continue") spec.on_exit = OnExit::Continue;
      else if (e == "shutdown") spec.on_exit = OnExit::Shutdown;
      else c.child("on_exit").fail("expected continue or shutdown, got '" + e + "'");
    }
    if (c.has("env"))
      for (const auto& key : c.child("env").keys()) spec.env[key] = substitute(c.child("env").child(key), vars);
    if (c.has("interface")) {
      if (c.get<std::string>("interface") != "none")
        c.child("interface").fail("expected none (a component that declares no topics); leave it out for a conbe component");
      spec.declares_interface = false;
    }
    if (c.has("if")) {
      spec.condition = c.get<std::string>("if");
      const auto argument = launch.arguments.find(spec.condition);
      if (argument == launch.arguments.end())
        c.child("if").fail("'" + spec.condition + "' is no argument of this file (declare it under arguments:)");
      if (!argument->second.is_switch)
        c.child("if").fail("'" + spec.condition + "' is a value, not a switch (true or false): `if:` takes a switch");
    }
    launch.components.push_back(std::move(spec));
  }
  if (launch.components.empty()) root.child("components").fail("no components to launch");
  return launch;
}

}  // namespace

LaunchFile load_launch_file(const std::string& path, const std::string& run_dir) { return parse(path, run_dir, {}); }

void apply_arguments(LaunchFile& launch, std::vector<std::string>& overrides) {
  std::vector<std::string> rest;
  std::map<std::string, std::string> values;
  for (const auto& o : overrides) {
    const auto pos = o.find(":=");
    const std::string key = pos == std::string::npos ? "" : o.substr(0, pos);
    const auto argument = launch.arguments.find(key);
    if (argument == launch.arguments.end()) {
      rest.push_back(o);
      continue;
    }
    const std::string value = o.substr(pos + 2);
    const Argument& a = argument->second;
    if (!a.text.count(value))
      throw rt::ConfigError("command line: '" + o + "': argument '" + key + "' of " + launch.path + " is " +
                            (a.is_switch ? "true or false" : "one of: " + joined(a.choices)));
    values[key] = value;
  }
  overrides = std::move(rest);
  if (!values.empty()) launch = parse(launch.path, launch.run_dir, values);
  std::vector<ComponentSpec> kept;
  for (auto& c : launch.components) {
    if (c.condition.empty() || launch.arguments.at(c.condition).on()) kept.push_back(std::move(c));
    else launch.left_out.push_back(c.name);
  }
  launch.components = std::move(kept);
}

void apply_overrides(LaunchFile& launch, const std::vector<std::string>& overrides) {
  for (const auto& o : overrides) {
    const auto pos = o.find(":=");
    if (pos == std::string::npos || pos == 0) throw rt::ConfigError("command line: '" + o + "': expected name:=value");
    const std::string key = o.substr(0, pos);
    const std::string value = o.substr(pos + 2);
    bool taken = false;
    if (const auto dot = key.find('.'); dot != std::string::npos) {
      const std::string component = key.substr(0, dot);
      for (auto& c : launch.components)
        if (c.name == component) {
          c.overrides.push_back(key.substr(dot + 1) + ":=" + value);
          taken = true;
        }
      const bool left_out = std::find(launch.left_out.begin(), launch.left_out.end(), component) != launch.left_out.end();
      if (!taken && !left_out) throw rt::ConfigError("command line: '" + o + "': no component named '" + component + "'");
      continue;
    }
    for (auto& c : launch.components) {
      if (c.params_file.empty()) continue;
      const rt::ConfigNode params = rt::ConfigNode::load_file(c.params_file);
      if (params.is_map() && params.yaml()[key]) {
        c.overrides.push_back(o);
        taken = true;
      }
    }
    if (!taken) {
      std::vector<std::string> names;
      for (const auto& [name, argument] : launch.arguments) names.push_back(name);
      const std::string arguments = joined(names);
      throw rt::ConfigError("command line: '" + o + "': no component of " + launch.path + " takes parameter '" + key +
                            "' (use component.key:=value) and it is no argument of it (" +
                            (arguments.empty() ? "it has none" : "arguments: " + arguments) + ")");
    }
  }
}

}  // namespace conbe::launch
