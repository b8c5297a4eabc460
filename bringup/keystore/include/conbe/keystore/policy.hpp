#pragma once
// Which enclave may publish and subscribe which DDS topics: bringup/security/policy.yaml, the one
// place the permissions come from (the format is described in that file).

#include <map>
#include <string>
#include <vector>

namespace conbe::keystore {

/// DDS topic names (or fnmatch patterns) one enclave may publish and subscribe.
struct TopicGrant {
  std::vector<std::string> publish;
  std::vector<std::string> subscribe;
};

class Policy {
 public:
  /// Throws conbe::rt::ConfigError naming the file, line and key of a malformed policy.
  static Policy load(const std::string& file);

  /// What `enclave` may do: its own grant plus every_enclave's. Throws ConfigError when the policy
  /// has no such enclave (naming the file and the enclaves it has).
  [[nodiscard]] TopicGrant grant_for(const std::string& enclave) const;
  [[nodiscard]] std::vector<std::string> enclave_names() const;

 private:
  std::string file_;
  TopicGrant every_enclave_;
  std::map<std::string, TopicGrant> enclaves_;
};

}  // namespace conbe::keystore
