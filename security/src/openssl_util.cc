#include "openssl_util.h"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/x509v3.h>
#include <sys/stat.h>

#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace umbra::security::internal {
namespace {

struct BioFree {
  void operator()(BIO* p) const { BIO_free_all(p); }
};
using Bio = std::unique_ptr<BIO, BioFree>;
struct Pkcs7Free {
  void operator()(PKCS7* p) const { PKCS7_free(p); }
};
struct StoreFree {
  void operator()(X509_STORE* p) const { X509_STORE_free(p); }
};

[[noreturn]] void Fail(const std::string& what) {
  throw std::runtime_error(what + ": " + OpenSslErrors());
}

template <typename T>
T* Check(T* p, const std::string& what) {
  if (p == nullptr) Fail(what);
  return p;
}
void Check(int ok, const std::string& what) {
  if (ok <= 0) Fail(what);
}

Bio MemoryBio(const std::string& text) {
  return Bio(Check(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())), "BIO_new_mem_buf"));
}
std::string Drain(BIO* bio) {
  char* data = nullptr;
  const long size = BIO_get_mem_data(bio, &data);
  return std::string(data, static_cast<std::size_t>(size));
}

void AddExtension(X509* cert, X509* issuer, int nid, const char* value) {
  X509V3_CTX ctx;
  X509V3_set_ctx_nodb(&ctx);
  X509V3_set_ctx(&ctx, issuer, cert, nullptr, nullptr, 0);
  X509_EXTENSION* ext =
      Check(X509V3_EXT_conf_nid(nullptr, &ctx, nid, value), std::string("extension ") + value);
  const int ok = X509_add_ext(cert, ext, -1);
  X509_EXTENSION_free(ext);
  Check(ok, "X509_add_ext");
}

std::string Iso8601(const ASN1_TIME* time) {
  std::tm tm{};
  Check(ASN1_TIME_to_tm(time, &tm), "ASN1_TIME_to_tm");
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

double SecondsFromNow(const ASN1_TIME* time) {
  int days = 0, seconds = 0;
  Check(ASN1_TIME_diff(&days, &seconds, nullptr, time), "ASN1_TIME_diff");
  return 86400.0 * days + seconds;
}

template <typename T, typename Reader>
T* ReadPem(const std::filesystem::path& path, Reader reader, const char* what) {
  FILE* file = std::fopen(path.c_str(), "r");
  if (file == nullptr) throw std::runtime_error("cannot open " + path.string());
  T* object = reader(file, nullptr, nullptr, nullptr);
  std::fclose(file);
  if (object == nullptr) Fail(path.string() + " is not a PEM " + what);
  return object;
}

template <typename Writer>
void WritePem(const std::filesystem::path& path, mode_t mode, Writer writer) {
  const mode_t old = umask(mode == 0600 ? 077 : 022);
  FILE* file = std::fopen(path.c_str(), "w");
  umask(old);
  if (file == nullptr) throw std::runtime_error("cannot write " + path.string());
  const int ok = writer(file);
  std::fclose(file);
  ::chmod(path.c_str(), mode);
  Check(ok, "writing " + path.string());
}

}  // namespace

std::string OpenSslErrors() {
  std::string out;
  for (unsigned long e = ERR_get_error(); e != 0; e = ERR_get_error()) {
    char text[256];
    ERR_error_string_n(e, text, sizeof text);
    out += out.empty() ? text : std::string("; ") + text;
  }
  return out.empty() ? "no OpenSSL error recorded" : out;
}

Key NewP256Key() {
  return Key(Check(EVP_PKEY_Q_keygen(nullptr, nullptr, "EC", "P-256"), "P-256 key generation"));
}

Cert MakeCertificate(const CertificateRequest& request, EVP_PKEY* key, X509* issuer,
                     EVP_PKEY* issuer_key) {
  Cert cert(Check(X509_new(), "X509_new"));
  Check(X509_set_version(cert.get(), 2), "X509_set_version");
  Check(ASN1_INTEGER_set_uint64(X509_get_serialNumber(cert.get()), request.serial), "serial");
  const std::time_t from = request.not_before_unix_s
                               ? static_cast<std::time_t>(*request.not_before_unix_s)
                               : std::time(nullptr);
  Check(ASN1_TIME_adj(X509_getm_notBefore(cert.get()), from, 0, 0) != nullptr, "notBefore");
  Check(ASN1_TIME_adj(X509_getm_notAfter(cert.get()), from, request.days, 0) != nullptr,
        "notAfter");
  Check(X509_set_pubkey(cert.get(), key), "X509_set_pubkey");
  X509_NAME* name = X509_get_subject_name(cert.get());
  const auto* org = reinterpret_cast<const unsigned char*>("Umbra");
  const auto* cn = reinterpret_cast<const unsigned char*>(request.subject_cn.c_str());
  Check(X509_NAME_add_entry_by_txt(name, "O", MBSTRING_ASC, org, -1, -1, 0), "subject O");
  Check(X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_ASC, cn, -1, -1, 0), "subject CN");
  X509* signer = issuer != nullptr ? issuer : cert.get();
  Check(X509_set_issuer_name(cert.get(), X509_get_subject_name(signer)), "issuer");
  if (request.is_ca) {
    AddExtension(cert.get(), signer, NID_basic_constraints, "critical,CA:TRUE");
    // digitalSignature too: Fast DDS's S/MIME check needs it on the CA.
    AddExtension(cert.get(), signer, NID_key_usage,
                 "critical,keyCertSign,cRLSign,digitalSignature");
  } else {
    AddExtension(cert.get(), signer, NID_basic_constraints, "critical,CA:FALSE");
    AddExtension(cert.get(), signer, NID_key_usage, "critical,digitalSignature,keyAgreement");
  }
  AddExtension(cert.get(), signer, NID_subject_key_identifier, "hash");
  AddExtension(cert.get(), signer, NID_authority_key_identifier, "keyid:always");
  Check(X509_sign(cert.get(), issuer_key != nullptr ? issuer_key : key, EVP_sha256()), "X509_sign");
  return cert;
}

