#include "pki.hpp"

#include <openssl/bio.h>
#include <openssl/bn.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/rand.h>
#include <openssl/x509v3.h>

#include <ctime>
#include <stdexcept>

namespace gnc::security::detail {

namespace {

// The message of `what` plus OpenSSL's queued errors (which are cleared).
[[noreturn]] void fail(const std::string& what) {
  std::string text = what;
  while (const unsigned long e = ERR_get_error()) {
    char buf[256];
    ERR_error_string_n(e, buf, sizeof buf);
    text += std::string(text == what ? ": " : "; ") + buf;
  }
  throw std::runtime_error(text);
}

struct BioFree {
  void operator()(BIO* b) const { BIO_free(b); }
};
using Bio = std::unique_ptr<BIO, BioFree>;

Bio memory_bio() {
  Bio b(BIO_new(BIO_s_mem()));
  if (!b) fail("BIO_new");
  return b;
}

Bio read_bio(const std::string& s) {
  Bio b(BIO_new_mem_buf(s.data(), static_cast<int>(s.size())));
  if (!b) fail("BIO_new_mem_buf");
  return b;
}

std::string bio_text(BIO& b) {
  char* data = nullptr;
  const long n = BIO_get_mem_data(&b, &data);
  return std::string(data, static_cast<std::size_t>(n));
}

EVP_PKEY* mut(const EVP_PKEY& k) { return const_cast<EVP_PKEY*>(&k); }
X509* mut(const X509& c) { return const_cast<X509*>(&c); }

void add_extension(X509& cert, const X509& issuer, int nid, const char* value) {
  X509V3_CTX ctx;
  X509V3_set_ctx_nodb(&ctx);
  X509V3_set_ctx(&ctx, mut(issuer), &cert, nullptr, nullptr, 0);
  X509_EXTENSION* ext = X509V3_EXT_conf_nid(nullptr, &ctx, nid, value);
  if (!ext) fail(std::string("certificate extension ") + OBJ_nid2sn(nid) + " = " + value);
  const int ok = X509_add_ext(&cert, ext, -1);
  X509_EXTENSION_free(ext);
  if (!ok) fail("X509_add_ext");
}

// Version 3, random positive 127-bit serial, subject CN, validity from an hour ago (clock
// differences between hosts) for `days`, the subject's public key.
Cert new_certificate(const EVP_PKEY& subject_key, const std::string& common_name, int days) {
  Cert c(X509_new());
  if (!c || !X509_set_version(c.get(), 2)) fail("X509_new");
  unsigned char serial[16];
  if (RAND_bytes(serial, sizeof serial) != 1) fail("RAND_bytes");
  serial[0] &= 0x7f;
  BIGNUM* bn = BN_bin2bn(serial, sizeof serial, nullptr);
  const bool serial_ok = bn && BN_to_ASN1_INTEGER(bn, X509_get_serialNumber(c.get()));
  BN_free(bn);
  if (!serial_ok) fail("certificate serial");
  if (!X509_gmtime_adj(X509_getm_notBefore(c.get()), -3600) ||
      !X509_time_adj_ex(X509_getm_notAfter(c.get()), days, 0, nullptr))
    fail("certificate validity");
  X509_NAME* name = X509_get_subject_name(c.get());
  if (!X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_UTF8,
                                  reinterpret_cast<const unsigned char*>(common_name.c_str()), -1, -1, 0))
    fail("certificate subject CN=" + common_name);
  if (!X509_set_pubkey(c.get(), mut(subject_key))) fail("X509_set_pubkey");
  return c;
}

}  // namespace

Key new_p256_key() {
  Key k(EVP_PKEY_Q_keygen(nullptr, nullptr, "EC", "P-256"));
  if (!k) fail("ECDSA P-256 key generation");
  return k;
}

Cert new_ca_certificate(const EVP_PKEY& key, const std::string& common_name, int days) {
  Cert c = new_certificate(key, common_name, days);
  if (!X509_set_issuer_name(c.get(), X509_get_subject_name(c.get()))) fail("X509_set_issuer_name");
  add_extension(*c, *c, NID_basic_constraints, "critical,CA:TRUE");
  // digitalSignature: the CA also signs the governance and permissions documents (S/MIME).
  add_extension(*c, *c, NID_key_usage, "critical,digitalSignature,keyCertSign,cRLSign");
  add_extension(*c, *c, NID_subject_key_identifier, "hash");
  if (!X509_sign(c.get(), mut(key), EVP_sha256())) fail("X509_sign (CA)");
  return c;
}

