#pragma once
// DDS Security of one participant, chosen as ROS 2 chooses it (docs/security.md):
//   ROS_SECURITY_ENABLE=true           turns it on (unset or false: off)
//   ROS_SECURITY_STRATEGY=Enforce      a component without a complete enclave refuses to start;
//                   |Permissive        (the default, as ROS 2's) it warns and runs unsecured
//   ROS_SECURITY_KEYSTORE=DIR          a keystore of conbe-keystore (SROS2's layout)
// The enclave is --enclave NAME, else the component's name: DIR/enclaves/NAME/ holds its files.
// Internal to the runtime.

#include "conbe/runtime/log.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace conbe::rt::detail {

struct SecurityConfig {
  std::string keystore;
  std::string enclave;
  std::string enclave_dir;  // keystore/enclaves/<enclave>

  /// From the environment; nothing when security is off (or Permissive and the enclave is
  /// incomplete: logged). Throws ConfigError naming the variable or the missing files otherwise.
  static std::optional<SecurityConfig> from_environment(const std::string& enclave, const Logger& log);

  /// The participant properties of Fast DDS's builtin plugins: PKI-DH authentication,
  /// Access-Permissions access control, AES-GCM-GMAC cryptography, on this enclave's files.
  [[nodiscard]] std::vector<std::pair<std::string, std::string>> participant_properties() const;
};

}  // namespace conbe::rt::detail
