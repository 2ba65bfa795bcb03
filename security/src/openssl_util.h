// Thin RAII and helpers over OpenSSL 3's C API: keys, certificates, CRLs and
// S/MIME signatures. Every failure throws std::runtime_error with OpenSSL's
// reason and the path or object concerned.
#pragma once

#include <openssl/evp.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace umbra::security::internal {

struct KeyFree {
  void operator()(EVP_PKEY* p) const { EVP_PKEY_free(p); }
};
struct CertFree {
  void operator()(X509* p) const { X509_free(p); }
};
struct CrlFree {
  void operator()(X509_CRL* p) const { X509_CRL_free(p); }
};
using Key = std::unique_ptr<EVP_PKEY, KeyFree>;
using Cert = std::unique_ptr<X509, CertFree>;
using Crl = std::unique_ptr<X509_CRL, CrlFree>;

/// OpenSSL's queued errors as one line (and clears the queue).
std::string OpenSslErrors();

Key NewP256Key();

struct CertificateRequest {
  std::string subject_cn;
  std::uint64_t serial = 1;
  int days = 365;
  bool is_ca = false;
  std::optional<std::int64_t> not_before_unix_s;  ///< nullopt: now
};
/// Signed by `issuer`/`issuer_key`, or self-signed when `issuer` is null.
Cert MakeCertificate(const CertificateRequest& request, EVP_PKEY* key, X509* issuer,
                     EVP_PKEY* issuer_key);
Crl MakeCrl(X509* ca, EVP_PKEY* ca_key, const std::vector<std::uint64_t>& revoked_serials);

/// Clear-signed S/MIME (multipart/signed, text), as `openssl smime -sign -text`.
std::string SmimeSign(const std::string& document, X509* signer, EVP_PKEY* signer_key);
/// The signed content, if `ca` signed it and it was not altered; throws otherwise.
std::string SmimeVerify(const std::string& smime, X509* ca);

void WriteKey(const std::filesystem::path& path, EVP_PKEY* key);  ///< mode 0600
void WriteCert(const std::filesystem::path& path, X509* cert);
void WriteCrl(const std::filesystem::path& path, X509_CRL* crl);
Key ReadKey(const std::filesystem::path& path);
Cert ReadCert(const std::filesystem::path& path);
Crl ReadCrl(const std::filesystem::path& path);
void WriteText(const std::filesystem::path& path, const std::string& text);
std::string ReadText(const std::filesystem::path& path);

std::uint64_t Serial(X509* cert);
/// RFC 2253 form of the subject, e.g. "CN=robot-3,O=Umbra".
std::string SubjectOf(X509* cert);
/// notBefore / notAfter as ISO 8601 UTC ("2026-12-16T03:40:00Z").
std::string NotBefore(X509* cert);
std::string NotAfter(X509* cert);
/// Seconds from now until notAfter (negative when expired) and since notBefore.
double SecondsLeft(X509* cert);
double SecondsSinceStart(X509* cert);

}  // namespace umbra::security::internal
