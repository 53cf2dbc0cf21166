#include "usv/dds/node.hpp"

#include <iostream>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include <algorithm>
#include <cstdio>

#include "usv/dds/qos.hpp"
#include "usv/dds/security.hpp"
#include "usv/dds/transport.hpp"

namespace usv::dds {

using namespace eprosima::fastdds::dds;

namespace {

eprosima::fastrtps::Duration_t to_duration(std::chrono::milliseconds ms) {
  return eprosima::fastrtps::Duration_t(static_cast<double>(ms.count()) / 1000.0);
}

StatusMask data_mask(bool wakes_on_data) {
  return wakes_on_data ? StatusMask::data_available() : StatusMask::none();
}

}  // namespace

DdsNode::DdsNode(const std::string& name, int domain_id, const std::optional<std::string>& qos_file)
    : name_(name), domain_id_(domain_id) {
  load_qos_profiles(qos_file);
  DomainParticipantQos qos = participant_qos(name);
  // Before this participant adds its own: what killed participants left in /dev/shm.
  if (const int port = keep_off_zombie_ports(domain_id, qos); port != 0) {
    std::cerr << name << ": the shared-memory port " << port << " of a killed participant is still "
              << "mapped by live ones; this node talks over UDP only (README \"Crashes\")\n";
  }
  const SecurityOutcome security = add_security_properties(qos, default_enclave(name));
  secured_ = security.secured;
  // No status in the mask: the listener hears discovery and authentication only, and every
  // reader's and writer's status stays with the WaitSet.
  participant_ = DomainParticipantFactory::get_instance()->create_participant(
      domain_id, qos, &peers_, StatusMask::none());
  if (!participant_) {
    throw DdsError(name + ": cannot create a participant on domain " + std::to_string(domain_id) +
                   (security.secured ? " with the security enclave " + security.enclave + " (" +
                                           security.enclave_dir + "): Fast DDS refused it"
                                     : std::string()));
  }
  publisher_ = participant_->create_publisher(PUBLISHER_QOS_DEFAULT);
  if (!publisher_) throw DdsError(name + ": cannot create a publisher");
  subscriber_ = participant_->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
  if (!subscriber_) throw DdsError(name + ": cannot create a subscriber");
  waitset_.attach_condition(stop_condition_);
}

DdsNode::~DdsNode() {
  for (const auto& topic : wait_for_all_acknowledgments(kFinalAcknowledgmentWait)) {
    std::fprintf(
        stderr,
        "[WARN] [%s]: %s: not every sample was acknowledged by its readers within %lld ms\n",
        name_.c_str(), topic.c_str(), static_cast<long long>(kFinalAcknowledgmentWait.count()));
  }
  for (const auto& e : endpoints_) waitset_.detach_condition(*e.condition);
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

void DdsNode::attach(StatusCondition& condition, DataWriter* writer, DataReader* reader) {
  const bool wakes_on_data = reader != nullptr;
  condition.set_enabled_statuses(data_mask(wakes_on_data));
  endpoints_.push_back({&condition, writer, reader, wakes_on_data});
  waitset_.attach_condition(condition);
}

void DdsNode::stop_waking_on_data(DataReader* reader) {
  for (auto& e : endpoints_) {
    if (e.reader == reader) {
      e.wakes_on_data = false;
      e.condition->set_enabled_statuses(StatusMask::none());
    }
  }
}

bool DdsNode::wait(std::chrono::milliseconds timeout) {
  if (stopping_) return false;
  const ReturnCode_t rc = waitset_.wait(active_, to_duration(timeout));
  return rc == ReturnCode_t::RETCODE_OK && !stopping_;
}

// While it lives, the endpoints' conditions trigger on matches instead of data; reading a
// matched status (reset()) lowers its trigger again.
class DdsNode::WakeOnMatches {
 public:
  explicit WakeOnMatches(std::vector<Endpoint>& endpoints) : endpoints_(endpoints) {
    for (auto& e : endpoints_) {
      e.condition->set_enabled_statuses(e.writer ? StatusMask::publication_matched()
                                                 : StatusMask::subscription_matched());
    }
  }
  ~WakeOnMatches() {
    for (auto& e : endpoints_) e.condition->set_enabled_statuses(data_mask(e.wakes_on_data));
  }
  // `ready()` may read only some of the counts; the others must not stay triggered.
  void reset() {
    for (auto& e : endpoints_) {
      if (e.writer) {
        PublicationMatchedStatus s;
        e.writer->get_publication_matched_status(s);
      } else {
        SubscriptionMatchedStatus s;
        e.reader->get_subscription_matched_status(s);
      }
    }
  }

 private:
  std::vector<Endpoint>& endpoints_;
};

bool DdsNode::wait_for_matches(const std::function<bool()>& ready, std::chrono::milliseconds timeout,
                               OnStop on_stop) {
  using clock = std::chrono::steady_clock;
  const auto deadline = clock::now() + timeout;
  WakeOnMatches wake_on_matches(endpoints_);
  bool result = false;
  while (true) {
    wake_on_matches.reset();
    if (ready()) {
      result = true;
      break;
    }
    if (on_stop == OnStop::kReturn && stopping_) break;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - clock::now());
    if (left.count() <= 0) break;
    // stopping_ is what a stoppable wait checks; the guard only wakes one in progress.
    if (on_stop == OnStop::kKeepWaiting) stop_condition_.set_trigger_value(false);
    waitset_.wait(active_, to_duration(left));
  }
  if (stopping_) stop_condition_.set_trigger_value(true);
  return result;
}

std::vector<std::string> DdsNode::wait_for_all_acknowledgments(std::chrono::milliseconds timeout) {
  using clock = std::chrono::steady_clock;
  const auto deadline = clock::now() + timeout;
  std::vector<std::string> unacknowledged;
  for (const auto& e : endpoints_) {
    if (!e.writer) continue;
    const auto left =
        std::max(std::chrono::milliseconds(0),
                 std::chrono::duration_cast<std::chrono::milliseconds>(deadline - clock::now()));
    // Returns at once when nothing is outstanding or no reader is matched.
    if (e.writer->wait_for_acknowledgments(to_duration(left)) != ReturnCode_t::RETCODE_OK)
      unacknowledged.push_back(e.writer->get_topic()->get_name());
  }
  return unacknowledged;
}

void DdsNode::stop() {
  stopping_ = true;
  stop_condition_.set_trigger_value(true);
}

}  // namespace usv::dds
