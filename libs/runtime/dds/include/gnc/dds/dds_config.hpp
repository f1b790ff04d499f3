// Transport configuration of a DDS participant and the QoS built from it.
//
// Default (interfaces and peers empty): nothing leaves the host. The builtin transports are
// off; the participant has a shared-memory transport and a UDPv4 transport whitelisted to
// 127.0.0.1; discovery (metatraffic) is unicast on 127.0.0.1 with initial peers 127.0.0.1 for
// participant ids 0..kMaxInitialPeersRange-1; there is no multicast locator at all.
// Opt-in multi-host: `interfaces` (IPv4 addresses of local interfaces) replace 127.0.0.1 in
// the whitelist and the discovery locators, `peers` (IPv4 addresses) replace the initial peer.
#pragma once

#include <cstdint>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <optional>
#include <string>
#include <vector>

#include "gnc/dds/dds_security.hpp"
#include "gnc/dds/launch_identity.hpp"

namespace gnc::dds {

// Domain ids usable with the UDP port arithmetic (7400 + 250 * domain + offsets < 65536).
inline constexpr int kMaxDomainId = 232;
// Participant ids each initial peer address is probed for (participants per host and domain).
inline constexpr unsigned kMaxInitialPeersRange = 16;
// The shared-memory transport of every participant: messages its port queues, which in Fast DDS
// 2.9 is also the number of buffers its own segment holds (beyond it a sender reuses its oldest
// buffer not yet read, which the reader then drops), and the segment's bytes (16384 messages of
// up to 256 bytes). Both sides bound what a reader that stopped for a moment finds when it goes
// on: 16384 messages are 0.8 s of 20 streams at 1 kHz (Fast DDS's defaults, 512 messages in
// 512 KiB, are 25 ms; docs/recording.md).
inline constexpr std::uint32_t kShmPortQueue = 16384;
inline constexpr std::uint32_t kShmSegmentBytes = 4u << 20;

struct DdsConfig {
  int domain_id = 0;
  std::vector<std::string> interfaces;  // empty: 127.0.0.1 only
  std::vector<std::string> peers;       // empty: 127.0.0.1 only
  double timeout_s = 10.0;              // longest blocking write / flush on shutdown
  std::optional<SecurityFiles> security;  // DDS-Security with this identity; empty: none
  // A member of a launch: announces its identity and admits only samples of the launch's
  // members on their own topics (launch_identity.hpp, DdsBus); unset: admits every sample.
  std::optional<LaunchMembership> launch;
};

// Checks the configuration; throws std::invalid_argument naming the offending key and value.
void validate(const DdsConfig& cfg);

// The participant QoS for cfg (validated). Starts from a default-constructed QoS, so XML
// profiles (FASTRTPS_DEFAULT_PROFILES_FILE, DEFAULT_FASTRTPS_PROFILES.xml) cannot change the
// transports. With cfg.security, the DDS-Security plugins are on (dds_security.hpp).
eprosima::fastdds::dds::DomainParticipantQos participant_qos(const DdsConfig& cfg,
                                                             const std::string& name);

}  // namespace gnc::dds
