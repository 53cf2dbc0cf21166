#pragma once
// DDS Security the SROS2 way: participant properties for this process's enclave.
//
// The environment decides, as it does for ROS 2 nodes:
//   ROS_SECURITY_ENABLE=true            security on (any other value, or unset: off)
//   ROS_SECURITY_KEYSTORE=DIR           the keystore (`usv security create-keystore DIR`)
//   ROS_SECURITY_STRATEGY=Enforce       a missing keystore or enclave is an error; anything
//                                       else (ROS 2's default, Permissive) runs unsecured with
//                                       a warning
//   ROS_SECURITY_ENCLAVE_OVERRIDE=/x/y  the enclave for every participant of the process
// An enclave is a folder DIR/enclaves/<enclave path> holding what SROS2 puts there:
// identity_ca.cert.pem, cert.pem, key.pem, permissions_ca.cert.pem, governance.p7s,
// permissions.p7s. With them the participant runs Fast DDS's builtin plugins: PKI-DH
// authentication, Access-Permissions (signed governance and permissions), AES-GCM-GMAC.
//
// The enclave table below is the one place that says which topics each of our
// participants publishes and subscribes; `usv security create-enclave` writes its
// permissions from it.
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace usv::dds {

class SecurityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class SecurityStrategy { kPermissive, kEnforce };

struct SecuritySettings {
  bool enabled = false;
  std::string keystore;  // ROS_SECURITY_KEYSTORE
  SecurityStrategy strategy = SecurityStrategy::kPermissive;
  std::string enclave_override;  // ROS_SECURITY_ENCLAVE_OVERRIDE

  // Reads the ROS_SECURITY_* variables. Throws SecurityError on a strategy other than
  // Enforce or Permissive (a typo must not silently weaken security).
  static SecuritySettings from_environment();
};

// Who may publish and subscribe what (DDS topic names, fnmatch patterns as in the
// permissions XML). `participant` is the DdsNode name that gets this enclave by default.
struct EnclavePolicy {
  std::string enclave;      // "/usv/chart_node"
  std::string participant;  // "chart"
  std::vector<std::string> publish;
  std::vector<std::string> subscribe;
};

// The table: the four nodes (topics as their app objects create them), the recorder
// (subscribes to everything) and the player (publishes anything it finds in a file).
const std::vector<EnclavePolicy>& enclave_policies();
// The entry for `enclave`, or nullptr.
const EnclavePolicy* find_enclave_policy(const std::string& enclave);
// The enclave of a participant named `participant` ("chart" -> "/usv/chart_node"), or
// "/usv/<participant>" for a name outside the table.
std::string default_enclave(const std::string& participant);

// What add_security_properties did.
struct SecurityOutcome {
  bool secured = false;
  std::string enclave;      // the enclave used (or looked for)
  std::string enclave_dir;  // its folder
};

// Adds the builtin plugins' properties for `enclave` (or ROS_SECURITY_ENCLAVE_OVERRIDE) to
// `qos` when `settings` enable security. Checks every file first, so a problem is named by
// its file: a certificate or key that is not PEM, a cert not issued by the identity CA or
// not matching its key, a governance or permissions document that is not S/MIME signed by
// the permissions CA. Throws SecurityError for those, for a keystore or enclave path the file
// system cannot look up (a name over NAME_MAX, a folder without search permission), and for a
// missing keystore or enclave under Enforce; under Permissive a missing one is a warning on
// stderr and `qos` stays as it was.
SecurityOutcome add_security_properties(eprosima::fastdds::dds::DomainParticipantQos& qos,
                                        const std::string& enclave,
                                        const SecuritySettings& settings);
// The same with the settings of the environment.
SecurityOutcome add_security_properties(eprosima::fastdds::dds::DomainParticipantQos& qos,
                                        const std::string& enclave);

// The file names inside an enclave folder, as SROS2 lays them out.
namespace enclave_files {
constexpr const char* kIdentityCa = "identity_ca.cert.pem";
constexpr const char* kCert = "cert.pem";
constexpr const char* kKey = "key.pem";
constexpr const char* kPermissionsCa = "permissions_ca.cert.pem";
constexpr const char* kGovernance = "governance.p7s";
constexpr const char* kPermissions = "permissions.p7s";
}  // namespace enclave_files

}  // namespace usv::dds
