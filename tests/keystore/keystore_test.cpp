#include "usv/keystore/keystore.hpp"

#include <gtest/gtest.h>

#include <fnmatch.h>

#include <fstream>
#include <sstream>

#include "support/error_of.hpp"
#include "support/temp_dir.hpp"
#include "usv/dds/qos.hpp"
#include "usv/dds/security.hpp"

namespace {

namespace fs = std::filesystem;
using usv::dds::SecurityError;
using usv::dds::SecuritySettings;
using usv::dds::SecurityStrategy;
using usv::testing::error_of;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The text between <element> and </element>, or "".
std::string section(const std::string& xml, const std::string& element) {
  const auto b = xml.find("<" + element + ">");
  const auto e = xml.find("</" + element + ">");
  return b == std::string::npos || e == std::string::npos ? "" : xml.substr(b, e - b);
}

SecuritySettings enforce(const fs::path& keystore) {
  SecuritySettings s;
  s.enabled = true;
  s.keystore = keystore.string();
  s.strategy = SecurityStrategy::kEnforce;
  return s;
}

int security_properties(const eprosima::fastdds::dds::DomainParticipantQos& qos) {
  int n = 0;
  for (const auto& p : qos.properties().properties()) n += p.name().rfind("dds.sec.", 0) == 0;
  return n;
}

std::string property(const eprosima::fastdds::dds::DomainParticipantQos& qos,
                     const std::string& name) {
  for (const auto& p : qos.properties().properties()) {
    if (p.name() == name) return p.value();
  }
  return "";
}

class KeystoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    usv::keystore::create_keystore(ks_);
    usv::keystore::create_enclave(ks_, "/usv/chart_node");
  }
  usv::testing::TempDir tmp_;
  fs::path ks_ = tmp_.path() / "keystore";
  fs::path chart_ = ks_ / "enclaves" / "usv" / "chart_node";
};

TEST(EnclaveTable, ChartNodeMayPublishOnlyTheChartAndItsLogAndSubscribeNothing) {
  const auto* p = usv::dds::find_enclave_policy("/usv/chart_node");
  ASSERT_NE(p, nullptr);
  // The chart of any vessel namespace (rt/*/chart), and nothing else.
  EXPECT_EQ(p->publish, (std::vector<std::string>{"rt/*/chart", "rt/rosout"}));
  EXPECT_TRUE(p->subscribe.empty());
  EXPECT_EQ(usv::dds::default_enclave("chart"), "/usv/chart_node");
  EXPECT_EQ(usv::dds::default_enclave("radar_simulator"), "/usv/radar_sim_node");
  EXPECT_EQ(usv::dds::default_enclave("usv3.planner"), "/usv/planner_node");  // a fleet's vessel
  EXPECT_EQ(usv::dds::default_enclave("usv_bag_recorder"), "/usv/recorder");
}

// By name: the player's "*" (it replays any recorded topic) and the recorder's are patterns.
TEST(EnclaveTable, OnlyThePlannerNamesCommandsToPublishAndOnlyTheSimulatorToRead) {
  // Permissions' topic names are fnmatch patterns (as Fast DDS matches them), so check
  // what they match: the default vessel's and another vessel's command topic. The
  // recorder's and the player's "*" (every topic, by design) are left out.
  auto names = [](const std::vector<std::string>& patterns, const char* topic) {
    for (const auto& p : patterns)
      if (p != "*" && fnmatch(p.c_str(), topic, 0) == 0) return true;
    return false;
  };
  for (const char* cmd : {usv::dds::topics::kCmd, "rt/usv3/cmd"}) {
    for (const auto& p : usv::dds::enclave_policies()) {
      EXPECT_EQ(names(p.publish, cmd), p.enclave == "/usv/planner_node") << p.enclave << " " << cmd;
      EXPECT_EQ(names(p.subscribe, cmd), p.enclave == "/usv/radar_sim_node")
          << p.enclave << " " << cmd;
    }
  }
}

TEST_F(KeystoreTest, LaysTheKeystoreOutAsSros2Does) {
  for (const char* f :
       {"public/ca.cert.pem", "public/identity_ca.cert.pem", "public/permissions_ca.cert.pem",
        "private/ca.key.pem", "enclaves/governance.xml", "enclaves/governance.p7s"}) {
    EXPECT_TRUE(fs::exists(ks_ / f)) << f;
  }
  for (const char* f : {"cert.pem", "key.pem", "identity_ca.cert.pem", "permissions_ca.cert.pem",
                        "governance.p7s", "permissions.xml", "permissions.p7s"}) {
    EXPECT_TRUE(fs::exists(chart_ / f)) << f;
  }
  EXPECT_EQ(fs::status(chart_ / "key.pem").permissions() & fs::perms::others_read, fs::perms::none);
}

