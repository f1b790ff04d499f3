// Keystores: what gnc writes is checked with the openssl command line (an independent
// implementation): certificates chain to the CA, the governance and permissions documents
// verify as S/MIME signed by it and hold exactly the grant; files are 0600, folders 0700; a
// keystore is never written over; an ephemeral keystore is gone with its owner, and a stale one
// (owner killed) is removed by the next launch only when provably ours.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "gnc/security/ephemeral_keystore.hpp"
#include "gnc/security/keystore.hpp"

namespace fs = std::filesystem;
using namespace gnc::security;

namespace {

fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("gnc_keystore_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  return d;
}

// Runs a shell command; returns its exit code and puts stdout+stderr into `out`.
int sh(const std::string& cmd, std::string* out = nullptr) {
  const fs::path o = fs::temp_directory_path() / ("gnc_keystore_test_" + std::to_string(::getpid()) + ".out");
  const int st = std::system((cmd + " >" + o.string() + " 2>&1").c_str());
  if (out) {
    std::ifstream f(o);
    out->assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  }
  fs::remove(o);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

unsigned mode_of(const fs::path& p) {
  struct stat st {};
  ::lstat(p.c_str(), &st);
  return st.st_mode & 0777;
}

KeystoreOptions two_identities() {
  KeystoreOptions o;
  o.grants = {{"alpha", {"gnc/tick"}, {"gnc/bank_command"}}, {"beta", {}, {"gnc/tick", "gnc/imu"}}};
  o.domains = {7, 9};
  return o;
}

}  // namespace

TEST(Keystore, OpensslVerifiesCertificatesAndSignedDocuments) {
  const fs::path d = fresh("verify");
  create_keystore(d, two_identities());
  const std::string ca = (d / "ca.cert.pem").string();
  for (const char* id : {"alpha", "beta"}) {
    const fs::path dir = d / "identities" / id;
    std::string out;
    EXPECT_EQ(sh("openssl verify -CAfile " + ca + " " + (dir / "cert.pem").string(), &out), 0) << out;
    EXPECT_EQ(sh("openssl x509 -noout -subject -in " + (dir / "cert.pem").string(), &out), 0);
    EXPECT_NE(out.find(std::string("CN = ") + id), std::string::npos) << out;
    EXPECT_EQ(sh("openssl pkey -noout -text -in " + (dir / "key.pem").string(), &out), 0);
    EXPECT_NE(out.find("prime256v1"), std::string::npos) << out;  // ECDSA P-256
    EXPECT_EQ(sh("openssl smime -verify -text -CAfile " + ca + " -in " + (dir / "permissions.p7s").string(), &out), 0)
        << out;
    EXPECT_NE(out.find(std::string("<subject_name>CN=") + id + "</subject_name>"), std::string::npos) << out;
    EXPECT_NE(out.find("<id_range><min>7</min><max>9</max></id_range>"), std::string::npos) << out;
  }
  std::string alpha;
  sh("openssl smime -verify -text -CAfile " + ca + " -in " + (d / "identities/alpha/permissions.p7s").string(), &alpha);
  const auto pub = alpha.find("<publish>"), sub = alpha.find("<subscribe>");
  ASSERT_NE(pub, std::string::npos);
  ASSERT_NE(sub, std::string::npos);
  EXPECT_LT(alpha.find("<topic>gnc/tick</topic>", pub), sub);        // published
  EXPECT_GT(alpha.find("<topic>gnc/bank_command</topic>"), sub);     // subscribed only
  EXPECT_NE(alpha.find("<default>DENY</default>"), std::string::npos);
  std::string beta;
  sh("openssl smime -verify -text -CAfile " + ca + " -in " + (d / "identities/beta/permissions.p7s").string(), &beta);
  EXPECT_EQ(beta.find("<publish>"), std::string::npos);  // may write nothing
  std::string gov;
  EXPECT_EQ(sh("openssl smime -verify -text -CAfile " + ca + " -in " + (d / "governance.p7s").string(), &gov), 0) << gov;
  EXPECT_NE(gov.find("<allow_unauthenticated_participants>false</allow_unauthenticated_participants>"),
            std::string::npos);
  EXPECT_NE(gov.find("<data_protection_kind>ENCRYPT</data_protection_kind>"), std::string::npos);

  // Another keystore's CA verifies none of it.
  const fs::path other = fresh("other");
  create_keystore(other, two_identities());
  EXPECT_NE(sh("openssl verify -CAfile " + (other / "ca.cert.pem").string() + " " +
               (d / "identities/alpha/cert.pem").string()),
            0);
  EXPECT_NE(sh("openssl smime -verify -text -CAfile " + (other / "ca.cert.pem").string() + " -in " +
               (d / "governance.p7s").string()),
            0);
  fs::remove_all(d);
  fs::remove_all(other);
}

TEST(Keystore, FilesArePrivateAndTheKeystoreReadsBack) {
  const fs::path d = fresh("modes");
  ::umask(0);  // the modes must not depend on the caller's umask
  create_keystore(d, two_identities());
  ::umask(022);
  EXPECT_EQ(mode_of(d), 0700u);
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(d))
    EXPECT_EQ(mode_of(e.path()), e.is_directory() ? 0700u : 0600u) << e.path();
  EXPECT_TRUE(fs::exists(d / "ca.key.pem"));  // lasting: identities can be added later