Cert new_leaf_certificate(const EVP_PKEY& subject_key, const std::string& common_name, const X509& ca,
                          const EVP_PKEY& ca_key, int days) {
  Cert c = new_certificate(subject_key, common_name, days);
  if (!X509_set_issuer_name(c.get(), X509_get_subject_name(&ca))) fail("X509_set_issuer_name");
  add_extension(*c, ca, NID_basic_constraints, "critical,CA:FALSE");
  add_extension(*c, ca, NID_key_usage, "critical,digitalSignature,keyAgreement");
  add_extension(*c, ca, NID_subject_key_identifier, "hash");
  add_extension(*c, ca, NID_authority_key_identifier, "keyid:always");
  if (!X509_sign(c.get(), mut(ca_key), EVP_sha256())) fail("X509_sign (" + common_name + ")");
  return c;
}

std::string key_pem(const EVP_PKEY& key) {
  Bio b = memory_bio();
  if (!PEM_write_bio_PrivateKey(b.get(), mut(key), nullptr, nullptr, 0, nullptr, nullptr)) fail("PEM private key");
  return bio_text(*b);
}

std::string cert_pem(const X509& cert) {
  Bio b = memory_bio();
  if (!PEM_write_bio_X509(b.get(), mut(cert))) fail("PEM certificate");
  return bio_text(*b);
}

Key key_from_pem(const std::string& pem, const std::string& what) {
  Bio b = read_bio(pem);
  Key k(PEM_read_bio_PrivateKey(b.get(), nullptr, nullptr, nullptr));
  if (!k) fail(what + ": not a PEM private key");
  return k;
}

Cert cert_from_pem(const std::string& pem, const std::string& what) {
  Bio b = read_bio(pem);
  Cert c(PEM_read_bio_X509(b.get(), nullptr, nullptr, nullptr));
  if (!c) fail(what + ": not a PEM certificate");
  return c;
}

std::string smime_sign(const std::string& text, const X509& signer, const EVP_PKEY& key) {
  const int flags = PKCS7_DETACHED | PKCS7_TEXT | PKCS7_STREAM;
  Bio in = read_bio(text);
  PKCS7* p7 = PKCS7_sign(mut(signer), mut(key), nullptr, in.get(), flags);
  if (!p7) fail("PKCS7_sign");
  Bio out = memory_bio();
  const int ok = SMIME_write_PKCS7(out.get(), p7, in.get(), flags);
  PKCS7_free(p7);
  if (!ok) fail("SMIME_write_PKCS7");
  return bio_text(*out);
}

std::string smime_verify(const std::string& smime, const X509& ca) {
  Bio in = read_bio(smime);
  BIO* content = nullptr;
  PKCS7* p7 = SMIME_read_PKCS7(in.get(), &content);
  Bio content_owner(content);
  if (!p7) fail("not an S/MIME document");
  X509_STORE* store = X509_STORE_new();
  Bio out = memory_bio();
  const bool ok = store && X509_STORE_add_cert(store, mut(ca)) == 1 &&
                  PKCS7_verify(p7, nullptr, store, content, out.get(), PKCS7_TEXT) == 1;
  X509_STORE_free(store);
  PKCS7_free(p7);
  if (!ok) fail("S/MIME signature does not verify against the CA");
  return bio_text(*out);
}

std::string subject_name(const X509& cert) {
  Bio b = memory_bio();
  if (X509_NAME_print_ex(b.get(), X509_get_subject_name(&cert), 0, XN_FLAG_RFC2253) < 0) fail("subject name");
  return bio_text(*b);
}

long long not_after(const X509& cert) {
  std::tm tm{};
  if (!ASN1_TIME_to_tm(X509_get0_notAfter(&cert), &tm)) fail("certificate notAfter");
  return static_cast<long long>(timegm(&tm));
}

}  // namespace gnc::security::detail