TEST_F(KeystoreTest, PermissionsGrantTheChartNodeItsTopicsOnlyAndDenyTheRest) {
  const std::string xml = read(chart_ / "permissions.xml");
  EXPECT_NE(xml.find("<subject_name>CN=/usv/chart_node</subject_name>"), std::string::npos);
  const std::string publish = section(xml, "publish");
  EXPECT_NE(publish.find("<topic>rt/*/chart</topic>"), std::string::npos);
  EXPECT_EQ(publish.find("cmd"), std::string::npos);
  EXPECT_EQ(section(xml, "subscribe"), "");
  EXPECT_NE(xml.find("<default>DENY</default>"), std::string::npos);
  // The signed copy carries the same document.
  EXPECT_NE(read(chart_ / "permissions.p7s").find("<topic>rt/*/chart</topic>"),
            std::string::npos);
}

TEST_F(KeystoreTest, GovernanceEncryptsEverythingAndAdmitsOnlyAuthenticatedParticipants) {
  const std::string xml = read(ks_ / "enclaves" / "governance.xml");
  EXPECT_NE(xml.find("<allow_unauthenticated_participants>false<"), std::string::npos);
  for (const char* kind :
       {"discovery_protection_kind", "liveliness_protection_kind", "rtps_protection_kind",
        "metadata_protection_kind", "data_protection_kind"}) {
    EXPECT_NE(xml.find(std::string("<") + kind + ">ENCRYPT<"), std::string::npos) << kind;
  }
}

TEST_F(KeystoreTest, SecurityPropertiesNameTheBuiltinPluginsAndTheEnclaveFiles) {
  eprosima::fastdds::dds::DomainParticipantQos qos;
  const auto out = usv::dds::add_security_properties(qos, "/usv/chart_node", enforce(ks_));
  EXPECT_TRUE(out.secured);
  EXPECT_EQ(security_properties(qos), 9);
  EXPECT_EQ(property(qos, "dds.sec.auth.plugin"), "builtin.PKI-DH");
  EXPECT_EQ(property(qos, "dds.sec.access.plugin"), "builtin.Access-Permissions");
  EXPECT_EQ(property(qos, "dds.sec.crypto.plugin"), "builtin.AES-GCM-GMAC");
  EXPECT_EQ(property(qos, "dds.sec.access.builtin.Access-Permissions.permissions"),
            "file://" + fs::absolute(chart_ / "permissions.p7s").string());
}

TEST_F(KeystoreTest, EnclaveOverrideWinsOverTheParticipantsEnclave) {
  eprosima::fastdds::dds::DomainParticipantQos qos;
  SecuritySettings s = enforce(ks_);
  s.enclave_override = "/usv/chart_node";
  EXPECT_EQ(usv::dds::add_security_properties(qos, "/usv/planner_node", s).enclave,
            "/usv/chart_node");
}

TEST(Security, DisabledLeavesTheQosUnchanged) {
  eprosima::fastdds::dds::DomainParticipantQos qos;
  SecuritySettings s;
  s.keystore = "/nonexistent";
  EXPECT_FALSE(usv::dds::add_security_properties(qos, "/usv/chart_node", s).secured);
  EXPECT_EQ(security_properties(qos), 0);
}

TEST(Security, EnforceWithAMissingKeystoreIsAnErrorNamingIt) {
  eprosima::fastdds::dds::DomainParticipantQos qos;
  EXPECT_EQ(
      error_of<SecurityError>(
          [&] { usv::dds::add_security_properties(qos, "/usv/chart_node", enforce("/no/ks")); }),
      "keystore /no/ks not found (no enclaves/ folder; usv security create-keystore makes one) "
      "(ROS_SECURITY_STRATEGY=Enforce)");
}

TEST(Security, PermissiveWithAMissingKeystoreRunsUnsecured) {
  eprosima::fastdds::dds::DomainParticipantQos qos;
  SecuritySettings s = enforce("/no/ks");
  s.strategy = SecurityStrategy::kPermissive;
  EXPECT_FALSE(usv::dds::add_security_properties(qos, "/usv/chart_node", s).secured);
  EXPECT_EQ(security_properties(qos), 0);
}