  const KeystoreInfo k = read_keystore(d);
  EXPECT_EQ(k.kind, KeystoreKind::Lasting);
  EXPECT_EQ(k.domains.first, 7);
  EXPECT_EQ(k.domains.last, 9);
  ASSERT_NE(k.grant("beta"), nullptr);
  EXPECT_EQ(k.grant("beta")->subscribe, (std::vector<std::string>{"gnc/tick", "gnc/imu"}));
  EXPECT_EQ(k.grant("gamma"), nullptr);
  const gnc::dds::SecurityFiles f = identity_files(d, "alpha");
  EXPECT_EQ(f.certificate, (fs::absolute(d) / "identities/alpha/cert.pem").string());
  EXPECT_THROW(identity_files(d, "gamma"), std::invalid_argument);

  // A key readable by the group is refused, naming the file.
  fs::permissions(d / "identities/beta/key.pem", fs::perms::group_read, fs::perm_options::add);
  try {
    read_keystore(d);
    ADD_FAILURE() << "a group-readable key was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("identities/beta/key.pem: is readable"), std::string::npos) << e.what();
  }
  // Never written over.
  EXPECT_THROW(create_keystore(d, two_identities()), std::invalid_argument);
  EXPECT_THROW(read_keystore(fresh("none")), std::invalid_argument);
  fs::remove_all(d);
}

TEST(Keystore, BadOptionsAreRefused) {
  KeystoreOptions o = two_identities();
  o.grants.push_back({"alpha", {}, {}});
  EXPECT_THROW(create_keystore(fresh("twice"), o), std::invalid_argument);
  o = two_identities();
  o.grants[0].identity = "../escape";
  EXPECT_THROW(create_keystore(fresh("escape"), o), std::invalid_argument);
  o = two_identities();
  o.domains = {5, 300};
  EXPECT_THROW(create_keystore(fresh("domains"), o), std::invalid_argument);
  EXPECT_FALSE(fs::exists(fresh("escape")));
}

TEST(EphemeralKeystore, PrivateWithoutCaKeyAndGoneWithItsOwner) {
  const fs::path parent = fresh("parent");
  fs::create_directories(parent);
  fs::path dir;
  {
    EphemeralKeystore k(two_identities().grants, 42, parent);
    dir = k.dir();
    EXPECT_EQ(dir.parent_path(), parent);
    EXPECT_EQ(mode_of(dir), 0700u);
    EXPECT_FALSE(fs::exists(dir / "ca.key.pem"));  // nobody can mint another identity
    const KeystoreInfo info = read_keystore(dir);
    EXPECT_EQ(info.kind, KeystoreKind::Ephemeral);
    EXPECT_EQ(info.domains.first, 42);
    EXPECT_EQ(info.domains.last, 42);
    EXPECT_TRUE(fs::exists(k.files("beta").permissions));
    // In use: a concurrent launch's clean-up leaves it alone.
    const StaleKeystores s = remove_stale_keystores(parent);
    EXPECT_TRUE(s.removed.empty());
    EXPECT_TRUE(s.kept.empty());
    EXPECT_TRUE(fs::exists(dir));
  }
  EXPECT_FALSE(fs::exists(dir));
  EXPECT_TRUE(fs::is_empty(parent));
  fs::remove_all(parent);
}

// A launcher killed by SIGKILL leaves its keystore; the next clean-up removes it, but never a
// folder that holds anything a keystore does not, nor one of another name.
TEST(EphemeralKeystore, StaleKeystoresOfKilledOwnersAreRemovedWhenProvablyOurs) {
  const fs::path parent = fresh("stale");
  fs::create_directories(parent);
  auto left_by_killed_process = [&parent] {
    const pid_t pid = ::fork();
    if (pid == 0) {
      EphemeralKeystore k({{"alpha", {"gnc/tick"}, {}}}, 3, parent);
      ::raise(SIGKILL);  // no destructor runs
    }
    int st = 0;
    ::waitpid(pid, &st, 0);
    EXPECT_TRUE(WIFSIGNALED(st));
  };
  left_by_killed_process();
  left_by_killed_process();
  std::vector<fs::path> left;
  for (const fs::directory_entry& e : fs::directory_iterator(parent)) left.push_back(e.path());
  ASSERT_EQ(left.size(), 2u);
  std::ofstream(left[1] / "notes.txt") << "not a keystore file\n";
  fs::create_directories(parent / "unrelated");
  std::ofstream(parent / "unrelated" / "gnc-keystore.lock") << "\n";

  const StaleKeystores s = remove_stale_keystores(parent);
  ASSERT_EQ(s.removed.size(), 1u);
  EXPECT_EQ(s.removed[0], left[0]);
  EXPECT_FALSE(fs::exists(left[0]));
  ASSERT_EQ(s.kept.size(), 1u);
  EXPECT_NE(s.kept[0].find("notes.txt is not a keystore file"), std::string::npos) << s.kept[0];
  EXPECT_TRUE(fs::exists(left[1] / "notes.txt"));
  EXPECT_TRUE(fs::exists(left[1] / "identities/alpha/key.pem"));
  EXPECT_TRUE(fs::exists(parent / "unrelated" / "gnc-keystore.lock"));
  fs::remove_all(parent);
}
