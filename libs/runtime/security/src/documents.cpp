#include "documents.hpp"

#include <ctime>
#include <sstream>

namespace gnc::security::detail {

namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string domains_xml(const DomainRange& d, const char* indent) {
  std::ostringstream o;
  o << indent << "<domains>\n";
  if (d.first == d.last)
    o << indent << "  <id>" << d.first << "</id>\n";
  else
    o << indent << "  <id_range><min>" << d.first << "</min><max>" << d.last << "</max></id_range>\n";
  o << indent << "</domains>\n";
  return o.str();
}

std::string utc(long long t) {
  const std::time_t tt = static_cast<std::time_t>(t);
  std::tm tm{};
  gmtime_r(&tt, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

void topics(std::ostringstream& o, const char* element, const std::vector<std::string>& names) {
  if (names.empty()) return;
  o << "        <" << element << ">\n          <topics>\n";
  for (const std::string& t : names) o << "            <topic>" << escape(t) << "</topic>\n";
  o << "          </topics>\n        </" << element << ">\n";
}

}  // namespace

std::string governance_xml(const DomainRange& domains) {
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
       "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd\">\n"
       "  <domain_access_rules>\n"
       "    <domain_rule>\n"
    << domains_xml(domains, "      ")
    << "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
       "      <enable_join_access_control>true</enable_join_access_control>\n"
       "      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>\n"
       "      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>\n"
       "      <rtps_protection_kind>NONE</rtps_protection_kind>\n"
       "      <topic_access_rules>\n"
       "        <topic_rule>\n"
       "          <topic_expression>*</topic_expression>\n"
       "          <enable_discovery_protection>true</enable_discovery_protection>\n"
       "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
       "          <enable_read_access_control>true</enable_read_access_control>\n"
       "          <enable_write_access_control>true</enable_write_access_control>\n"
       "          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>\n"
       "          <data_protection_kind>ENCRYPT</data_protection_kind>\n"
       "        </topic_rule>\n"
       "      </topic_access_rules>\n"
       "    </domain_rule>\n"
       "  </domain_access_rules>\n"
       "</dds>\n";
  return o.str();
}

std::string permissions_xml(const Grant& g, const std::string& subject, const DomainRange& domains,
                            long long not_before, long long not_after) {
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
       "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd\">\n"
       "  <permissions>\n"
       "    <grant name=\""
    << escape(g.identity) << "\">\n"
    << "      <subject_name>" << escape(subject) << "</subject_name>\n"
    << "      <validity>\n"
       "        <not_before>"
    << utc(not_before) << "</not_before>\n        <not_after>" << utc(not_after) << "</not_after>\n"
    << "      </validity>\n"
       "      <allow_rule>\n"
    << domains_xml(domains, "        ");
  topics(o, "publish", g.publish);
  topics(o, "subscribe", g.subscribe);
  o << "      </allow_rule>\n"
       "      <default>DENY</default>\n"
       "    </grant>\n"
       "  </permissions>\n"
       "</dds>\n";
  return o.str();
}

}  // namespace gnc::security::detail
