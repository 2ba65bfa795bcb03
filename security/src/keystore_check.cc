// CheckIdentity: every reason Fast DDS would refuse an identity, found before
// it does (its own messages are generic), each naming the faulty file.
#include <openssl/x509v3.h>

#include <cmath>
#include <stdexcept>

#include "openssl_util.h"
#include "umbra/security/keystore.h"

namespace umbra::security {
namespace fs = std::filesystem;
using namespace internal;

namespace {

struct StoreFree {
  void operator()(X509_STORE* p) const { X509_STORE_free(p); }
};
struct StoreCtxFree {
  void operator()(X509_STORE_CTX* p) const { X509_STORE_CTX_free(p); }
};

std::string Between(const std::string& text, const std::string& open, const std::string& close) {
  const std::size_t a = text.find(open);
  if (a == std::string::npos) return {};
  const std::size_t b = text.find(close, a + open.size());
  return b == std::string::npos ? std::string() : text.substr(a + open.size(), b - a - open.size());
}

// The chain to the CA, with the CRL.
std::string VerifyChain(X509* ca, X509_CRL* crl, X509* cert) {
  std::unique_ptr<X509_STORE, StoreFree> store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  if (crl != nullptr) {
    X509_STORE_add_crl(store.get(), crl);
    X509_STORE_set_flags(store.get(), X509_V_FLAG_CRL_CHECK);
  }
  std::unique_ptr<X509_STORE_CTX, StoreCtxFree> ctx(X509_STORE_CTX_new());
  X509_STORE_CTX_init(ctx.get(), store.get(), cert, nullptr);
  if (X509_verify_cert(ctx.get()) == 1) return {};
  return X509_verify_cert_error_string(X509_STORE_CTX_get_error(ctx.get()));
}

}  // namespace

std::vector<CheckProblem> CheckIdentity(const fs::path& dir, const IdentityName& name,
                                        double valid_for_s) {
  const IdentityFiles files = IdentityFiles::In(dir, name);
  std::vector<CheckProblem> problems;
  const auto problem = [&](const fs::path& file, const std::string& what) {
    problems.push_back({file, what});
  };
  for (const fs::path& file :
       {files.ca_certificate, files.permissions_ca_certificate, files.governance, files.crl,
        files.certificate, files.private_key, files.permissions}) {
    if (!fs::exists(file)) problem(file, "missing");
  }
  if (!problems.empty()) return problems;
  try {
    const Cert ca = ReadCert(files.ca_certificate);
    const Cert permissions_ca = ReadCert(files.permissions_ca_certificate);
    if ((X509_get_key_usage(permissions_ca.get()) & KU_DIGITAL_SIGNATURE) == 0) {
      problem(files.permissions_ca_certificate,
              "the CA lacks keyUsage digitalSignature (Fast DDS's S/MIME check needs it)");
    }
    const Crl crl = ReadCrl(files.crl);
    if (X509_CRL_verify(crl.get(), X509_get0_pubkey(ca.get())) != 1)
      problem(files.crl, "not signed by the CA");
    const Cert cert = ReadCert(files.certificate);
    if (const std::string chain = VerifyChain(ca.get(), crl.get(), cert.get()); !chain.empty()) {
      problem(files.certificate, "does not verify against the CA: " + chain);
    }
    if (SubjectOf(cert.get()) != name.Subject()) {
      problem(files.certificate,
              "subject '" + SubjectOf(cert.get()) + "', expected '" + name.Subject() + "'");
    }
    if (SecondsLeft(cert.get()) < valid_for_s) {
      problem(files.certificate, "expires " + NotAfter(cert.get()) + ", within the " +
                                     std::to_string(std::lround(valid_for_s)) + " s needed");
    }
    const Key key = ReadKey(files.private_key);
    if (X509_check_private_key(cert.get(), key.get()) != 1)
      problem(files.private_key, "does not match " + files.certificate.string());
    if ((fs::status(files.private_key).permissions() &
         (fs::perms::group_all | fs::perms::others_all)) != fs::perms::none) {
      problem(files.private_key, "readable by others (chmod 600)");
    }
    try {
      SmimeVerify(ReadText(files.governance), permissions_ca.get());
    } catch (const std::runtime_error& e) {
      problem(files.governance, e.what());
    }
    try {
      const std::string grant = SmimeVerify(ReadText(files.permissions), permissions_ca.get());
      const std::string subject = Between(grant, "<subject_name>", "</subject_name>");
      if (subject != SubjectOf(cert.get())) {
        problem(files.permissions,
                "grant for '" + subject + "', certificate is '" + SubjectOf(cert.get()) + "'");
      }
      const std::string not_after = Between(grant, "<not_after>", "</not_after>");
      if (not_after != NotAfter(cert.get())) {
        problem(files.permissions,
                "grant ends " + not_after + ", certificate " + NotAfter(cert.get()));
      }
    } catch (const std::runtime_error& e) {
      problem(files.permissions, e.what());
    }
  } catch (const std::runtime_error& e) {
    problem(dir, e.what());
  }
  return problems;
}

}  // namespace umbra::security
