#pragma once
// A DDS participant with one publisher and one subscriber, and typed writers and
// readers on it, built in the order of Fast DDS's hello_world example: participant
// -> type -> topic -> publisher/subscriber -> writer/reader, each step checked, and
// torn down in reverse by the node's destructor. Readers are polled from the node's
// own thread through a WaitSet (no listener threads doing work), which also wakes
// on stop().
#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <atomic>
#include <chrono>
#include <map>
#include <optional>
#include <memory>
#include <stdexcept>
#include <string>

namespace usv::dds {

class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Non-owning handle to a writer of T's type (the node owns the entity).
template <class PubSubType>
class Writer {
 public:
  using Sample = typename PubSubType::type;
  Writer() = default;
  explicit Writer(eprosima::fastdds::dds::DataWriter* w) : writer_(w) {}
  bool write(const Sample& sample) { return writer_->write(const_cast<Sample*>(&sample)); }
  int matched() const {
    eprosima::fastdds::dds::PublicationMatchedStatus s;
    writer_->get_publication_matched_status(s);
    return s.current_count;
  }
  // Blocks until every matched reliable reader has acknowledged what was written.
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout) {
    const eprosima::fastrtps::Duration_t d(static_cast<double>(timeout.count()) / 1000.0);
    return writer_->wait_for_acknowledgments(d) == ReturnCode_t::RETCODE_OK;
  }
  eprosima::fastdds::dds::DataWriter* entity() const { return writer_; }

 private:
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

template <class PubSubType>
class Reader {
 public:
  using Sample = typename PubSubType::type;
  Reader() = default;
  explicit Reader(eprosima::fastdds::dds::DataReader* r) : reader_(r) {}
  // Takes the next valid sample; false when none is waiting.
  bool take(Sample& out) {
    eprosima::fastdds::dds::SampleInfo info;
    while (reader_->take_next_sample(&out, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) return true;
    }
    return false;
  }
  int matched() const {
    eprosima::fastdds::dds::SubscriptionMatchedStatus s;
    reader_->get_subscription_matched_status(s);
    return s.current_count;
  }
  eprosima::fastdds::dds::Condition& data_condition() { return reader_->get_statuscondition(); }
  eprosima::fastdds::dds::DataReader* entity() const { return reader_; }

 private:
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

class DdsNode {
 public:
  // Loads the QoS profiles (embedded, or qos_file) and creates the participant.
  DdsNode(const std::string& name, int domain_id,
          const std::optional<std::string>& qos_file = std::nullopt);
  ~DdsNode();
  DdsNode(const DdsNode&) = delete;
  DdsNode& operator=(const DdsNode&) = delete;

  template <class PubSubType>
  Writer<PubSubType> make_writer(const std::string& topic, const std::string& profile) {
    return Writer<PubSubType>(create_writer(topic, register_type<PubSubType>(), profile));
  }
  template <class PubSubType>
  Reader<PubSubType> make_reader(const std::string& topic, const std::string& profile) {
    auto* r = create_reader(topic, register_type<PubSubType>(), profile);
    r->get_statuscondition().set_enabled_statuses(
        eprosima::fastdds::dds::StatusMask::data_available());
    return Reader<PubSubType>(r);
  }

  // Waits until one of the conditions triggers, stop() is called, or the timeout
  // passes. Returns false on timeout or stop.
  bool wait(std::initializer_list<eprosima::fastdds::dds::Condition*> conditions,
            std::chrono::milliseconds timeout);
  void stop();
  bool stopping() const { return stopping_.load(); }

  const std::string& name() const { return name_; }
  int domain_id() const { return domain_id_; }
  eprosima::fastdds::dds::DomainParticipant* participant() const { return participant_; }

 private:
  template <class PubSubType>
  std::string register_type() {
    eprosima::fastdds::dds::TypeSupport type(new PubSubType());
    const std::string type_name = type.get_type_name();
    if (!participant_->find_type(type_name).empty()) return type_name;
    if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      throw DdsError(name_ + ": cannot register type " + type_name);
    }
    return type_name;
  }
  eprosima::fastdds::dds::Topic* topic_for(const std::string& topic, const std::string& type_name);
  eprosima::fastdds::dds::DataWriter* create_writer(const std::string& topic,
                                                    const std::string& type_name,
                                                    const std::string& profile);
  eprosima::fastdds::dds::DataReader* create_reader(const std::string& topic,
                                                    const std::string& type_name,
                                                    const std::string& profile);

  std::string name_;
  int domain_id_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  eprosima::fastdds::dds::GuardCondition stop_condition_;
  std::atomic<bool> stopping_{false};
};

}  // namespace usv::dds
