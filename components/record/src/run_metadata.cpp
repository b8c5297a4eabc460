#include "conbe/record/run_metadata.hpp"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace conbe::record {

namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::vector<mcap::Metadata> launch_metadata(const std::string& launch_file) {
  if (launch_file.empty()) return {};
  const std::filesystem::path path = std::filesystem::absolute(launch_file);
  const std::string text = read_text(path);
  std::vector<mcap::Metadata> out;
  out.push_back({"launch", {{"file", path.string()}, {"text", text}}});

  // Each component's parameter file is named relative to the launch file's folder (as conbe-launch
  // resolves it); `${...}` substitutions are conbe-launch's own and are kept as written.
  mcap::Metadata params{"parameters", {}};
  try {
    const YAML::Node root = YAML::Load(text);
    for (const auto& c : root["components"]) {
      const std::string name = c["name"].as<std::string>("?");
      std::string entry;
      if (c["params"]) {
        const std::filesystem::path p = path.parent_path() / c["params"].as<std::string>();
        entry = "# " + p.string() + "\n" + (std::filesystem::exists(p) ? read_text(p) : std::string("# (not found)\n"));
      }
      if (c["overrides"]) {
        entry += "# overrides:";
        for (const auto& o : c["overrides"]) entry += " " + o.as<std::string>();
        entry += "\n";
      }
      if (c["args"]) {
        entry += "# args:";
        for (const auto& a : c["args"]) entry += " " + a.as<std::string>();
        entry += "\n";
      }
      params.metadata[name] = entry.empty() ? "# defaults\n" : entry;
    }
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
  out.push_back(std::move(params));
  return out;
}

mcap::Metadata run_metadata(const std::string& version, uint64_t started_ns) {
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
  return {"conbe", {{"host", host}, {"version", version}, {"started_ns", std::to_string(started_ns)}, {"recorder", "conbe-record"}}};
}

}  // namespace conbe::record