TEST_F(KeystoreTest, EnforceWithAMissingEnclaveNamesItsFolder) {
  eprosima::fastdds::dds::DomainParticipantQos qos;
  const std::string e = error_of<SecurityError>(
      [&] { usv::dds::add_security_properties(qos, "/usv/planner_node", enforce(ks_)); });
  EXPECT_NE(e.find("enclave /usv/planner_node not found: no folder " +
                   fs::absolute(ks_ / "enclaves" / "usv" / "planner_node").string()),
            std::string::npos)
      << e;
}

TEST_F(KeystoreTest, PermissiveWithAMissingEnclaveRunsUnsecured) {
  eprosima::fastdds::dds::DomainParticipantQos qos;
  SecuritySettings s = enforce(ks_);
  s.strategy = SecurityStrategy::kPermissive;
  EXPECT_FALSE(usv::dds::add_security_properties(qos, "/usv/planner_node", s).secured);
}

TEST_F(KeystoreTest, ACorruptCertificateIsAnErrorNamingTheFileEvenWhenPermissive) {
  std::ofstream(chart_ / "cert.pem")
      << "-----BEGIN CERTIFICATE-----\nnot base64\n-----END CERTIFICATE-----\n";
  SecuritySettings s = enforce(ks_);
  s.strategy = SecurityStrategy::kPermissive;
  eprosima::fastdds::dds::DomainParticipantQos qos;
  const std::string e = error_of<SecurityError>(
      [&] { usv::dds::add_security_properties(qos, "/usv/chart_node", s); });
  EXPECT_EQ(
      e.rfind(fs::absolute(chart_ / "cert.pem").string() + ": not a PEM X.509 certificate", 0), 0u)
      << e;
}

TEST_F(KeystoreTest, AlteredPermissionsAreAnErrorNamingTheFile) {
  // The chart node's grant edited to publish /usv/cmd: the signature no longer verifies.
  std::string p7s = read(chart_ / "permissions.p7s");
  const std::string from = "<topic>rt/*/chart</topic>";
  p7s.replace(p7s.find(from), from.size(), "<topic>rt/usv/cmd*</topic>");
  std::ofstream(chart_ / "permissions.p7s", std::ios::binary) << p7s;
  eprosima::fastdds::dds::DomainParticipantQos qos;
  const std::string e = error_of<SecurityError>(
      [&] { usv::dds::add_security_properties(qos, "/usv/chart_node", enforce(ks_)); });
  EXPECT_EQ(e.rfind(fs::absolute(chart_ / "permissions.p7s").string() +
                        ": its S/MIME signature does not verify",
                    0),
            0u)
      << e;
}

TEST_F(KeystoreTest, PermissionsSignedByAnotherCaAreRefused) {
  usv::testing::TempDir other;
  usv::keystore::create_keystore(other.path() / "ks");
  usv::keystore::create_enclave(other.path() / "ks", "/usv/chart_node");
  fs::copy_file(other.path() / "ks/enclaves/usv/chart_node/permissions.p7s",
                chart_ / "permissions.p7s", fs::copy_options::overwrite_existing);
  eprosima::fastdds::dds::DomainParticipantQos qos;
  const std::string e = error_of<SecurityError>(
      [&] { usv::dds::add_security_properties(qos, "/usv/chart_node", enforce(ks_)); });
  EXPECT_NE(e.find("permissions.p7s: not signed by the permissions CA"), std::string::npos) << e;
}

TEST_F(KeystoreTest, ASecondKeystoreInTheSameFolderIsRefused) {
  EXPECT_NE(error_of<usv::keystore::KeystoreError>([&] {
              usv::keystore::create_keystore(ks_);
            }).find("already a keystore"),
            std::string::npos);
}

TEST_F(KeystoreTest, AnEnclaveOutsideTheTableIsRefusedListingTheKnownOnes) {
  const std::string e = error_of<usv::keystore::KeystoreError>(
      [&] { usv::keystore::create_enclave(ks_, "/usv/intruder"); });
  EXPECT_NE(e.find("enclave \"/usv/intruder\": not in the enclave table; known: /usv/chart_node"),
            std::string::npos)
      << e;
}

