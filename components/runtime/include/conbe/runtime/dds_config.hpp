#pragma once
// How a participant finds the others, chosen by config instead of hand-written XML.
//
// A component reads it from `--dds FILE` (YAML), else from the file named by $CONBE_DDS_CONFIG, else
// uses the defaults. Keys (all optional):
//   domain_id: 0..232            (default: $ROS_DOMAIN_ID, else 0)
//   discovery: multicast | peers | server
//   peers: [10.0.0.2, ...]       (discovery: peers) unicast initial peers; multicast stays off
//   server: 10.0.0.1:11811       (discovery: server) a Fast DDS discovery server (id 0);
//                                 $ROS_DISCOVERY_SERVER also selects this mode
//   shared_memory: true          use the SHM transport on one host (UDP always on)
//   interfaces: [10.0.0.2]       restrict UDP to these local addresses (default: all)
//   localhost_only: false        UDP on the loopback interface only (127.0.0.1), plus shared memory:
//                                 nothing leaves this machine, nothing from another host is heard
//                                 (like ROS_LOCALHOST_ONLY; $ROS_LOCALHOST_ONLY=1 sets it too)

#include <string>
#include <vector>

namespace conbe::rt {

enum class Discovery { Multicast, Peers, Server };

struct DdsConfig {
  int domain_id = 0;
  Discovery discovery = Discovery::Multicast;
  std::vector<std::string> peers;       // IPv4 addresses
  std::string server_address;           // IPv4
  int server_port = 11811;
  bool shared_memory = true;
  std::vector<std::string> interfaces;  // IPv4 addresses of local interfaces to use
  bool localhost_only = false;

  /// The defaults, then the environment ($ROS_DOMAIN_ID, $ROS_DISCOVERY_SERVER, $ROS_LOCALHOST_ONLY), then `file`
  /// (or $CONBE_DDS_CONFIG when `file` is empty). Throws ConfigError on a malformed file.
  static DdsConfig load(const std::string& file);
};

}  // namespace conbe::rt
