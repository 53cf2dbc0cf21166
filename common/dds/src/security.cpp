#include "usv/dds/security.hpp"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "usv/dds/qos.hpp"

namespace usv::dds {

namespace fs = std::filesystem;

namespace {

std::string env_or_empty(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

template <class T, void (*Free)(T*)>
struct Deleter {
  void operator()(T* p) const { Free(p); }
};
using BioPtr = std::unique_ptr<BIO, Deleter<BIO, BIO_free_all>>;
using X509Ptr = std::unique_ptr<X509, Deleter<X509, X509_free>>;
using KeyPtr = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY, EVP_PKEY_free>>;
using Pkcs7Ptr = std::unique_ptr<PKCS7, Deleter<PKCS7, PKCS7_free>>;

// OpenSSL's reason for the last failure, for the end of an error message.
std::string openssl_reason() {
  const unsigned long e = ERR_get_error();
  ERR_clear_error();
  if (e == 0) return "";
  char buf[256];
  ERR_error_string_n(e, buf, sizeof buf);
  return std::string(" (") + buf + ")";
}

BioPtr open_file(const fs::path& file) {
  BioPtr bio(BIO_new_file(file.c_str(), "r"));
  if (!bio) throw SecurityError(file.string() + ": cannot open" + openssl_reason());
  return bio;
}

X509Ptr read_certificate(const fs::path& file) {
  BioPtr bio = open_file(file);
  X509Ptr cert(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!cert)
    throw SecurityError(file.string() + ": not a PEM X.509 certificate" + openssl_reason());
  return cert;
}

KeyPtr read_private_key(const fs::path& file) {
  BioPtr bio = open_file(file);
  KeyPtr key(PEM_read_bio_PrivateKey(bio.get(), nullptr, nullptr, nullptr));
  if (!key) throw SecurityError(file.string() + ": not a PEM private key" + openssl_reason());
  return key;
}

// An S/MIME document signed by `ca` itself, as `openssl smime -sign -signer ca` makes them
// (what Fast DDS's Access-Permissions plugin reads).
void check_signed_by(const fs::path& file, X509* ca, const fs::path& ca_file) {
  BioPtr bio = open_file(file);
  BIO* content = nullptr;
  Pkcs7Ptr p7(SMIME_read_PKCS7(bio.get(), &content));
  BioPtr content_owner(content);
  if (!p7)
    throw SecurityError(file.string() + ": not an S/MIME signed document" + openssl_reason());
  // NOVERIFY: the signer's chain is not checked here, the signer is compared with the CA below.
  if (PKCS7_verify(p7.get(), nullptr, nullptr, content, nullptr, PKCS7_TEXT | PKCS7_NOVERIFY) !=
      1) {
    throw SecurityError(file.string() + ": its S/MIME signature does not verify (altered?)" +
                        openssl_reason());
  }
  STACK_OF(X509)* signers = PKCS7_get0_signers(p7.get(), nullptr, 0);
  const bool by_ca =
      signers && sk_X509_num(signers) == 1 && X509_cmp(sk_X509_value(signers, 0), ca) == 0;
  sk_X509_free(signers);
  if (!by_ca) {
    throw SecurityError(file.string() + ": not signed by the permissions CA " + ca_file.string());
  }
}

// The type of `path`, not_found when it or a folder on the way is missing. The error_code
// overload: a path the file system refuses (a name over NAME_MAX, a folder without search
// permission) is an error naming `what` and the path under either strategy (it is not known
// to be missing), instead of an escaping filesystem_error that names neither.
fs::file_type type_of(const fs::path& path, const std::string& what) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::file_type::none) {
    throw SecurityError(what + ": cannot look up " + path.string() + " (" + ec.message() + ")");
  }
  return status.type();
}

// Every file of the enclave, in the order a reader would look at them.
void check_enclave_files(const fs::path& dir) {
  namespace f = enclave_files;
  for (const char* name :
       {f::kIdentityCa, f::kCert, f::kKey, f::kPermissionsCa, f::kGovernance, f::kPermissions}) {
    std::error_code ec;
    const bool found = fs::exists(dir / name, ec);
    if (ec) {
      throw SecurityError((dir / name).string() + ": cannot be looked up (" + ec.message() + ")");
    }
    if (!found) {
      throw SecurityError((dir / name).string() +
                          ": missing from the enclave (usv security create-enclave writes it)");
    }
  }
  const X509Ptr identity_ca = read_certificate(dir / f::kIdentityCa);
  const X509Ptr cert = read_certificate(dir / f::kCert);
  const KeyPtr key = read_private_key(dir / f::kKey);
  const X509Ptr permissions_ca = read_certificate(dir / f::kPermissionsCa);
  KeyPtr ca_key(X509_get_pubkey(identity_ca.get()));
  if (!ca_key || X509_verify(cert.get(), ca_key.get()) != 1) {
    throw SecurityError((dir / f::kCert).string() + ": not issued by the identity CA " +
                        (dir / f::kIdentityCa).string() + openssl_reason());
  }
  if (X509_check_private_key(cert.get(), key.get()) != 1) {
    throw SecurityError((dir / f::kKey).string() + ": not the key of " + (dir / f::kCert).string() +
                        openssl_reason());
  }
  check_signed_by(dir / f::kGovernance, permissions_ca.get(), dir / f::kPermissionsCa);
  check_signed_by(dir / f::kPermissions, permissions_ca.get(), dir / f::kPermissionsCa);
}

// Enforce: an error; Permissive: a warning, and the participant runs unsecured.
SecurityOutcome missing(const SecuritySettings& settings, const std::string& what,
                        SecurityOutcome out) {
  if (settings.strategy == SecurityStrategy::kEnforce) {
    throw SecurityError(what + " (ROS_SECURITY_STRATEGY=Enforce)");
  }
  std::fprintf(stderr,
               "[WARN] security: %s; running unsecured (ROS_SECURITY_STRATEGY=Permissive)\n",
               what.c_str());
  return out;
}

}  // namespace

