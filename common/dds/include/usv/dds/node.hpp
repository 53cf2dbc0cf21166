#pragma once
// A DDS participant with one publisher and one subscriber, and typed writers and
// readers on it, built in the order of Fast DDS's hello_world example: participant
// -> type -> topic -> publisher/subscriber -> writer/reader, each step checked, and
// torn down in reverse by the node's destructor. The participant comes from the
// usv_participant profile of config/qos/usv_qos.xml, each endpoint from its own profile.
//
// The node's thread waits on one WaitSet, to which every reader's and writer's status
// condition and the stop condition are attached once, as they are created (as in Fast
// DDS's WaitsetSubscriberApp). What wakes it: data on a reader (wait()), or a reader or
// writer matching or losing a peer (wait_for_matches()); stop() wakes either. No listener
// threads do work.
#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/core/condition/StatusCondition.hpp>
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
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "usv/dds/checked_type.hpp"
#include "usv/dds/peer_watch.hpp"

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
  // Readers matched since the writer was created, those gone included.
  int matched_total() const {
    eprosima::fastdds::dds::PublicationMatchedStatus s;
    writer_->get_publication_matched_status(s);
    return s.total_count;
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
  // Writers matched since the reader was created (a restarted peer counts again).
  int matched_total() const {
    eprosima::fastdds::dds::SubscriptionMatchedStatus s;
    reader_->get_subscription_matched_status(s);
    return s.total_count;
  }
  eprosima::fastdds::dds::DataReader* entity() const { return reader_; }

 private:
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

class DdsNode {
 public:
  // Loads the QoS profiles (embedded, or qos_file) and creates the participant, named
  // `name`, from the usv_participant profile, then its publisher and subscriber.
  DdsNode(const std::string& name, int domain_id,
          const std::optional<std::string>& qos_file = std::nullopt);
  ~DdsNode();
  DdsNode(const DdsNode&) = delete;
  DdsNode& operator=(const DdsNode&) = delete;

  template <class PubSubType>
  Writer<PubSubType> make_writer(const std::string& topic, const std::string& profile) {
    auto* w = create_writer(topic, register_type<PubSubType>(), profile);
    attach(w->get_statuscondition(), w, nullptr);
    return Writer<PubSubType>(w);
  }
  template <class PubSubType>
  Reader<PubSubType> make_reader(const std::string& topic, const std::string& profile) {
    auto* r = create_reader(topic, register_type<PubSubType>(), profile);
    attach(r->get_statuscondition(), nullptr, r);
    return Reader<PubSubType>(r);
  }
  // That reader's data no longer wakes wait() (a sample read once, like the chart): data
  // left untaken would otherwise keep the WaitSet triggered. It stays matched.
  template <class PubSubType>
  void stop_waking_on(const Reader<PubSubType>& reader) {
    stop_waking_on_data(reader.entity());
  }

  // Waits until a reader has data to take, stop() is called, or the timeout passes.
  // Returns false on timeout or stop. The caller takes what arrived, from every reader
  // it has not stopped waking on.
  bool wait(std::chrono::milliseconds timeout);

  enum class OnStop { kReturn, kKeepWaiting };
  // Waits until `ready()` holds (it reads matched() counts), checking it again each time
  // a reader or writer of this node matches or loses a peer. Data does not wake it.
  // Returns false on timeout, and on stop() unless `on_stop` is kKeepWaiting (the last
  // flush of a node on its way out).
  bool wait_for_matches(const std::function<bool()>& ready, std::chrono::milliseconds timeout,
                        OnStop on_stop = OnStop::kReturn);

  void stop();
  bool stopping() const { return stopping_.load(); }

  // Waits, at most `timeout` in all, until every matched reliable reader of every writer of
  // this node has acknowledged every sample; returns the topics where one had not. The
  // destructor calls it (kFinalAcknowledgmentWait) and names those topics on stderr, so a node
  // does not exit with its last samples still on the way (a recorder's or logger's copy).
  std::vector<std::string> wait_for_all_acknowledgments(std::chrono::milliseconds timeout);
  static constexpr std::chrono::milliseconds kFinalAcknowledgmentWait{3000};

  // The peers this node heard announce themselves and, secured, which it authenticated
  // (PeerWatch::report): what a node waiting for a match adds to its report.
  std::string peer_report() const { return peers_.report(secured_); }

  const std::string& name() const { return name_; }
  int domain_id() const { return domain_id_; }
  eprosima::fastdds::dds::DomainParticipant* participant() const { return participant_; }

 private:
  // A reader's or writer's status condition, attached to waitset_ once.
  struct Endpoint {
    eprosima::fastdds::dds::StatusCondition* condition;
    eprosima::fastdds::dds::DataWriter* writer;  // one of writer, reader is set
    eprosima::fastdds::dds::DataReader* reader;
    bool wakes_on_data;
  };
  class WakeOnMatches;

  template <class PubSubType>
  std::string register_type() {
    eprosima::fastdds::dds::TypeSupport type(new CheckedType<PubSubType>());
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
  void attach(eprosima::fastdds::dds::StatusCondition& condition,
              eprosima::fastdds::dds::DataWriter* writer, eprosima::fastdds::dds::DataReader* reader);
  void stop_waking_on_data(eprosima::fastdds::dds::DataReader* reader);

  std::string name_;
  int domain_id_;
  bool secured_ = false;
  PeerWatch peers_;  // the participant's listener: declared first, destroyed after it
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  std::vector<Endpoint> endpoints_;
  eprosima::fastdds::dds::GuardCondition stop_condition_;
  eprosima::fastdds::dds::WaitSet waitset_;
  eprosima::fastdds::dds::ConditionSeq active_;  // reused: no allocation per lockstep step
  std::atomic<bool> stopping_{false};
};

}  // namespace usv::dds
