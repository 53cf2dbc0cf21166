// An outsider on the domain, for tests/integration/security_test.sh: a participant with the
// security of its environment (none, or an enclave through ROS_SECURITY_ENCLAVE_OVERRIDE)
// that counts what it discovers and tries to command the USV on rt/usv/cmd.
//   security_probe DOMAIN SECONDS [write | until-matched]
// until-matched: stop as soon as an endpoint was discovered and its /usv/cmd writer matched a
// reader (or access control refused the writer), SECONDS being only the cap. SIGINT or SIGTERM
// stops it early too, printing as at the end. The test uses both, so that a loaded machine,
// which starts the graph slowly, cannot end a probe's look before the graph has run (a fixed
// window of 6 s failed that way once).
// Prints, when it stops:
//   participants=N      remote participants discovered (their announcements: Fast DDS reports
//                       them before authentication)
//   authenticated=N     remote participants authenticated (0 when unsecured)
//   endpoints=N         remote readers and writers discovered (topics of the graph)
//   cmd_writer=created|refused   whether access control let it create its /usv/cmd writer
//   cmd_matched=N       most readers its /usv/cmd writer matched at once
//   written=N           commands written ("write" given)
//   self=GUIDPREFIX     this participant's GUID prefix
//   match_lock=on|off, match_calls=N, match_overlaps=N   the Fast DDS 2.9 security match lock
//                       (common/dds/src/fastdds_security_match_lock.cpp), where it is built
//   seen=GUIDPREFIX T   per remote participant: discovered T s after start
//   auth=GUIDPREFIX T   per remote participant: authenticated T s after start
// (the last three let tools/secure_discovery_mesh.sh name the pairs that never authenticated)
#include <fastdds/rtps/builtin/data/ReaderProxyData.h>
#include <fastdds/rtps/builtin/data/WriterProxyData.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "usv/dds/qos.hpp"
#include "usv/dds/security.hpp"
#ifdef USV_HAS_FASTDDS_SECURITY_MATCH_LOCK
#include "usv/dds/security_match_lock.hpp"
#endif
#include "usv_msgs/msg/MoveCommandPubSubTypes.h"

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

volatile std::sig_atomic_t stop_requested = 0;
void request_stop(int) { stop_requested = 1; }

// Fast DDS reports the participant's own endpoints too: those are not counted.
struct Counter : fdds::DomainParticipantListener {
  std::atomic<int> participants{0}, endpoints{0}, authenticated{0};
  rtps::GuidPrefix_t self;
  const std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  std::mutex events_mutex;
  std::vector<std::string> events;  // "seen=PREFIX T", "auth=PREFIX T"
  void event(const char* what, const rtps::GuidPrefix_t& prefix) {
    std::ostringstream line;
    line << what << '=' << prefix << ' '
         << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::lock_guard<std::mutex> lock(events_mutex);
    events.push_back(line.str());
  }
  void on_participant_discovery(fdds::DomainParticipant*,
                                rtps::ParticipantDiscoveryInfo&& info) override {
    if (info.status == rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT) {
      ++participants;
      event("seen", info.info.m_guid.guidPrefix);
    }
  }
#if HAVE_SECURITY
  void onParticipantAuthentication(fdds::DomainParticipant*,
                                   rtps::ParticipantAuthenticationInfo&& info) override {
    if (info.status == rtps::ParticipantAuthenticationInfo::AUTHORIZED_PARTICIPANT) {
      ++authenticated;
      event("auth", info.guid.guidPrefix);
    }
  }
#endif
  void on_subscriber_discovery(fdds::DomainParticipant*,
                               rtps::ReaderDiscoveryInfo&& info) override {
    if (info.status == rtps::ReaderDiscoveryInfo::DISCOVERED_READER &&
        info.info.guid().guidPrefix != self)
      ++endpoints;
  }
  void on_publisher_discovery(fdds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    if (info.status == rtps::WriterDiscoveryInfo::DISCOVERED_WRITER &&
        info.info.guid().guidPrefix != self)
      ++endpoints;
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: security_probe DOMAIN SECONDS [write | until-matched]\n");
    return 2;
  }
  const int domain = std::stoi(argv[1]);
  const double seconds = std::stod(argv[2]);
  const std::string mode = argc > 3 ? argv[3] : "";
  if (!mode.empty() && mode != "write" && mode != "until-matched") {
    std::fprintf(stderr, "security_probe: mode '%s': expected write or until-matched\n",
                 mode.c_str());
    return 2;
  }
  const bool write = mode == "write";
  const bool until_matched = mode == "until-matched";
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  try {
    fdds::DomainParticipantQos qos = usv::dds::participant_qos("security_probe");
    usv::dds::add_security_properties(qos, "/usv/security_probe");
    Counter counter;
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    fdds::DomainParticipant* p =
        factory->create_participant(domain, qos, &counter, fdds::StatusMask::none());
    if (!p) {
      std::fprintf(stderr, "security_probe: cannot create a participant on domain %d\n", domain);
      return 1;
    }
    counter.self = p->guid().guidPrefix;
    fdds::TypeSupport type(new usv_msgs::msg::MoveCommandPubSubType());
    type.register_type(p);
    fdds::Publisher* pub = p->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    fdds::Topic* topic =
        p->create_topic(usv::dds::topics::kCmd, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    fdds::DataWriter* writer = nullptr;
    if (pub && topic) {
      fdds::DataWriterQos wqos = fdds::DATAWRITER_QOS_DEFAULT;
      pub->get_datawriter_qos_from_profile(usv::dds::profiles::kLockstepWriter, wqos);
      writer = pub->create_datawriter(topic, wqos);
    }
    int matched = 0;
    int written = 0;
    usv_msgs::msg::MoveCommand cmd;
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end && !stop_requested) {
      if (until_matched && counter.endpoints.load() > 0 && (!writer || matched >= 1)) break;
      if (writer) {
        fdds::PublicationMatchedStatus s;
        writer->get_publication_matched_status(s);
        matched = std::max(matched, s.current_count);
        if (write) {
          // The first steps of the first episodes: what a live simulator waits for.
          cmd.episode(static_cast<uint32_t>(written % 3));
          cmd.step(static_cast<uint32_t>(written % 5));
          cmd.action(static_cast<uint8_t>(written % 8));
          if (writer->write(&cmd)) ++written;
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    std::printf(
        "participants=%d\nauthenticated=%d\nendpoints=%d\ncmd_writer=%s\ncmd_matched=%d\nwritten=%"
        "d\n",
        counter.participants.load(), counter.authenticated.load(), counter.endpoints.load(),
        writer ? "created" : "refused", matched, written);
    {
      std::ostringstream self;
      self << counter.self;
      std::printf("self=%s\n", self.str().c_str());
#ifdef USV_HAS_FASTDDS_SECURITY_MATCH_LOCK
      const auto stats = usv::dds::security_match_stats();
      std::printf("match_lock=%s\nmatch_calls=%ld\nmatch_overlaps=%ld\n",
                  usv::dds::security_match_lock_enabled() ? "on" : "off", stats.calls,
                  stats.overlaps);
      for (const auto& o : usv::dds::security_match_overlaps())
        std::printf("overlap=%s\n", o.c_str());
#endif
      std::lock_guard<std::mutex> lock(counter.events_mutex);
      for (const auto& e : counter.events) std::printf("%s\n", e.c_str());
    }
    std::fflush(stdout);
    p->set_listener(nullptr);
    p->delete_contained_entities();
    factory->delete_participant(p);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "security_probe: %s\n", e.what());
    return 1;
  }
  return 0;
}
