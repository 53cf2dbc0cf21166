#include "topic_subscriber.hpp"

#include <fastdds/rtps/builtin/data/ReaderProxyData.h>
#include <fastdds/rtps/builtin/data/WriterProxyData.h>
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <stdexcept>
#include <utility>

#include "usv/bag/idl_schemas.hpp"
#include "usv/bag/recorder_qos.hpp"
#include "usv/dds/topic_names.hpp"
#include "usv/dds/transport.hpp"

namespace usv::bag {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

Timestamp now_ns() {
  return static_cast<Timestamp>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                    std::chrono::system_clock::now().time_since_epoch())
                                    .count());
}

using usv::dds::dds_topic_name;
using usv::dds::ros_topic_name;

template <class Qos>
ChannelQos channel_qos(const Qos& q) {
  ChannelQos c;
  switch (q.m_durability.kind) {
    case dds::VOLATILE_DURABILITY_QOS:
      c.durability = Durability::kVolatile;
      break;
    case dds::TRANSIENT_LOCAL_DURABILITY_QOS:
      c.durability = Durability::kTransientLocal;
      break;
    case dds::TRANSIENT_DURABILITY_QOS:
      c.durability = Durability::kTransient;
      break;
    case dds::PERSISTENT_DURABILITY_QOS:
      c.durability = Durability::kPersistent;
      break;
  }
  c.reliability = q.m_reliability.kind == dds::RELIABLE_RELIABILITY_QOS ? Reliability::kReliable
                                                                        : Reliability::kBestEffort;
  // Discovery does not carry the writer's history: latched topics are replayed with their
  // last sample (depth 1, what a late joiner of a ROS 2 latched topic expects), others with
  // every sample kept.
  c.history = c.durability == Durability::kVolatile ? History::kKeepAll : History::kKeepLast;
  c.depth = 1;
  return c;
}

}  // namespace

TopicSubscriber::TopicSubscriber(int domain_id, TopicFilter filter, SampleSink& sink)
    : filter_(std::move(filter)), sink_(sink) {
  dds::DomainParticipantQos pqos = recorder_participant_qos("usv_bag_recorder", &secured_);
  if (const int port = usv::dds::keep_off_zombie_ports(domain_id, pqos); port != 0) {
    std::cerr << "usv bag record: the shared-memory port " << port << " of a killed participant is "
              << "still mapped by live ones; recording over UDP only (README \"Crashes\")\n";
  }
  // Created disabled so that no discovery callback is missed between creation and listener.
  dds::DomainParticipantFactory* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantFactoryQos fqos;
  factory->get_qos(fqos);
  const bool autoenable = fqos.entity_factory().autoenable_created_entities;
  fqos.entity_factory().autoenable_created_entities = false;
  factory->set_qos(fqos);
  participant_ = factory->create_participant(domain_id, pqos, this, dds::StatusMask::none());
  fqos.entity_factory().autoenable_created_entities = autoenable;
  factory->set_qos(fqos);
  if (!participant_) {
    throw std::runtime_error("cannot create a participant on domain " + std::to_string(domain_id));
  }
  participant_prefix_ = participant_->guid().guidPrefix;
  try {
    if (participant_->enable() != ReturnCode_t::RETCODE_OK)
      throw std::runtime_error("cannot enable the participant");
    subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
    if (!subscriber_) throw std::runtime_error("cannot create a subscriber");
  } catch (...) {
    participant_->set_listener(nullptr);
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw;
  }
  waitset_.attach_condition(wake_);
}

TopicSubscriber::~TopicSubscriber() {
  participant_->set_listener(nullptr);
  for (auto& [name, s] : subscriptions_) waitset_.detach_condition(s.reader->get_statuscondition());
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

std::size_t TopicSubscriber::wait_and_take(std::chrono::milliseconds timeout) {
  dds::ConditionSeq active;
  const auto ms = timeout.count();
  waitset_.wait(active,
                eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(ms / 1000),
                                               static_cast<std::uint32_t>(ms % 1000) * 1000000u));
  wake_.set_trigger_value(false);
  handle_discoveries();
  return take_all();
}

std::size_t TopicSubscriber::take_all() {
  std::size_t taken = 0;
  for (auto& [name, s] : subscriptions_) taken += take(s);
  return taken;
}

void TopicSubscriber::wake() { wake_.set_trigger_value(true); }

std::vector<TopicRecordStats> TopicSubscriber::topics() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<TopicRecordStats> out;
  for (const auto& [name, s] : subscriptions_) out.push_back(s.stats);
  return out;
}

void TopicSubscriber::on_publisher_discovery(dds::DomainParticipant*,
                                             rtps::WriterDiscoveryInfo&& info) {
  if (std::getenv("USV_BAG_DEBUG")) {
    std::fprintf(stderr, "writer discovery status %d topic %s\n", static_cast<int>(info.status),
                 info.info.topicName().c_str());
  }
  if (info.status != rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) return;
  queue({info.info.topicName().to_string(), info.info.typeName().to_string(),
         channel_qos(info.info.m_qos), false});
}

// A remote reader announces a topic before its writer may exist (the planner's /usv/state
// reader is up before the simulator starts). Subscribing then, with the reader's QoS (any
// writer that reader matches, ours matches too), means our reader already exists when the
// writer appears and is matched with the others: subscribing only on writer discovery loses
// a volatile topic's first samples to the race between the writer's first write and our
// reader's creation.
void TopicSubscriber::on_subscriber_discovery(dds::DomainParticipant*,
                                              rtps::ReaderDiscoveryInfo&& info) {
  if (info.status != rtps::ReaderDiscoveryInfo::DISCOVERED_READER) return;
  if (info.info.guid().guidPrefix == participant_prefix_) return;
  queue({info.info.topicName().to_string(), info.info.typeName().to_string(),
         channel_qos(info.info.m_qos), true});
}

