// Internal: the participants of a distributed launch's domain that are not members of it
// (docs/architecture.md). Each node process writes what its bus saw into the launch's private
// folder at exit; the launcher merges the files into summary.json's `foreign_participants` and
// a line of the result table.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gnc/dds/dds_bus.hpp"

namespace gnc::launch::detail {

// DIR/<node>.json: {"foreign": [...], "external": [...]} (the participants admitted to external roles)
void write_peer_report(const std::string& dir, const std::string& node, const std::vector<dds::ForeignParticipant>& seen,
                       const std::vector<dds::ForeignParticipant>& external);

// One entry per foreign participant (by GUID, sorted): guid, name, identity, writes, reads, and
// refused (samples refused per node); [] when no node saw one.
nlohmann::ordered_json merge_peer_reports(const std::string& dir);

// The participants admitted to external roles (by GUID): guid, name, identity ("external
// drag_tracking"), admitted_by (the nodes whose buses admitted it).
nlohmann::ordered_json merge_external_reports(const std::string& dir);

// The result table's lines about them; empty when there are none.
std::string foreign_lines(const nlohmann::ordered_json& foreign, int domain);

}  // namespace gnc::launch::detail
