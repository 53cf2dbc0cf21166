#pragma once
// SROS2-style keystores for DDS Security, made with OpenSSL's libcrypto (what
// `ros2 security create_keystore` / `create_enclave` do with the openssl CLI):
//
//   DIR/public/ca.cert.pem                    the CA (identity and permissions CA in one,
//   DIR/public/{identity,permissions}_ca.cert.pem   as SROS2 makes it; copies)
//   DIR/private/ca.key.pem                    its key (mode 0600), and the same two copies
//   DIR/enclaves/governance.xml, .p7s         the governance, S/MIME signed by the CA
//   DIR/enclaves/<enclave>/                   per enclave: cert.pem, key.pem (ECDSA P-256,
//                                             CN=<enclave>), identity_ca.cert.pem,
//                                             permissions_ca.cert.pem, governance.p7s,
//                                             permissions.xml, permissions.p7s
//
// The governance encrypts everything (RTPS messages, discovery, liveliness, metadata and
// data of every topic) and admits only authenticated participants. An enclave's
// permissions come from usv::dds::enclave_policies(): it may publish and subscribe its
// own topics and nothing else (default DENY), on domains 0-232.
#include <filesystem>
#include <stdexcept>
#include <string>

#include "usv/dds/security.hpp"

namespace usv::keystore {

class KeystoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Creates the CA and governance in `dir` (created if missing). Refuses a folder that
// already holds a keystore (a new CA would orphan its enclaves).
void create_keystore(const std::filesystem::path& dir);

// Creates (or re-creates) the enclave `enclave` ("/usv/chart_node") in the keystore `dir`.
// Throws KeystoreError when `dir` is no keystore or the enclave is not in the table.
void create_enclave(const std::filesystem::path& dir, const std::string& enclave);

// The documents, as written to the files (exposed for tests).
std::string governance_xml();
std::string permissions_xml(const usv::dds::EnclavePolicy& policy, const std::string& not_before,
                            const std::string& not_after);

}  // namespace usv::keystore
