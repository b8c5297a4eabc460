#pragma once
// The two XML documents of DDS Security's builtin access control (OMG DDS Security 1.1, 9.4.1.2
// and 9.4.1.3), before the permissions CA signs them.

#include "conbe/keystore/policy.hpp"

#include <chrono>
#include <string>

namespace conbe::keystore {

/// Domains 0..232 (every ROS_DOMAIN_ID conbe accepts): unauthenticated participants refused, join
/// access-controlled, discovery and liveliness encrypted, RTPS messages signed, and every topic
/// read- and write-access-controlled with its data and metadata encrypted.
[[nodiscard]] std::string governance_xml();

/// One grant for the certificate subject "CN=<enclave>", valid from `not_before` to `not_after`
/// (UTC), allowing `grant` on domains 0..232 and denying everything else.
[[nodiscard]] std::string permissions_xml(const std::string& enclave, const TopicGrant& grant,
                                          std::chrono::system_clock::time_point not_before,
                                          std::chrono::system_clock::time_point not_after);

}  // namespace conbe::keystore
