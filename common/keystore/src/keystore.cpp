#include "usv/keystore/keystore.hpp"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/rand.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>

#include <ctime>
#include <fstream>
#include <memory>
#include <sstream>

namespace usv::keystore {

namespace fs = std::filesystem;
namespace files = usv::dds::enclave_files;

namespace {

template <class T, void (*Free)(T*)>
struct Deleter {
  void operator()(T* p) const { Free(p); }
};
using BioPtr = std::unique_ptr<BIO, Deleter<BIO, BIO_free_all>>;
using X509Ptr = std::unique_ptr<X509, Deleter<X509, X509_free>>;
using KeyPtr = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY, EVP_PKEY_free>>;
using Pkcs7Ptr = std::unique_ptr<PKCS7, Deleter<PKCS7, PKCS7_free>>;
using ExtPtr = std::unique_ptr<X509_EXTENSION, Deleter<X509_EXTENSION, X509_EXTENSION_free>>;

constexpr int kValidityDays = 3650;  // SROS2's ten years
constexpr const char* kCaName = "usv_keystore_ca";

[[noreturn]] void fail(const std::string& what) {
  const unsigned long e = ERR_get_error();
  ERR_clear_error();
  std::string reason;
  if (e != 0) {
    char buf[256];
    ERR_error_string_n(e, buf, sizeof buf);
    reason = std::string(" (") + buf + ")";
  }
  throw KeystoreError(what + reason);
}

KeyPtr make_key() {
  KeyPtr key(EVP_EC_gen("P-256"));  // SROS2's prime256v1
  if (!key) fail("cannot generate an EC P-256 key");
  return key;
}

void add_extension(X509* cert, X509* issuer, int nid, const char* value) {
  X509V3_CTX ctx;
  X509V3_set_ctx_nodb(&ctx);
  X509V3_set_ctx(&ctx, issuer, cert, nullptr, nullptr, 0);
  ExtPtr ext(X509V3_EXT_conf_nid(nullptr, &ctx, nid, value));
  if (!ext || X509_add_ext(cert, ext.get(), -1) != 1)
    fail(std::string("cannot add extension ") + value);
}

// A certificate for `cn` over `key`, issued by `issuer` (self-signed when null) with
// `issuer_key`.
X509Ptr make_certificate(const std::string& cn, EVP_PKEY* key, X509* issuer, EVP_PKEY* issuer_key) {
  X509Ptr cert(X509_new());
  if (!cert) fail("cannot allocate a certificate");
  uint64_t serial = 0;
  if (RAND_bytes(reinterpret_cast<unsigned char*>(&serial), sizeof serial) != 1)
    fail("no random serial");
  X509_set_version(cert.get(), 2);
  ASN1_INTEGER_set_uint64(X509_get_serialNumber(cert.get()), serial >> 1);
  // An hour of slack for clocks a little behind the one that made the keystore.
  X509_gmtime_adj(X509_getm_notBefore(cert.get()), -3600);
  X509_gmtime_adj(X509_getm_notAfter(cert.get()), 86400L * kValidityDays);
  X509_set_pubkey(cert.get(), key);
  X509_NAME* name = X509_get_subject_name(cert.get());
  X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_ASC,
                             reinterpret_cast<const unsigned char*>(cn.c_str()), -1, -1, 0);
  X509_set_issuer_name(cert.get(), issuer ? X509_get_subject_name(issuer) : name);
  X509* ctx_issuer = issuer ? issuer : cert.get();
  if (issuer) {
    add_extension(cert.get(), ctx_issuer, NID_basic_constraints, "critical,CA:FALSE");
    add_extension(cert.get(), ctx_issuer, NID_key_usage, "critical,digitalSignature,keyAgreement");
  } else {
    add_extension(cert.get(), ctx_issuer, NID_basic_constraints, "critical,CA:TRUE");
    // digitalSignature too: the CA itself signs the governance and permissions documents.
    add_extension(cert.get(), ctx_issuer, NID_key_usage,
                  "critical,digitalSignature,keyCertSign,cRLSign");
  }
  add_extension(cert.get(), ctx_issuer, NID_subject_key_identifier, "hash");
  if (X509_sign(cert.get(), issuer_key, EVP_sha256()) == 0)
    fail("cannot sign the certificate of " + cn);
  return cert;
}

// Whether `file` exists. The error_code overload: a path the file system refuses (a name over
// NAME_MAX, a folder without search permission) is a KeystoreError naming it, not an escaping
// filesystem_error.
bool file_exists(const fs::path& file) {
  std::error_code ec;
  const bool found = fs::exists(file, ec);
  if (ec) throw KeystoreError(file.string() + ": cannot be looked up (" + ec.message() + ")");
  return found;
}

// Only the owner may read a key (or enter private/); a file or folder of another owner left in
// the keystore cannot be changed so, and is an error naming it.
void owner_only(const fs::path& path, fs::perms perms) {
  std::error_code ec;
  fs::permissions(path, perms, fs::perm_options::replace, ec);
  if (ec) {
    throw KeystoreError(path.string() + ": cannot make it private to its owner (" + ec.message() +
                        ")");
  }
}

BioPtr create_file(const fs::path& file, bool secret = false) {
  BioPtr bio(BIO_new_file(file.c_str(), "w"));
  if (!bio) fail(file.string() + ": cannot create");
  if (secret) owner_only(file, fs::perms::owner_read | fs::perms::owner_write);
  return bio;
}

void write_certificate(const fs::path& file, X509* cert) {
  BioPtr bio = create_file(file);
  if (PEM_write_bio_X509(bio.get(), cert) != 1) fail(file.string() + ": cannot write");
}

void write_key(const fs::path& file, EVP_PKEY* key) {
  BioPtr bio = create_file(file, true);
  if (PEM_write_bio_PrivateKey(bio.get(), key, nullptr, nullptr, 0, nullptr, nullptr) != 1) {
    fail(file.string() + ": cannot write");
  }
}

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  if (!out) throw KeystoreError(file.string() + ": cannot write");
}

