#include "usv/dds/qos.hpp"

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <cstring>

namespace usv::dds {

extern const char* const kEmbeddedQosXml;

void load_qos_profiles(const std::optional<std::string>& xml_file) {
  static std::once_flag once;
  std::call_once(once, [&] {
    using eprosima::fastdds::dds::DomainParticipantFactory;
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

void use_fast_discovery(eprosima::fastdds::dds::DomainParticipantQos& qos) {
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  discovery.initial_announcements.count = 10;
  discovery.initial_announcements.period = eprosima::fastrtps::Duration_t(0, 50000000);
  discovery.leaseDuration_announcementperiod = eprosima::fastrtps::Duration_t(0, 500000000);
  discovery.leaseDuration = eprosima::fastrtps::Duration_t(10, 0);
}

}  // namespace usv::dds