SecuritySettings SecuritySettings::from_environment() {
  SecuritySettings s;
  s.enabled = env_or_empty("ROS_SECURITY_ENABLE") == "true";
  s.keystore = env_or_empty("ROS_SECURITY_KEYSTORE");
  s.enclave_override = env_or_empty("ROS_SECURITY_ENCLAVE_OVERRIDE");
  const std::string strategy = env_or_empty("ROS_SECURITY_STRATEGY");
  if (strategy == "Enforce") {
    s.strategy = SecurityStrategy::kEnforce;
  } else if (strategy.empty() || strategy == "Permissive") {
    s.strategy = SecurityStrategy::kPermissive;
  } else {
    throw SecurityError("ROS_SECURITY_STRATEGY=\"" + strategy +
                        "\": expected Enforce or Permissive");
  }
  return s;
}

namespace {
// A graph topic in any vessel's namespace: "rt/usv/cmd" -> "rt/*/cmd" (the permissions'
// topic names are fnmatch patterns), so a fleet (/usv1, /usv2, ...) runs secured with the
// same enclaves. Each enclave still gets only its kinds of topic: no pattern of the chart
// node's matches a cmd topic.
std::string in_any_namespace(const char* topic) {
  const std::string t(topic);
  const std::string prefix = "rt/usv/";
  return t.rfind(prefix, 0) == 0 ? "rt/*/" + t.substr(prefix.size()) : t;
}
}  // namespace