// `openssl smime -sign -text`: a detached multipart/signed S/MIME document whose content
// carries a text/plain MIME header, the form Fast DDS and SROS2 use.
void write_signed(const fs::path& file, const std::string& text, X509* signer, EVP_PKEY* key) {
  const int flags = PKCS7_DETACHED | PKCS7_TEXT | PKCS7_STREAM;
  BioPtr in(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));
  Pkcs7Ptr p7(PKCS7_sign(signer, key, nullptr, in.get(), flags));
  if (!p7) fail(file.string() + ": cannot sign");
  BioPtr out = create_file(file);
  if (SMIME_write_PKCS7(out.get(), p7.get(), in.get(), flags) != 1)
    fail(file.string() + ": cannot write");
}

X509Ptr read_certificate(const fs::path& file) {
  BioPtr bio(BIO_new_file(file.c_str(), "r"));
  X509Ptr cert(bio ? PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr) : nullptr);
  if (!cert) fail(file.string() + ": not a readable PEM certificate");
  return cert;
}

KeyPtr read_key(const fs::path& file) {
  BioPtr bio(BIO_new_file(file.c_str(), "r"));
  KeyPtr key(bio ? PEM_read_bio_PrivateKey(bio.get(), nullptr, nullptr, nullptr) : nullptr);
  if (!key) fail(file.string() + ": not a readable PEM private key");
  return key;
}

std::string xml_time(std::time_t t) {
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", std::gmtime(&t));
  return buf;
}

constexpr const char* kDomains =
    "        <domains>\n"
    "          <id_range><min>0</min><max>232</max></id_range>\n"
    "        </domains>\n";

void topic_list(std::ostringstream& x, const char* element,
                const std::vector<std::string>& topics) {
  if (topics.empty()) return;
  x << "        <" << element << ">\n          <topics>\n";
  for (const auto& t : topics) x << "            <topic>" << t << "</topic>\n";
  x << "          </topics>\n        </" << element << ">\n";
}

}  // namespace

std::string governance_xml() {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
       "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/"
       "omg_shared_ca_governance.xsd\">\n"
       "  <domain_access_rules>\n"
       "    <domain_rule>\n"
    << kDomains
    << "        <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
       "        <enable_join_access_control>true</enable_join_access_control>\n"
       "        <discovery_protection_kind>ENCRYPT</discovery_protection_kind>\n"
       "        <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>\n"
       "        <rtps_protection_kind>ENCRYPT</rtps_protection_kind>\n"
       "        <topic_access_rules>\n"
       "          <topic_rule>\n"
       "            <topic_expression>*</topic_expression>\n"
       "            <enable_discovery_protection>true</enable_discovery_protection>\n"
       "            <enable_liveliness_protection>true</enable_liveliness_protection>\n"
       "            <enable_read_access_control>true</enable_read_access_control>\n"
       "            <enable_write_access_control>true</enable_write_access_control>\n"
       "            <metadata_protection_kind>ENCRYPT</metadata_protection_kind>\n"
       "            <data_protection_kind>ENCRYPT</data_protection_kind>\n"
       "          </topic_rule>\n"
       "        </topic_access_rules>\n"
       "    </domain_rule>\n"
       "  </domain_access_rules>\n"
       "</dds>\n";
  return x.str();
}