void TopicSubscriber::queue(Discovery d) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    discovered_.push_back(std::move(d));
  }
  wake_.set_trigger_value(true);
}

void TopicSubscriber::handle_discoveries() {
  std::deque<Discovery> batch;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    batch.swap(discovered_);
  }
  for (const Discovery& d : batch) {
    if (ignored_topics_.count(d.topic)) continue;
    auto it = subscriptions_.find(d.topic);
    if (it != subscriptions_.end()) {
      if (!d.from_reader) another_writer(it->second, d);
      continue;
    }
    if (!filter_.wanted(d.topic)) {
      ignored_topics_.insert(d.topic);
      continue;
    }
    subscribe(d);
  }
}

// A writer on a topic already subscribed to.
void TopicSubscriber::another_writer(Subscription& s, const Discovery& d) {
  const ChannelQos& have = s.stats.qos;
  if ((have.reliability == Reliability::kReliable &&
       d.qos.reliability == Reliability::kBestEffort) ||
      (have.durability == Durability::kVolatile && d.qos.durability != Durability::kVolatile)) {
    std::fprintf(stderr,
                 "usv bag record: %s: a writer offers other QoS than the topic was subscribed "
                 "with; its samples may be missed or not latched\n",
                 d.topic.c_str());
  }
  bool first_writer = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++s.stats.writers;
    // Subscribed on a reader's announcement: the first writer's QoS is what to replay with.
    first_writer = s.stats.writers == 1;
    if (first_writer) s.stats.qos = d.qos;
  }
  if (first_writer) sink_.update_topic_qos(s.id, d.qos);
}

void TopicSubscriber::subscribe(const Discovery& d) {
  Subscription s;
  s.stats.topic = d.topic;
  s.stats.dds_type_name = d.type_name;
  s.stats.qos = d.qos;
  s.stats.writers = d.from_reader ? 0 : 1;
  TopicChannel channel;
  channel.topic = d.topic;
  channel.dds_type_name = d.type_name;
  channel.ros_type_name = ros_name_from_dds_type(d.type_name);
  channel.schema_text = omgidl_schema_text(channel.ros_type_name);
  channel.qos = d.qos;
  s.stats.has_schema = channel.schema_text.has_value();

  if (participant_->find_type(d.type_name).empty()) {
    dds::TypeSupport type(new PassthroughType(d.type_name, 4096));
    if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("cannot register pass-through type " + d.type_name);
    }
  }
  s.topic = participant_->create_topic(d.topic, d.type_name, dds::TOPIC_QOS_DEFAULT);
  if (!s.topic) {
    // Same topic name with another type: record the first one only.
    ignored_topics_.insert(d.topic);
    return;
  }
  s.reader = subscriber_->create_datareader(s.topic, recorder_reader_qos(d.qos));
  if (!s.reader) throw std::runtime_error("cannot create a reader on " + d.topic);
  s.reader->get_statuscondition().set_enabled_statuses(dds::StatusMask::data_available());
  s.id = sink_.add_topic(channel);
  dds::DataReader* reader = s.reader;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    subscriptions_.emplace(d.topic, std::move(s));
  }
  waitset_.attach_condition(reader->get_statuscondition());
}

std::size_t TopicSubscriber::take(Subscription& s) {
  std::size_t taken = 0;
  // The recorder thread is the only one that changes the QoS, so it reads it without the lock.
  const bool latched = s.stats.qos.durability != Durability::kVolatile;
  // Batches under one lock of the reader: taking one sample at a time hands the reader's mutex
  // back and forth with the receiving thread, a futex wake per sample.
  for (;;) {
    // take() appends after a sequence's current length.
    take_data_.length(0);
    take_infos_.length(0);
    if (s.reader->take(take_data_, take_infos_, kTakeBatch) != ReturnCode_t::RETCODE_OK) break;
    taken += take_infos_.length();
    const Timestamp log_time = now_ns();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (dds::LoanableCollection::size_type i = 0; i < take_infos_.length(); ++i) {
        const dds::SampleInfo& info = take_infos_[i];
        if (!info.valid_data) continue;
        const std::int64_t seq = info.sample_identity.sequence_number().to64long();
        auto [it, first] = s.last_sequence.emplace(info.sample_identity.writer_guid(), seq);
        if (!first) {
          if (seq > it->second + 1)
            s.stats.sequence_gaps += static_cast<std::uint64_t>(seq - it->second - 1);
          it->second = std::max(it->second, seq);
        }
        ++s.stats.messages;
        s.stats.bytes += take_data_[i].bytes.size();
      }
    }
    for (dds::LoanableCollection::size_type i = 0; i < take_infos_.length(); ++i) {
      const dds::SampleInfo& info = take_infos_[i];
      if (!info.valid_data) continue;
      taken_.push_back({s.id, log_time, static_cast<Timestamp>(info.source_timestamp.to_ns()),
                        std::move(take_data_[i].bytes), latched});
    }
    if (!taken_.empty()) sink_.push(taken_);
  }
  dds::SampleLostStatus lost;
  if (s.reader->get_sample_lost_status(lost) == ReturnCode_t::RETCODE_OK) {
    std::lock_guard<std::mutex> lock(mutex_);
    s.stats.lost = static_cast<std::uint64_t>(lost.total_count);
  }
  dds::SampleRejectedStatus rejected;
  if (s.reader->get_sample_rejected_status(rejected) == ReturnCode_t::RETCODE_OK) {
    std::lock_guard<std::mutex> lock(mutex_);
    s.stats.rejected = static_cast<std::uint64_t>(rejected.total_count);
  }
  return taken;
}

}  // namespace usv::bag