Crl MakeCrl(X509* ca, EVP_PKEY* ca_key, const std::vector<std::uint64_t>& revoked_serials) {
  Crl crl(Check(X509_CRL_new(), "X509_CRL_new"));
  Check(X509_CRL_set_version(crl.get(), 1), "CRL version");
  Check(X509_CRL_set_issuer_name(crl.get(), X509_get_subject_name(ca)), "CRL issuer");
  std::unique_ptr<ASN1_TIME, decltype(&ASN1_TIME_free)> now(X509_gmtime_adj(nullptr, 0),
                                                            ASN1_TIME_free);
  std::unique_ptr<ASN1_TIME, decltype(&ASN1_TIME_free)> next(
      X509_gmtime_adj(nullptr, 86400L * 3650), ASN1_TIME_free);
  Check(X509_CRL_set1_lastUpdate(crl.get(), now.get()), "CRL lastUpdate");
  Check(X509_CRL_set1_nextUpdate(crl.get(), next.get()), "CRL nextUpdate");
  for (std::uint64_t serial : revoked_serials) {
    X509_REVOKED* entry = Check(X509_REVOKED_new(), "X509_REVOKED_new");
    ASN1_INTEGER* number = ASN1_INTEGER_new();
    ASN1_INTEGER_set_uint64(number, serial);
    X509_REVOKED_set_serialNumber(entry, number);
    X509_REVOKED_set_revocationDate(entry, now.get());
    ASN1_INTEGER_free(number);
    Check(X509_CRL_add0_revoked(crl.get(), entry), "X509_CRL_add0_revoked");
  }
  Check(X509_CRL_sort(crl.get()), "X509_CRL_sort");
  Check(X509_CRL_sign(crl.get(), ca_key, EVP_sha256()), "X509_CRL_sign");
  return crl;
}

std::string SmimeSign(const std::string& document, X509* signer, EVP_PKEY* signer_key) {
  const int flags = PKCS7_DETACHED | PKCS7_TEXT | PKCS7_STREAM;
  Bio content = MemoryBio(document);
  std::unique_ptr<PKCS7, Pkcs7Free> p7(
      Check(PKCS7_sign(signer, signer_key, nullptr, content.get(), flags), "PKCS7_sign"));
  Bio out(Check(BIO_new(BIO_s_mem()), "BIO_new"));
  Bio again = MemoryBio(document);  // streaming signs while writing: read the content again
  Check(SMIME_write_PKCS7(out.get(), p7.get(), again.get(), flags), "SMIME_write_PKCS7");
  return Drain(out.get());
}

std::string SmimeVerify(const std::string& smime, X509* ca) {
  Bio in = MemoryBio(smime);
  BIO* detached = nullptr;
  std::unique_ptr<PKCS7, Pkcs7Free> p7(SMIME_read_PKCS7(in.get(), &detached));
  Bio content(detached);
  if (!p7) Fail("not an S/MIME document");
  std::unique_ptr<X509_STORE, StoreFree> store(Check(X509_STORE_new(), "X509_STORE_new"));
  Check(X509_STORE_add_cert(store.get(), ca), "X509_STORE_add_cert");
  Bio out(Check(BIO_new(BIO_s_mem()), "BIO_new"));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content.get(), out.get(), PKCS7_TEXT) != 1) {
    Fail("signature does not verify against the CA");
  }
  return Drain(out.get());
}

void WriteKey(const std::filesystem::path& path, EVP_PKEY* key) {
  WritePem(path, 0600, [&](FILE* f) {
    return PEM_write_PrivateKey(f, key, nullptr, nullptr, 0, nullptr, nullptr);
  });
}
void WriteCert(const std::filesystem::path& path, X509* cert) {
  WritePem(path, 0644, [&](FILE* f) { return PEM_write_X509(f, cert); });
}
void WriteCrl(const std::filesystem::path& path, X509_CRL* crl) {
  WritePem(path, 0644, [&](FILE* f) { return PEM_write_X509_CRL(f, crl); });
}
Key ReadKey(const std::filesystem::path& path) {
  return Key(ReadPem<EVP_PKEY>(path, PEM_read_PrivateKey, "private key"));
}
Cert ReadCert(const std::filesystem::path& path) {
  return Cert(ReadPem<X509>(path, PEM_read_X509, "certificate"));
}
Crl ReadCrl(const std::filesystem::path& path) {
  return Crl(ReadPem<X509_CRL>(path, PEM_read_X509_CRL, "CRL"));
}

void WriteText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}
std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::uint64_t Serial(X509* cert) {
  std::uint64_t serial = 0;
  Check(ASN1_INTEGER_get_uint64(&serial, X509_get0_serialNumber(cert)), "serial");
  return serial;
}
std::string SubjectOf(X509* cert) {
  Bio out(Check(BIO_new(BIO_s_mem()), "BIO_new"));
  X509_NAME_print_ex(out.get(), X509_get_subject_name(cert), 0, XN_FLAG_RFC2253);
  return Drain(out.get());
}
std::string NotBefore(X509* cert) { return Iso8601(X509_get0_notBefore(cert)); }
std::string NotAfter(X509* cert) { return Iso8601(X509_get0_notAfter(cert)); }
double SecondsLeft(X509* cert) { return SecondsFromNow(X509_get0_notAfter(cert)); }
double SecondsSinceStart(X509* cert) { return -SecondsFromNow(X509_get0_notBefore(cert)); }

}  // namespace umbra::security::internal
