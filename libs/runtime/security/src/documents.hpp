// Internal: the XML documents of DDS-Security's builtin Access-Permissions plugin
// (OMG DDS-Security 1.1, 9.4.1.2 governance and 9.4.1.3 permissions), as Fast DDS 2.9 parses
// them (elements in the schema's order).
#pragma once

#include <string>

#include "gnc/security/keystore.hpp"

namespace gnc::security::detail {

// The governance of the domains: unauthenticated participants refused, join access control,
// discovery and liveliness protected, every topic ("*") access-controlled and encrypted.
std::string governance_xml(const DomainRange& domains);

// The permissions of one grant: `subject` is the certificate's subject ("CN=NAME"), valid
// between the two times (seconds since the epoch), on the domains; default DENY.
std::string permissions_xml(const Grant& g, const std::string& subject, const DomainRange& domains,
                            long long not_before, long long not_after);

}  // namespace gnc::security::detail
