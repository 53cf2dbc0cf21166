#pragma once

#include <fastdds/rtps/common/Guid.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <fastdds/dds/core/LoanableSequence.hpp>
#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <map>
#include <mutex>
#include <optional>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "recording_types.hpp"
#include "topic_filter.hpp"
#include "usv/bag/passthrough_type.hpp"
#include "usv/bag/recorder.hpp"
#include "usv/dds/peer_watch.hpp"

namespace usv::bag {

// Where the subscriber puts what it finds; the Recorder wires it to its split writer and its
// sample queue.
class SampleSink {
 public:
  virtual ~SampleSink() = default;
  // A reader now exists for this topic; its samples will carry the id returned.
  virtual TopicId add_topic(const TopicChannel& channel) = 0;
  // The topic was subscribed to on a remote reader's announcement and its first writer offers
  // this QoS: what the topic is to be replayed with.
  virtual void update_topic_qos(TopicId topic, const ChannelQos& qos) = 0;
  // Samples just taken, in order; moves them out of `samples`. May wait (a full queue).
  virtual void push(std::vector<RecordedSample>& samples) = 0;
};

// The DDS side of the recorder: the participant and its listener, the topic filter, one
// pass-through reader per wanted topic, taking samples and counting losses.
//
// Discovery: the listener's on_publisher_discovery / on_subscriber_discovery only queue the
// topic, type and QoS and wake the recorder thread, which creates the readers (no DDS entity is
// created in a listener). Its one mutex guards what other threads touch: that queue (the
// listener thread) and the topics' figures (topics()). It is never held while calling Fast DDS
// or the sink.
class TopicSubscriber : private eprosima::fastdds::dds::DomainParticipantListener {
 public:
  // Creates the participant on `domain_id` (disabled until the listener is attached, so no early
  // writer is missed) and its subscriber. Throws std::runtime_error naming the step that failed.
  TopicSubscriber(int domain_id, TopicFilter filter, SampleSink& sink);
  // Deletes the readers, topics and the participant.
  ~TopicSubscriber() override;
  TopicSubscriber(const TopicSubscriber&) = delete;
  TopicSubscriber& operator=(const TopicSubscriber&) = delete;

  // Waits up to `timeout` for a discovery, data or wake(); then subscribes to the wanted topics
  // discovered since the last call and takes every reader's samples into the sink. Returns how
  // many samples were taken. On the recorder thread only, as take_all().
  std::size_t wait_and_take(std::chrono::milliseconds timeout);
  // Takes what every reader holds, without waiting.
  std::size_t take_all();
  // Ends a wait_and_take() early. Thread-safe, also from a signal-handling thread.
  void wake();

  // What was seen on each topic subscribed to, by name. Thread-safe.
  std::vector<TopicRecordStats> topics() const;
  // dds::PeerWatch::report of the recorder's participant.
  std::string peer_report() const { return peers_.report(secured_); }

 private:
  struct Discovery {
    std::string topic;
    std::string type_name;
    ChannelQos qos;
    bool from_reader = false;  // announced by a remote reader, not a writer
  };
  struct Subscription {
    TopicRecordStats stats;  // changed by the recorder thread under mutex_
    TopicId id = 0;          // in the sink
    eprosima::fastdds::dds::Topic* topic = nullptr;
    eprosima::fastdds::dds::DataReader* reader = nullptr;
    std::map<eprosima::fastrtps::rtps::GUID_t, std::int64_t> last_sequence;  // per writer
  };

  // Heard and (secured) authenticated peers, for the summary: a secured recording that lacks a
  // node's topics names the node whose handshake never finished.
  void on_participant_discovery(
      eprosima::fastdds::dds::DomainParticipant* participant,
      eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    peers_.on_participant_discovery(participant, std::move(info));
  }
#if HAVE_SECURITY
  void onParticipantAuthentication(
      eprosima::fastdds::dds::DomainParticipant* participant,
      eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override {
    peers_.onParticipantAuthentication(participant, std::move(info));
  }
#endif
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override;
  void queue(Discovery d);

  void handle_discoveries();
  void another_writer(Subscription& s, const Discovery& d);
  void subscribe(const Discovery& d);
  std::size_t take(Subscription& s);

  const TopicFilter filter_;
  SampleSink& sink_;
  usv::dds::PeerWatch peers_;  // declared before participant_: it outlives the participant
  bool secured_ = false;

  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastrtps::rtps::GuidPrefix_t participant_prefix_;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::GuardCondition wake_;
  eprosima::fastdds::dds::WaitSet waitset_;

  mutable std::mutex mutex_;  // guards discovered_ and the stats in subscriptions_
  std::deque<Discovery> discovered_;
  std::map<std::string, Subscription> subscriptions_;  // by topic; added to under mutex_

  // The recorder thread's alone.
  std::set<std::string> ignored_topics_;
  // Take buffers: our own (not loaned) samples. Fast DDS deserializes into them, and take()
  // moves each sample's bytes on towards the file: one copy per sample in all, where a loan
  // would need a second.
  static constexpr int kTakeBatch = 1024;
  eprosima::fastdds::dds::LoanableSequence<SerializedSample> take_data_{kTakeBatch};
  eprosima::fastdds::dds::SampleInfoSeq take_infos_{kTakeBatch};
  std::vector<RecordedSample> taken_;
};

}  // namespace usv::bag
