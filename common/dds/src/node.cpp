#include "usv/dds/node.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "usv/dds/qos.hpp"

namespace usv::dds {

using namespace eprosima::fastdds::dds;

DdsNode::DdsNode(const std::string& name, int domain_id, const std::optional<std::string>& qos_file)
    : name_(name), domain_id_(domain_id) {
  load_qos_profiles(qos_file);
  participant_ = DomainParticipantFactory::get_instance()->create_participant(
      domain_id, participant_qos(name));
  if (!participant_) throw DdsError(name + ": cannot create a participant on domain " + std::to_string(domain_id));
  publisher_ = participant_->create_publisher(PUBLISHER_QOS_DEFAULT);
  if (!publisher_) throw DdsError(name + ": cannot create a publisher");
  subscriber_ = participant_->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
  if (!subscriber_) throw DdsError(name + ": cannot create a subscriber");
}

DdsNode::~DdsNode() {
  if (participant_) {
    participant_->delete_contained_entities();
    DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
}

Topic* DdsNode::topic_for(const std::string& topic, const std::string& type_name) {
  if (auto it = topics_.find(topic); it != topics_.end()) return it->second;
  Topic* t = participant_->create_topic(topic, type_name, TOPIC_QOS_DEFAULT);
  if (!t) throw DdsError(name_ + ": cannot create topic " + topic + " of type " + type_name);
  topics_[topic] = t;
  return t;
}

DataWriter* DdsNode::create_writer(const std::string& topic, const std::string& type_name,
                                   const std::string& profile) {
  DataWriterQos qos = DATAWRITER_QOS_DEFAULT;
  if (publisher_->get_datawriter_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError(name_ + ": no writer QoS profile named " + profile);
  }
  DataWriter* w = publisher_->create_datawriter(topic_for(topic, type_name), qos);
  if (!w) throw DdsError(name_ + ": cannot create a writer on " + topic);
  return w;
}

DataReader* DdsNode::create_reader(const std::string& topic, const std::string& type_name,
                                   const std::string& profile) {
  DataReaderQos qos = DATAREADER_QOS_DEFAULT;
  if (subscriber_->get_datareader_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError(name_ + ": no reader QoS profile named " + profile);
  }
  DataReader* r = subscriber_->create_datareader(topic_for(topic, type_name), qos);
  if (!r) throw DdsError(name_ + ": cannot create a reader on " + topic);
  return r;
}

bool DdsNode::wait(std::initializer_list<Condition*> conditions, std::chrono::milliseconds timeout) {
  if (stopping_) return false;
  WaitSet ws;
  ws.attach_condition(stop_condition_);
  for (auto* c : conditions) ws.attach_condition(*c);
  ConditionSeq active;
  const eprosima::fastrtps::Duration_t d(static_cast<double>(timeout.count()) / 1000.0);
  const ReturnCode_t rc = ws.wait(active, d);
  return rc == ReturnCode_t::RETCODE_OK && !stopping_;
}

void DdsNode::stop() {
  stopping_ = true;
  stop_condition_.set_trigger_value(true);
}

}  // namespace usv::dds
