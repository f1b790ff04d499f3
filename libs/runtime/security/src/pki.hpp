// Internal: the OpenSSL (libcrypto) operations a keystore needs, with owning handles.
//   key     ECDSA P-256 (prime256v1), PEM (PKCS#8, unencrypted: the file is 0600)
//   CA      self-signed X.509 v3, basicConstraints CA:TRUE, keyUsage keyCertSign + cRLSign
//   leaf    X.509 v3 signed by the CA, CA:FALSE, keyUsage digitalSignature + keyAgreement
//   smime   S/MIME clear-signed text (what `openssl smime -sign -text` writes), signer = CA
// Errors throw std::runtime_error carrying OpenSSL's error queue.
#pragma once

#include <memory>
#include <string>

#include <openssl/evp.h>
#include <openssl/x509.h>

namespace gnc::security::detail {

struct KeyFree {
  void operator()(EVP_PKEY* k) const { EVP_PKEY_free(k); }
};
struct CertFree {
  void operator()(X509* c) const { X509_free(c); }
};
using Key = std::unique_ptr<EVP_PKEY, KeyFree>;
using Cert = std::unique_ptr<X509, CertFree>;

Key new_p256_key();
// Self-signed CA certificate for `key`, subject CN=common_name, valid from now for `days`.
Cert new_ca_certificate(const EVP_PKEY& key, const std::string& common_name, int days);
// Certificate of `subject_key` (subject CN=common_name) signed by the CA.
Cert new_leaf_certificate(const EVP_PKEY& subject_key, const std::string& common_name, const X509& ca,
                          const EVP_PKEY& ca_key, int days);

std::string key_pem(const EVP_PKEY& key);
std::string cert_pem(const X509& cert);
Key key_from_pem(const std::string& pem, const std::string& what);
Cert cert_from_pem(const std::string& pem, const std::string& what);

// S/MIME clear-signed document (multipart/signed, detached PKCS#7, text mode).
std::string smime_sign(const std::string& text, const X509& signer, const EVP_PKEY& key);
// The signed text if `smime` verifies against `ca` (text mode), else throws.
std::string smime_verify(const std::string& smime, const X509& ca);

// The certificate's subject as DDS permissions name it ("CN=environment").
std::string subject_name(const X509& cert);
// notAfter of the certificate, seconds since the epoch.
long long not_after(const X509& cert);

}  // namespace gnc::security::detail
