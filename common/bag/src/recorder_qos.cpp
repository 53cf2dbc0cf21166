#include "usv/bag/recorder_qos.hpp"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>

#include <memory>

#include "usv/dds/qos.hpp"
#include "usv/dds/transport.hpp"
#include "usv/dds/security.hpp"

namespace usv::bag {

namespace dds = eprosima::fastdds::dds;

dds::DomainParticipantQos recorder_participant_qos(const std::string& name, bool* secured) {
  dds::DomainParticipantQos pqos = dds::PARTICIPANT_QOS_DEFAULT;
  pqos.name(name);
  // A recorder usually joins a running graph: it must find every participant within a short
  // run, and they it.
  usv::dds::use_fast_discovery(pqos);
  const auto security = usv::dds::add_security_properties(pqos, usv::dds::default_enclave(name));
  if (secured) *secured = security.secured;
  // A recorder takes samples in bursts from many writers: a deep shared-memory port queue keeps
  // a burst from overflowing it (a dropped datagram costs a NACK/repair round trip), and UDP
  // stays for other hosts.
  auto shm = std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>();
  shm->segment_size(16 * 1024 * 1024);
  shm->port_queue_capacity(16384);
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->receiveBufferSize = 8 * 1024 * 1024;
  pqos.transport().use_builtin_transports = false;
  pqos.transport().user_transports.push_back(shm);
  pqos.transport().user_transports.push_back(udp);
  // FASTDDS_BUILTIN_TRANSPORTS=UDPv4 drops the shared memory here too; static peers.
  usv::dds::apply_transport_environment(pqos);
  return pqos;
}

dds::DataReaderQos recorder_reader_qos(const ChannelQos& writer_qos) {
  dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
  qos.reliability().kind = writer_qos.reliability == Reliability::kReliable
                               ? dds::RELIABLE_RELIABILITY_QOS
                               : dds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind = writer_qos.durability == Durability::kVolatile
                              ? dds::VOLATILE_DURABILITY_QOS
                              : dds::TRANSIENT_LOCAL_DURABILITY_QOS;
  // Keep everything until the recorder thread takes it: a full reader stops acknowledging, so
  // a reliable writer slows down instead of anything being dropped.
  qos.history().kind = dds::KEEP_ALL_HISTORY_QOS;
  qos.resource_limits().max_samples = 100000;
  qos.resource_limits().max_instances = 1;
  qos.resource_limits().max_samples_per_instance = 100000;
  qos.resource_limits().allocated_samples = 256;
  qos.endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  return qos;
}

}  // namespace usv::bag
