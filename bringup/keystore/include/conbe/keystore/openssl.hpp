#pragma once
// The openssl command line (Debian's `openssl` package), run without a shell.

#include <stdexcept>
#include <string>
#include <vector>

namespace conbe::keystore {

/// openssl could not be run, or failed: the message holds the command and what openssl printed.
class OpensslError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Runs `openssl ARGS...`; throws OpensslError unless it exits 0.
void openssl(const std::vector<std::string>& args);

}  // namespace conbe::keystore
