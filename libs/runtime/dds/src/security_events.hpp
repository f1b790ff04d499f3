// Internal: the participants DDS-Security refused in this process. Fast DDS 2.9 reports a
// failed authentication to the participant listener (onParticipantAuthentication), but a
// remote participant whose permissions do not verify only in its log (category SECURITY,
// "Error validating remote permissions for <GUID prefix>|..."): both are collected here. The
// log consumers are installed once per process: Fast DDS's messages go to stderr (stdout
// carries the programs' results) and its SECURITY errors naming a remote GUID to this list.
#pragma once

#include <string>
#include <vector>

#include "gnc/dds/dds_bus.hpp"

namespace gnc::dds::detail {

void install_log_consumers();
void note_refused(const std::string& guid_prefix, const std::string& reason);
// Everything refused so far in this process (the Fast DDS log flushed first), each once.
std::vector<RefusedParticipant> refused_in_process();

}  // namespace gnc::dds::detail