std::string permissions_xml(const usv::dds::EnclavePolicy& policy, const std::string& not_before,
                            const std::string& not_after) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
       "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/"
       "omg_shared_ca_permissions.xsd\">\n"
       "  <permissions>\n"
       "    <grant name=\""
    << policy.enclave << "\">\n      <subject_name>CN=" << policy.enclave
    << "</subject_name>\n      <validity>\n        <not_before>" << not_before
    << "</not_before>\n        <not_after>" << not_after
    << "</not_after>\n      </validity>\n      <allow_rule>\n"
    << kDomains;
  topic_list(x, "publish", policy.publish);
  topic_list(x, "subscribe", policy.subscribe);
  x << "      </allow_rule>\n      <default>DENY</default>\n    </grant>\n  "
       "</permissions>\n</dds>\n";
  return x.str();
}

void create_keystore(const fs::path& dir) {
  if (file_exists(dir / "public" / "ca.cert.pem")) {
    throw KeystoreError(dir.string() + ": already a keystore (public/ca.cert.pem exists)");
  }
  for (const char* sub : {"public", "private", "enclaves"}) {
    std::error_code ec;
    fs::create_directories(dir / sub, ec);
    if (ec) throw KeystoreError((dir / sub).string() + ": cannot create (" + ec.message() + ")");
  }
  owner_only(dir / "private", fs::perms::owner_all);
  const KeyPtr ca_key = make_key();
  const X509Ptr ca = make_certificate(kCaName, ca_key.get(), nullptr, ca_key.get());
  for (const char* name : {"ca", "identity_ca", "permissions_ca"}) {
    write_certificate(dir / "public" / (std::string(name) + ".cert.pem"), ca.get());
    write_key(dir / "private" / (std::string(name) + ".key.pem"), ca_key.get());
  }
  const std::string governance = governance_xml();
  write_text(dir / "enclaves" / "governance.xml", governance);
  write_signed(dir / "enclaves" / "governance.p7s", governance, ca.get(), ca_key.get());
}

void create_enclave(const fs::path& dir, const std::string& enclave) {
  const usv::dds::EnclavePolicy* policy = usv::dds::find_enclave_policy(enclave);
  if (!policy) {
    std::string known;
    for (const auto& p : usv::dds::enclave_policies()) known += " " + p.enclave;
    throw KeystoreError("enclave \"" + enclave + "\": not in the enclave table; known:" + known);
  }
  if (!file_exists(dir / "public" / "ca.cert.pem") ||
      !file_exists(dir / "enclaves" / "governance.p7s")) {
    throw KeystoreError(
        dir.string() +
        ": not a keystore (no public/ca.cert.pem or enclaves/governance.p7s; usv security "
        "create-keystore makes one)");
  }
  const X509Ptr identity_ca = read_certificate(dir / "public" / "identity_ca.cert.pem");
  const KeyPtr identity_key = read_key(dir / "private" / "identity_ca.key.pem");
  const X509Ptr permissions_ca = read_certificate(dir / "public" / "permissions_ca.cert.pem");
  const KeyPtr permissions_key = read_key(dir / "private" / "permissions_ca.key.pem");

  const fs::path out = dir / "enclaves" / enclave.substr(1);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw KeystoreError(out.string() + ": cannot create (" + ec.message() + ")");
  const KeyPtr key = make_key();
  const X509Ptr cert = make_certificate(enclave, key.get(), identity_ca.get(), identity_key.get());
  write_key(out / files::kKey, key.get());
  write_certificate(out / files::kCert, cert.get());
  write_certificate(out / files::kIdentityCa, identity_ca.get());
  write_certificate(out / files::kPermissionsCa, permissions_ca.get());
  fs::copy_file(dir / "enclaves" / "governance.p7s", out / files::kGovernance,
                fs::copy_options::overwrite_existing, ec);
  if (ec)
    throw KeystoreError((out / files::kGovernance).string() + ": cannot write (" + ec.message() +
                        ")");
  const std::time_t now = std::time(nullptr);
  const std::string permissions =
      permissions_xml(*policy, xml_time(now - 86400), xml_time(now + 86400L * kValidityDays));
  write_text(out / "permissions.xml", permissions);
  write_signed(out / files::kPermissions, permissions, permissions_ca.get(), permissions_key.get());
}

}  // namespace usv::keystore