TEST(Keystore, AnEnclaveInAFolderThatIsNoKeystoreIsRefused) {
  usv::testing::TempDir tmp;
  const std::string e = error_of<usv::keystore::KeystoreError>(
      [&] { usv::keystore::create_enclave(tmp.path(), "/usv/chart_node"); });
  EXPECT_NE(e.find(": not a keystore"), std::string::npos) << e;
}

// std::filesystem::exists threw filesystem_error for a keystore name longer than NAME_MAX
// (255 bytes): `usv security` said neither which file it looked for nor why.
TEST(Keystore, AKeystorePathTooLongForTheFileSystemIsAnErrorNamingIt) {
  usv::testing::TempDir tmp;
  const fs::path ks = tmp.path() / std::string(300, 'k');
  const std::string looked_up =
      (ks / "public" / "ca.cert.pem").string() + ": cannot be looked up (File name too long)";
  EXPECT_EQ(error_of<usv::keystore::KeystoreError>([&] { usv::keystore::create_keystore(ks); }),
            looked_up);
  EXPECT_EQ(error_of<usv::keystore::KeystoreError>(
                [&] { usv::keystore::create_enclave(ks, "/usv/chart_node"); }),
            looked_up);
}

TEST(Keystore, AKeystorePathThroughARegularFileIsAnErrorNamingIt) {
  usv::testing::TempDir tmp;
  const fs::path ks = tmp.write("notes.txt", "not a folder") / "ks";
  EXPECT_EQ(error_of<usv::keystore::KeystoreError>([&] { usv::keystore::create_keystore(ks); }),
            (ks / "public").string() + ": cannot create (Not a directory)");
  EXPECT_NE(error_of<usv::keystore::KeystoreError>([&] {
              usv::keystore::create_enclave(ks, "/usv/chart_node");
            }).find(ks.string() + ": not a keystore"),
            std::string::npos);
}

// std::filesystem::is_directory threw filesystem_error for a keystore (ROS_SECURITY_KEYSTORE)
// or an enclave name longer than NAME_MAX: the node died naming neither. It is an error under
// either strategy, since the file system cannot say that the keystore is missing.
TEST(Security, AKeystorePathTooLongForTheFileSystemIsAnErrorNamingItEvenWhenPermissive) {
  usv::testing::TempDir tmp;
  const fs::path ks = tmp.path() / std::string(300, 'k');
  for (const auto strategy : {SecurityStrategy::kEnforce, SecurityStrategy::kPermissive}) {
    SecuritySettings s = enforce(ks);
    s.strategy = strategy;
    eprosima::fastdds::dds::DomainParticipantQos qos;
    EXPECT_EQ(error_of<SecurityError>(
                  [&] { usv::dds::add_security_properties(qos, "/usv/chart_node", s); }),
              "ROS_SECURITY_KEYSTORE=" + ks.string() + ": cannot look up " +
                  (ks / "enclaves").string() + " (File name too long)");
  }
}

TEST(Security, AKeystorePathThroughARegularFileIsNotFound) {
  usv::testing::TempDir tmp;
  const fs::path ks = tmp.write("notes.txt", "not a folder") / "ks";
  eprosima::fastdds::dds::DomainParticipantQos qos;
  EXPECT_NE(error_of<SecurityError>([&] {
              usv::dds::add_security_properties(qos, "/usv/chart_node", enforce(ks));
            }).find("keystore " + ks.string() + " not found"),
            std::string::npos);
}

TEST_F(KeystoreTest, AnEnclaveNameTooLongForTheFileSystemIsAnErrorNamingIt) {
  SecuritySettings s = enforce(ks_);
  s.enclave_override = "/usv/" + std::string(300, 'e');
  eprosima::fastdds::dds::DomainParticipantQos qos;
  EXPECT_EQ(error_of<SecurityError>(
                [&] { usv::dds::add_security_properties(qos, "/usv/chart_node", s); }),
            "enclave " + s.enclave_override + ": cannot look up " +
                fs::absolute(ks_ / "enclaves" / s.enclave_override.substr(1)).string() +
                " (File name too long)");
}

TEST(Security, AnUnknownStrategyIsAnError) {
  setenv("ROS_SECURITY_STRATEGY", "enforce", 1);
  EXPECT_EQ(error_of<SecurityError>([] { SecuritySettings::from_environment(); }),
            "ROS_SECURITY_STRATEGY=\"enforce\": expected Enforce or Permissive");
  unsetenv("ROS_SECURITY_STRATEGY");
}

}  // namespace
