#include "conbe/keystore/documents.hpp"

#include <ctime>
#include <sstream>

namespace conbe::keystore {
namespace {

constexpr const char* kDomains = "<domains><id_range><min>0</min><max>232</max></id_range></domains>";

/// xs:dateTime in UTC, as the permissions' validity wants it.
std::string utc(std::chrono::system_clock::time_point t) {
  const std::time_t seconds = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&seconds, &tm);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%S", &tm);
  return text;
}

void topic_list(std::ostringstream& out, const char* element, const std::vector<std::string>& topics) {
  // An empty <topics/> would be a rule about nothing; the element is left out instead.
  if (topics.empty()) return;
  out << "        <" << element << "><topics>";
  for (const auto& t : topics) out << "<topic>" << t << "</topic>";
  out << "</topics></" << element << ">\n";
}

}  // namespace

std::string governance_xml() {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd\">\n"
         "  <domain_access_rules>\n    <domain_rule>\n      "
      << kDomains
      << "\n"
         "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
         "      <enable_join_access_control>true</enable_join_access_control>\n"
         "      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>\n"
         "      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>\n"
         "      <rtps_protection_kind>SIGN</rtps_protection_kind>\n"
         "      <topic_access_rules>\n        <topic_rule>\n"
         "          <topic_expression>*</topic_expression>\n"
         "          <enable_discovery_protection>true</enable_discovery_protection>\n"
         "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
         "          <enable_read_access_control>true</enable_read_access_control>\n"
         "          <enable_write_access_control>true</enable_write_access_control>\n"
         "          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>\n"
         "          <data_protection_kind>ENCRYPT</data_protection_kind>\n"
         "        </topic_rule>\n      </topic_access_rules>\n"
         "    </domain_rule>\n  </domain_access_rules>\n</dds>\n";
  return out.str();
}

std::string permissions_xml(const std::string& enclave, const TopicGrant& grant,
                            std::chrono::system_clock::time_point not_before,
                            std::chrono::system_clock::time_point not_after) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd\">\n"
         "  <permissions>\n    <grant name=\"" << enclave << "\">\n"
      << "      <subject_name>CN=" << enclave << "</subject_name>\n"
      << "      <validity><not_before>" << utc(not_before) << "</not_before><not_after>" << utc(not_after)
      << "</not_after></validity>\n"
      << "      <allow_rule>\n        " << kDomains << "\n";
  topic_list(out, "publish", grant.publish);
  topic_list(out, "subscribe", grant.subscribe);
  out << "      </allow_rule>\n      <default>DENY</default>\n    </grant>\n  </permissions>\n</dds>\n";
  return out.str();
}

}  // namespace conbe::keystore
