#include "gnc/dds/launch_identity.hpp"

#include <openssl/crypto.h>
#include <openssl/evp.h>
#include <openssl/hmac.h>
#include <sys/random.h>

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <map>
#include <sstream>
#include <stdexcept>

namespace gnc::dds {

namespace {

constexpr const char* kMagic = "gnc-launch/1";

std::string hex_of(const std::uint8_t* p, std::size_t n) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (std::size_t i = 0; i < n; ++i) {
    out += digits[p[i] >> 4];
    out += digits[p[i] & 15];
  }
  return out;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string roles_text(const std::set<msg::NodeId>& roles) {
  std::string out;
  for (msg::NodeId r : roles) out += (out.empty() ? "" : ",") + std::string(msg::node_name(r));
  return out;
}

std::optional<std::set<msg::NodeId>> parse_roles(const std::string& text) {
  std::set<msg::NodeId> roles;
  std::istringstream in(text);
  std::string name;
  while (std::getline(in, name, ',')) {
    bool known = false;
    for (int i = 0; i <= static_cast<int>(msg::NodeId::Bridge); ++i)
      if (name == msg::node_name(static_cast<msg::NodeId>(i))) {
        roles.insert(static_cast<msg::NodeId>(i));
        known = true;
      }
    if (!known) return std::nullopt;
  }
  return roles;
}

// The signed part: everything but the MAC, and the GUID it is bound to.
std::string signed_text(const std::string& id, const std::string& process, const std::string& roles,
                        const GuidPrefix& guid) {
  return std::string(kMagic) + ";id=" + id + ";process=" + process + ";roles=" + roles + ";guid=" + guid_text(guid);
}

}  // namespace

LaunchKey LaunchKey::generate() {
  LaunchKey k;
  std::size_t got = 0;
  while (got < k.secret_.size()) {
    const ssize_t n = ::getrandom(k.secret_.data() + got, k.secret_.size() - got, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error(std::string("gnc::dds::LaunchKey: getrandom failed: ") + std::strerror(errno));
    got += static_cast<std::size_t>(n);
  }
  return k;
}

LaunchKey LaunchKey::from_hex(const std::string& hex) {
  LaunchKey k;
  if (hex.size() != 2 * k.secret_.size())
    throw std::invalid_argument(std::string(kLaunchKeyEnv) + " must be " + std::to_string(2 * k.secret_.size()) +
                                " hex digits, got " + std::to_string(hex.size()) + " characters");
  for (std::size_t i = 0; i < k.secret_.size(); ++i) {
    const int hi = hex_digit(hex[2 * i]), lo = hex_digit(hex[2 * i + 1]);
    if (hi < 0 || lo < 0) throw std::invalid_argument(std::string(kLaunchKeyEnv) + " is not hexadecimal");
    k.secret_[i] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  return k;
}

std::optional<LaunchKey> LaunchKey::from_environment() {
  const char* v = std::getenv(kLaunchKeyEnv);
  if (v == nullptr) return std::nullopt;
  return from_hex(v);
}

std::string LaunchKey::hex() const { return hex_of(secret_.data(), secret_.size()); }

std::string LaunchKey::id() const {
  std::uint8_t digest[EVP_MAX_MD_SIZE];
  unsigned int n = 0;
  const std::string text = std::string(kMagic) + " id of " + hex();
  EVP_Digest(text.data(), text.size(), digest, &n, EVP_sha256(), nullptr);
  return hex_of(digest, 8);
}

std::string LaunchKey::mac(const std::string& text) const {
  std::uint8_t out[EVP_MAX_MD_SIZE];
  unsigned int n = 0;
  HMAC(EVP_sha256(), secret_.data(), static_cast<int>(secret_.size()), reinterpret_cast<const unsigned char*>(text.data()),
       text.size(), out, &n);
  return hex_of(out, n);
}

std::string guid_text(const GuidPrefix& guid) {
  std::string out;
  for (std::size_t i = 0; i < guid.size(); i += 2) out += (i ? "." : "") + hex_of(guid.data() + i, 2);
  return out;
}

std::string PeerIdentity::text() const {
  switch (kind) {
    case Kind::Member:
      return "member " + process;
    case Kind::Unverified:
      return "claims to be " + (process.empty() ? std::string("a member") : process) +
             " of this launch, but its MAC does not check";
    case Kind::Other:
      return "identity of another launch (id " + launch_id + ")";
    case Kind::Claimant:
      return "claims the external role " + roles_text(roles) + " of this launch" + (why.empty() ? "" : ": " + why);
    case Kind::External:
      return "external " + roles_text(roles);
    case Kind::None:
      break;
  }
  return "no launch identity";
}

std::vector<std::uint8_t> identity_user_data(const LaunchMembership& m, const GuidPrefix& guid) {
  for (char c : m.process)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'))
      throw std::invalid_argument("gnc::dds::LaunchMembership.process \"" + m.process +
                                  "\": letters, digits, '_' and '-' only");
  const std::string roles = roles_text(m.roles);
  const std::string body = signed_text(m.key.id(), m.process, roles, guid);
  const std::string text =
      std::string(kMagic) + ";id=" + m.key.id() + ";process=" + m.process + ";roles=" + roles + ";mac=" + m.key.mac(body);
  return {text.begin(), text.end()};
}

PeerIdentity read_identity(const LaunchKey& key, const std::vector<std::uint8_t>& user_data, const GuidPrefix& guid) {
  PeerIdentity p;
  const std::string text(user_data.begin(), user_data.end());
  std::istringstream in(text);
  std::string field;
  if (!std::getline(in, field, ';')) return p;
  const bool external = field == kExternalMagic;
  if (field != kMagic && !external) return p;
  std::map<std::string, std::string> f;
  while (std::getline(in, field, ';')) {
    const std::size_t eq = field.find('=');
    if (eq == std::string::npos) return p;
    f[field.substr(0, eq)] = field.substr(eq + 1);
  }
  p.launch_id = f["id"];
  p.process = f["process"];
  p.kind = p.launch_id == key.id() ? PeerIdentity::Kind::Unverified : PeerIdentity::Kind::Other;
  if (p.kind == PeerIdentity::Kind::Other) return p;
  if (external) {
    const std::optional<std::set<msg::NodeId>> roles = parse_roles(f["roles"]);
    if (!roles || roles->empty()) {
      p.kind = PeerIdentity::Kind::None;
      return p;
    }
    p.kind = PeerIdentity::Kind::Claimant;
    p.roles = *roles;
    return p;
  }
  const std::optional<std::set<msg::NodeId>> roles = parse_roles(f["roles"]);
  const std::string expected = key.mac(signed_text(p.launch_id, p.process, f["roles"], guid));
  const std::string& got = f["mac"];
  if (!roles || got.size() != expected.size() || CRYPTO_memcmp(got.data(), expected.data(), got.size()) != 0)
    return p;
  p.kind = PeerIdentity::Kind::Member;
  p.roles = *roles;
  return p;
}

std::string external_user_data(const std::string& launch_id, const std::set<msg::NodeId>& roles) {
  return std::string(kExternalMagic) + ";id=" + launch_id + ";roles=" + roles_text(roles);
}

bool admits(const LaunchMembership& m, const msg::Message& sample, const std::set<msg::NodeId>& sender_roles) {
  bool publisher = false;
  for (msg::NodeId r : m.publishers[sample.index()]) publisher = publisher || sender_roles.count(r) > 0;
  if (!publisher) return false;
  if (const auto* s = std::get_if<msg::NodeStatus>(&sample)) return sender_roles.count(s->node) > 0;
  return true;
}

}  // namespace gnc::dds
