#pragma once
// A DDS Security keystore in SROS2's layout:
//   KEYSTORE/public/{identity_ca,permissions_ca}.cert.pem     the two CAs' certificates
//   KEYSTORE/private/{identity_ca,permissions_ca}.key.pem     their keys (mode 0600)
//   KEYSTORE/enclaves/governance.{xml,p7s}                    the domain's governance, signed
//   KEYSTORE/enclaves/<name>/{cert.pem,key.pem,identity_ca.cert.pem,permissions_ca.cert.pem,
//                             governance.p7s,permissions.xml,permissions.p7s}
// The identity CA signs each enclave's certificate (authentication), the permissions CA signs the
// governance and each permissions document (access control): two CAs, so that the one that says
// who a participant is need not be the one that says what it may do.

#include "conbe/keystore/policy.hpp"

#include <string>

namespace conbe::keystore {

class Keystore {
 public:
  explicit Keystore(std::string root) : root_(std::move(root)) {}

  /// The two CAs (valid `days`) and the signed governance. Refuses (ConfigError) to overwrite the
  /// CAs of an existing keystore: every enclave signed by them would stop being trusted.
  void create(int days) const;

  /// A key and certificate for `name` (subject CN=<name>) and its permissions from `policy`, both
  /// valid from now for `days`. Replaces an enclave of that name. Throws ConfigError when the
  /// keystore was not created or the policy has no such enclave.
  void add_enclave(const std::string& name, const Policy& policy, int days) const;

  [[nodiscard]] std::string enclave_dir(const std::string& name) const { return root_ + "/enclaves/" + name; }

 private:
  [[nodiscard]] std::string path(const std::string& relative) const { return root_ + "/" + relative; }
  void sign(const std::string& xml_file, const std::string& p7s_file) const;
  std::string root_;
};

}  // namespace conbe::keystore
