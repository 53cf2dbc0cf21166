#include "usv/dds/qos.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <cstring>
#include <fstream>
#include <mutex>
#include <stdexcept>

#include "usv/dds/transport.hpp"

namespace usv::dds {

extern const char* const kEmbeddedQosXml;

using eprosima::fastdds::dds::DomainParticipantFactory;
using eprosima::fastdds::dds::DomainParticipantQos;

void load_qos_profiles(const std::optional<std::string>& xml_file) {
  static std::once_flag once;
  std::call_once(once, [&] {
    auto* factory = DomainParticipantFactory::get_instance();
    if (xml_file) {
      if (!std::ifstream(*xml_file)) throw std::runtime_error(*xml_file + ": cannot open QoS profile file");
      if (factory->load_XML_profiles_file(*xml_file) != ReturnCode_t::RETCODE_OK) {
        throw std::runtime_error(*xml_file + ": Fast DDS rejected the QoS profile XML");
      }
      return;
    }
    if (factory->load_XML_profiles_string(kEmbeddedQosXml, std::strlen(kEmbeddedQosXml)) !=
        ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("the embedded QoS profiles (config/qos/usv_qos.xml) did not load");
    }
  });
}

DomainParticipantQos participant_qos(const std::string& name) {
  load_qos_profiles();
  DomainParticipantQos qos;
  if (DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(
          profiles::kParticipant, qos) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error(std::string("no participant QoS profile named ") +
                             profiles::kParticipant + " in the loaded QoS profiles");
  }
  qos.name(name);
  // Several hosts, UDP only, static peers: settings of the environment (transport.hpp).
  apply_transport_environment(qos);
  return qos;
}

void use_fast_discovery(DomainParticipantQos& qos) {
  const DomainParticipantQos profile = participant_qos("");
  const auto& from = profile.wire_protocol().builtin.discovery_config;
  // Only what the profile is about: the rest of `qos` (a user's default profile, say) stays.
  auto& to = qos.wire_protocol().builtin.discovery_config;
  to.initial_announcements = from.initial_announcements;
  to.leaseDuration_announcementperiod = from.leaseDuration_announcementperiod;
  to.leaseDuration = from.leaseDuration;
}

}  // namespace usv::dds
