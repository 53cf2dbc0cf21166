#pragma once

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "usv/bag/channel_qos.hpp"

// The Fast DDS settings of `usv bag record`, in one place so that the benchmark's plain-reader
// baseline (benchmarks/bag/bench_record.cpp) runs with exactly what the recorder runs with.
namespace usv::bag {

// Participant named `name`: shared-memory transport with a large segment and a deep port queue
// (a recorder takes bursts from many writers), plus UDPv4 for other hosts; secured as the
// environment says (`*secured`, when given, says whether it is).
eprosima::fastdds::dds::DomainParticipantQos recorder_participant_qos(const std::string& name,
                                                                      bool* secured = nullptr);

// The reader for one topic: the writer's reliability and durability (transient and persistent
// are requested as transient local), KEEP_ALL, and the reliable-reader timings.
eprosima::fastdds::dds::DataReaderQos recorder_reader_qos(const ChannelQos& writer_qos);

}  // namespace usv::bag
