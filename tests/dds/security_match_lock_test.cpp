// The lock that stands in for Fast DDS 2.9's SecurityManager::match_builtin_endpoints and
// match_builtin_key_exchange_endpoints (common/dds/src/fastdds_security_match_lock.cpp): the
// library's calls must reach it, and it must hand them on, so that secured participants still
// authenticate each other and match through it.
#include "usv/dds/security_match_lock.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <thread>

#include "plt_check.hpp"
#include "support/temp_dir.hpp"
#include "support/test_domain.hpp"
#include "usv/dds/qos.hpp"
#include "usv/dds/security.hpp"
#include "usv/keystore/keystore.hpp"

namespace {

namespace fdds = eprosima::fastdds::dds;

constexpr const char* kMatch = usv::dds::kSecurityMatchSymbol;
constexpr const char* kMatchKeyExchange = usv::dds::kSecurityMatchKeyExchangeSymbol;

bool fast_dds_loaded() { return fdds::DomainParticipantFactory::get_instance() != nullptr; }

TEST(SecurityMatchLock, FastDdsCallsBindToThisExecutablesDefinitions) {
  ASSERT_TRUE(fast_dds_loaded());
  const void* here = reinterpret_cast<const void*>(&usv::dds::security_match_stats);
  EXPECT_TRUE(usv::testing::resolves_into_object_of(kMatch, here));
  EXPECT_TRUE(usv::testing::resolves_into_object_of(kMatchKeyExchange, here));
}

TEST(SecurityMatchLock, FastDdsReachesBothFunctionsThroughItsPlt) {
  ASSERT_TRUE(fast_dds_loaded());
  for (const char* symbol : {kMatch, kMatchKeyExchange}) {
    const auto check = usv::testing::check_plt("libfastrtps.so", symbol);
    ASSERT_TRUE(check.found_library) << "libfastrtps is not loaded";
    EXPECT_FALSE(check.symbolic);
    EXPECT_TRUE(check.has_jump_slot) << "libfastrtps calls " << symbol << " directly";
  }
}

struct Authentications : fdds::DomainParticipantListener {
  std::atomic<int> authorized{0};
  void onParticipantAuthentication(
      fdds::DomainParticipant*,
      eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override {
    if (info.status ==
        eprosima::fastrtps::rtps::ParticipantAuthenticationInfo::AUTHORIZED_PARTICIPANT) {
      ++authorized;
    }
  }
};

// Two secured participants: each one's discovery of the other goes through both functions
// (handshake endpoints on discovery, key-exchange endpoints on authentication), and the
// handshake completes only if the library's own definitions ran.
TEST(SecurityMatchLock, SecuredParticipantsAuthenticateEachOtherThroughIt) {
  usv::testing::TempDir tmp;
  const auto ks = tmp.path() / "keystore";
  usv::keystore::create_keystore(ks);
  usv::keystore::create_enclave(ks, "/usv/player");
  usv::dds::SecuritySettings settings;
  settings.enabled = true;
  settings.keystore = ks.string();
  settings.strategy = usv::dds::SecurityStrategy::kEnforce;
  const auto before = usv::dds::security_match_stats();

  auto* factory = fdds::DomainParticipantFactory::get_instance();
  const int domain = usv::testing::claim_domain();
  Authentications a, b;
  fdds::DomainParticipant* parts[2] = {};
  Authentications* listeners[2] = {&a, &b};
  for (int i = 0; i < 2; ++i) {
    auto qos = usv::dds::participant_qos("security_match_lock_test");
    ASSERT_TRUE(usv::dds::add_security_properties(qos, "/usv/player", settings).secured);
    parts[i] = factory->create_participant(domain, qos, listeners[i], fdds::StatusMask::none());
    ASSERT_NE(parts[i], nullptr);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while ((a.authorized < 1 || b.authorized < 1) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const auto after = usv::dds::security_match_stats();
  for (auto* p : parts) {
    p->set_listener(nullptr);
    factory->delete_participant(p);
  }
  EXPECT_EQ(a.authorized, 1);
  EXPECT_EQ(b.authorized, 1);
  // Each participant matched the other's handshake endpoints and, once authenticated, its
  // key-exchange endpoints: at least 4 calls.
  EXPECT_GE(after.calls - before.calls, 4);
}

}  // namespace
