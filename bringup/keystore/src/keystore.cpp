#include "conbe/keystore/keystore.hpp"

#include "conbe/keystore/documents.hpp"
#include "conbe/keystore/openssl.hpp"
#include "conbe/runtime/config.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

namespace conbe::keystore {
namespace fs = std::filesystem;

namespace {

// The curve Fast DDS's PKI-DH plugin (and SROS2) use for identities.
void generate_key(const std::string& file) {
  openssl({"genpkey", "-algorithm", "EC", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-out", file});
  fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write, fs::perm_options::replace);
}

void write_file(const std::string& file, const std::string& content) {
  std::ofstream out(file);
  out << content;
  if (!out.flush()) throw rt::ConfigError(file + ": cannot write it");
}

/// A random 64-bit serial: two certificates of one CA must not share one.
std::string random_serial() {
  std::random_device rd;
  std::ostringstream hex;
  hex << "0x" << std::hex << ((static_cast<uint64_t>(rd()) << 32 | rd()) & 0x7fffffffffffffffULL);
  return hex.str();
}

void require_file(const std::string& file, const std::string& why) {
  if (!fs::exists(file)) throw rt::ConfigError(file + " does not exist: " + why);
}

}  // namespace

void Keystore::sign(const std::string& xml_file, const std::string& p7s_file) const {
  // S/MIME with a detached signature in text mode, which the builtin access control plugin reads.
  openssl({"smime", "-sign", "-text", "-in", xml_file, "-out", p7s_file, "-signer", path("public/permissions_ca.cert.pem"),
           "-inkey", path("private/permissions_ca.key.pem")});
}

void Keystore::create(int days) const {
  if (fs::exists(path("public/identity_ca.cert.pem")) || fs::exists(path("private/identity_ca.key.pem")))
    throw rt::ConfigError(root_ + " already holds a keystore (public/identity_ca.cert.pem): not overwriting its CAs");
  for (const char* dir : {"public", "private", "enclaves"}) fs::create_directories(path(dir));
  fs::permissions(path("private"), fs::perms::owner_all, fs::perm_options::replace);
  for (const std::string ca : {"identity_ca", "permissions_ca"}) {
    const std::string key = path("private/" + ca + ".key.pem");
    generate_key(key);
    const std::string subject = ca == "identity_ca" ? "/CN=conbe identity CA" : "/CN=conbe permissions CA";
    openssl({"req", "-x509", "-new", "-key", key, "-subj", subject, "-days", std::to_string(days), "-sha256", "-out",
             path("public/" + ca + ".cert.pem")});
  }
  write_file(path("enclaves/governance.xml"), governance_xml());
  sign(path("enclaves/governance.xml"), path("enclaves/governance.p7s"));
}

void Keystore::add_enclave(const std::string& name, const Policy& policy, int days) const {
  const std::string created = "create it with 'conbe-keystore create " + root_ + "'";
  for (const char* file : {"public/identity_ca.cert.pem", "private/identity_ca.key.pem", "public/permissions_ca.cert.pem",
                           "private/permissions_ca.key.pem", "enclaves/governance.p7s"})
    require_file(path(file), created);
  const TopicGrant grant = policy.grant_for(name);  // before anything is written

  const std::string dir = enclave_dir(name);
  fs::create_directories(dir);
  const std::string key = dir + "/key.pem";
  const std::string request = dir + "/cert.csr";
  generate_key(key);
  openssl({"req", "-new", "-key", key, "-subj", "/CN=" + name, "-out", request});
  openssl({"x509", "-req", "-in", request, "-CA", path("public/identity_ca.cert.pem"), "-CAkey",
           path("private/identity_ca.key.pem"), "-set_serial", random_serial(), "-days", std::to_string(days), "-sha256",
           "-out", dir + "/cert.pem"});
  fs::remove(request);
  for (const char* ca : {"identity_ca.cert.pem", "permissions_ca.cert.pem"})
    fs::copy_file(path(std::string("public/") + ca), dir + "/" + ca, fs::copy_options::overwrite_existing);
  fs::copy_file(path("enclaves/governance.p7s"), dir + "/governance.p7s", fs::copy_options::overwrite_existing);

  const auto now = std::chrono::system_clock::now();
  write_file(dir + "/permissions.xml", permissions_xml(name, grant, now, now + std::chrono::hours(24) * days));
  sign(dir + "/permissions.xml", dir + "/permissions.p7s");
}

}  // namespace conbe::keystore