const std::vector<EnclavePolicy>& enclave_policies() {
  // From the app objects in common/graph/src (make_writer / make_reader) and rosout.cpp:
  // every node writes /rosout. A new endpoint in a node needs its topic here.
  const auto ns = in_any_namespace;
  static const std::vector<EnclavePolicy> table = {
      {"/usv/chart_node", "chart", {ns(topics::kChart), topics::kRosout}, {}},
      {"/usv/radar_sim_node",
       "radar_simulator",
       {ns(topics::kState), ns(topics::kRadar), ns(topics::kEpisode), ns(topics::kGoal),
        ns(topics::kFix), topics::kRosout},
       {ns(topics::kChart), ns(topics::kCmd)}},
      {"/usv/planner_node",
       "planner",
       {ns(topics::kCmd), ns(topics::kPlan), ns(topics::kBelief), topics::kRosout},
       {ns(topics::kChart), ns(topics::kState), ns(topics::kRadar)}},
      {"/usv/logger_node",
       "logger",
       {topics::kRosout},
       {topics::kRosout, ns(topics::kEpisode), ns(topics::kChart)}},
      {"/usv/recorder", "usv_bag_recorder", {}, {"*"}},
      {"/usv/player", "usv_bag_player", {"*"}, {}},
  };
  return table;
}

const EnclavePolicy* find_enclave_policy(const std::string& enclave) {
  for (const auto& p : enclave_policies()) {
    if (p.enclave == enclave) return &p;
  }
  return nullptr;
}

std::string default_enclave(const std::string& participant) {
  // A node in a vessel namespace is named "usv3.planner": it takes its kind's enclave, as
  // its permissions' rt/*/NAME patterns cover every namespace.
  const auto dot = participant.rfind('.');
  const std::string kind = dot == std::string::npos ? participant : participant.substr(dot + 1);
  for (const auto& p : enclave_policies()) {
    if (p.participant == participant || p.participant == kind) return p.enclave;
  }
  return "/usv/" + participant;
}

SecurityOutcome add_security_properties(eprosima::fastdds::dds::DomainParticipantQos& qos,
                                        const std::string& enclave,
                                        const SecuritySettings& settings) {
  SecurityOutcome out;
  out.enclave = settings.enclave_override.empty() ? enclave : settings.enclave_override;
  if (!settings.enabled) return out;
  if (settings.keystore.empty()) {
    return missing(settings, "ROS_SECURITY_ENABLE=true but ROS_SECURITY_KEYSTORE is not set", out);
  }
  const fs::path keystore(settings.keystore);
  if (type_of(keystore / "enclaves", "ROS_SECURITY_KEYSTORE=" + keystore.string()) !=
      fs::file_type::directory) {
    return missing(settings,
                   "keystore " + keystore.string() +
                       " not found (no enclaves/ folder; usv security create-keystore makes one)",
                   out);
  }
  if (out.enclave.empty() || out.enclave[0] != '/') {
    throw SecurityError("enclave \"" + out.enclave +
                        "\": expected an absolute path such as /usv/chart_node");
  }
  const fs::path dir = fs::absolute(keystore / "enclaves" / out.enclave.substr(1));
  out.enclave_dir = dir.string();
  if (type_of(dir, "enclave " + out.enclave) != fs::file_type::directory) {
    return missing(settings,
                   "enclave " + out.enclave + " not found: no folder " + dir.string() +
                       " (usv security create-enclave " + keystore.string() + " " + out.enclave +
                       ")",
                   out);
  }
  check_enclave_files(dir);

  namespace f = enclave_files;
  auto file = [&](const char* name) { return "file://" + (dir / name).string(); };
  auto& props = qos.properties().properties();
  props.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", file(f::kIdentityCa));
  props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", file(f::kCert));
  props.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", file(f::kKey));
  props.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  props.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca",
                     file(f::kPermissionsCa));
  props.emplace_back("dds.sec.access.builtin.Access-Permissions.governance", file(f::kGovernance));
  props.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions",
                     file(f::kPermissions));
  props.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  out.secured = true;
  return out;
}

SecurityOutcome add_security_properties(eprosima::fastdds::dds::DomainParticipantQos& qos,
                                        const std::string& enclave) {
  return add_security_properties(qos, enclave, SecuritySettings::from_environment());
}

}  // namespace usv::dds
