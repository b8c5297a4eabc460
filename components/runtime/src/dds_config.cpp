#include "conbe/runtime/dds_config.hpp"

#include "conbe/runtime/config.hpp"

#include <arpa/inet.h>

#include <cstdlib>

namespace conbe::rt {
namespace {

bool is_ipv4(const std::string& text) {
  in_addr addr{};
  return inet_pton(AF_INET, text.c_str(), &addr) == 1;
}

void parse_server(const std::string& text, DdsConfig& cfg, const std::string& origin) {
  const auto colon = text.rfind(':');
  cfg.server_address = colon == std::string::npos ? text : text.substr(0, colon);
  if (colon != std::string::npos) {
    try {
      cfg.server_port = std::stoi(text.substr(colon + 1));
    } catch (const std::exception&) {
      throw ConfigError(origin + ": expected ADDRESS:PORT, got '" + text + "'");
    }
  }
  if (!is_ipv4(cfg.server_address)) throw ConfigError(origin + ": expected an IPv4 address, got '" + text + "'");
  cfg.discovery = Discovery::Server;
}

}  // namespace

DdsConfig DdsConfig::load(const std::string& file) {
  DdsConfig cfg;
  if (const char* domain = std::getenv("ROS_DOMAIN_ID"); domain && *domain) {
    try {
      cfg.domain_id = std::stoi(domain);
    } catch (const std::exception&) {
      throw ConfigError(std::string("$ROS_DOMAIN_ID: expected an integer, got '") + domain + "'");
    }
  }
  if (const char* server = std::getenv("ROS_DISCOVERY_SERVER"); server && *server)
    parse_server(server, cfg, "$ROS_DISCOVERY_SERVER");
  if (const char* local = std::getenv("ROS_LOCALHOST_ONLY"); local && *local) {
    const std::string v = local;
    if (v != "0" && v != "1") throw ConfigError("$ROS_LOCALHOST_ONLY: expected 0 or 1, got '" + v + "'");
    cfg.localhost_only = v == "1";
  }

  std::string path = file;
  if (path.empty())
    if (const char* env = std::getenv("CONBE_DDS_CONFIG"); env && *env) path = env;
  if (path.empty()) return cfg;

  const ConfigNode root = ConfigNode::load_file(path);
  if (root.is_null()) return cfg;
  root.expect_only({"domain_id", "discovery", "peers", "server", "shared_memory", "interfaces", "localhost_only"});
  if (root.has("domain_id")) cfg.domain_id = static_cast<int>(root.get_in("domain_id", 0, 232));
  if (root.has("discovery")) {
    const std::string mode = root.get<std::string>("discovery");
    if (mode == "multicast") cfg.discovery = Discovery::Multicast;
    else if (mode == "peers") cfg.discovery = Discovery::Peers;
    else if (mode == "server") cfg.discovery = Discovery::Server;
    else root.child("discovery").fail("expected multicast, peers or server, got '" + mode + "'");
  }
  if (root.has("peers")) {
    cfg.peers.clear();
    for (const auto& p : root.child("peers").elements()) {
      const std::string addr = p.as<std::string>();
      if (!is_ipv4(addr)) p.fail("expected an IPv4 address, got '" + addr + "'");
      cfg.peers.push_back(addr);
    }
  }
  if (root.has("server")) {
    const ConfigNode s = root.child("server");
    try {
      const Discovery keep = cfg.discovery;
      parse_server(s.as<std::string>(), cfg, path);
      if (root.has("discovery")) cfg.discovery = keep;
    } catch (const ConfigError&) {
      s.fail("expected ADDRESS:PORT with an IPv4 address, got '" + s.as<std::string>() + "'");
    }
  }
  if (root.has("shared_memory")) cfg.shared_memory = root.get<bool>("shared_memory");
  if (root.has("interfaces")) {
    for (const auto& p : root.child("interfaces").elements()) {
      const std::string addr = p.as<std::string>();
      if (!is_ipv4(addr)) p.fail("expected an IPv4 address, got '" + addr + "'");
      cfg.interfaces.push_back(addr);
    }
  }
  if (root.has("localhost_only")) cfg.localhost_only = root.get<bool>("localhost_only");
  if (cfg.localhost_only && !cfg.interfaces.empty())
    root.child("interfaces").fail("interfaces and localhost_only exclude each other");
  if (cfg.discovery == Discovery::Peers && cfg.peers.empty()) root.fail("discovery: peers needs a 'peers' list");
  if (cfg.discovery == Discovery::Server && cfg.server_address.empty())
    root.fail("discovery: server needs 'server: ADDRESS:PORT'");
  return cfg;
}

}  // namespace conbe::rt
