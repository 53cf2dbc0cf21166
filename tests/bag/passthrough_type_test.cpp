// A typed Fast DDS writer and a pass-through reader (and the reverse) in one process, on two
// participants: the pass-through side must see and send exactly the typed side's bytes.
#include "usv/bag/passthrough_type.hpp"

#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <stdexcept>
#include <thread>

#include "bag_test_msgs/msg/Sample.h"
#include "bag_test_msgs/msg/SamplePubSubTypes.h"
#include "support/test_domain.hpp"

namespace usv::bag {
namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::SerializedPayload_t;

// One participant with one topic, torn down in reverse order of creation.
class Side {
 public:
  Side(int domain, dds::TypeSupport type, const std::string& topic_name) {
    participant_ = dds::DomainParticipantFactory::get_instance()->create_participant(
        domain, dds::PARTICIPANT_QOS_DEFAULT);
    if (participant_ == nullptr) throw std::runtime_error("create_participant failed");
    if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("register_type failed");
    }
    topic_ = participant_->create_topic(topic_name, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    if (topic_ == nullptr) throw std::runtime_error("create_topic failed");
  }
  ~Side() {
    if (publisher_ != nullptr) {
      publisher_->delete_contained_entities();
      participant_->delete_publisher(publisher_);
    }
    if (subscriber_ != nullptr) {
      subscriber_->delete_contained_entities();
      participant_->delete_subscriber(subscriber_);
    }
    participant_->delete_topic(topic_);
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }

  dds::DataWriter* writer() {
    publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
    qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
    qos.history().kind = dds::KEEP_ALL_HISTORY_QOS;
    dds::DataWriter* w = publisher_->create_datawriter(topic_, qos);
    if (w == nullptr) throw std::runtime_error("create_datawriter failed");
    return w;
  }
  dds::DataReader* reader() {
    subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
    dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
    qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
    qos.history().kind = dds::KEEP_ALL_HISTORY_QOS;
    dds::DataReader* r = subscriber_->create_datareader(topic_, qos);
    if (r == nullptr) throw std::runtime_error("create_datareader failed");
    return r;
  }

 private:
  dds::DomainParticipant* participant_ = nullptr;
  dds::Topic* topic_ = nullptr;
  dds::Publisher* publisher_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;
};

// A domain of its own per process, so parallel test runs do not see each other.
int test_domain() { return usv::testing::claim_domain(); }

bool wait_matched(dds::DataWriter* writer) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(15);
  dds::PublicationMatchedStatus status;
  while (std::chrono::steady_clock::now() < deadline) {
    writer->get_publication_matched_status(status);
    if (status.current_count > 0) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

template <typename T>
bool take_one(dds::DataReader* reader, T& out) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  dds::SampleInfo info;
  while (std::chrono::steady_clock::now() < deadline) {
    reader->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 100'000'000));
    if (reader->take_next_sample(&out, &info) == ReturnCode_t::RETCODE_OK && info.valid_data) {
      return true;
    }
  }
  return false;
}

bag_test_msgs::msg::Sample make_sample(std::uint32_t seq) {
  bag_test_msgs::msg::Sample s;
  s.seq(seq);
  s.label("buoy-" + std::to_string(seq));
  s.value(-12.75 + seq);
  s.blob(std::vector<std::uint8_t>{1, 2, 3, static_cast<std::uint8_t>(seq)});
  s.stamp(1'700'000'000'123'456'789ull + seq);
  s.readings(std::vector<double>{0.5, 1.5, 2.5});
  return s;
}

std::vector<std::uint8_t> serialize_typed(bag_test_msgs::msg::Sample& s) {
  bag_test_msgs::msg::SamplePubSubType type;
  SerializedPayload_t payload(type.getSerializedSizeProvider(&s)());
  EXPECT_TRUE(type.serialize(&s, &payload));
  return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
}

TEST(PassthroughType, ReceivesExactlyTheBytesATypedWriterSent) {
  const std::string topic = "bag_passthrough_in_" + std::to_string(::getpid());
  dds::TypeSupport typed(new bag_test_msgs::msg::SamplePubSubType());
  const std::string type_name = typed.get_type_name();
  EXPECT_EQ(type_name, "bag_test_msgs::msg::dds_::Sample_");
  Side publisher_side(test_domain(), typed, topic);
  Side recorder_side(test_domain(), dds::TypeSupport(new PassthroughType(type_name)), topic);
  dds::DataReader* reader = recorder_side.reader();
  dds::DataWriter* writer = publisher_side.writer();
  ASSERT_TRUE(wait_matched(writer));

  for (std::uint32_t i = 0; i < 3; ++i) {
    bag_test_msgs::msg::Sample sample = make_sample(i);
    const std::vector<std::uint8_t> expected = serialize_typed(sample);
    ASSERT_TRUE(writer->write(&sample));
    SerializedSample received;
    ASSERT_TRUE(take_one(reader, received)) << "sample " << i;
    EXPECT_EQ(received.bytes, expected) << "sample " << i;
    ASSERT_GE(received.bytes.size(), 4u);
    EXPECT_EQ(received.bytes[0], 0x00);  // XCDR1 little endian
    EXPECT_EQ(received.bytes[1], 0x01);
  }
}

TEST(PassthroughType, RepublishesBytesThatATypedReaderDecodesToTheOriginalSample) {
  const std::string topic = "bag_passthrough_out_" + std::to_string(::getpid());
  dds::TypeSupport typed(new bag_test_msgs::msg::SamplePubSubType());
  const std::string type_name = typed.get_type_name();
  Side player_side(test_domain(), dds::TypeSupport(new PassthroughType(type_name)), topic);
  Side subscriber_side(test_domain(), typed, topic);
  dds::DataReader* reader = subscriber_side.reader();
  dds::DataWriter* writer = player_side.writer();
  ASSERT_TRUE(wait_matched(writer));

  bag_test_msgs::msg::Sample original = make_sample(41);
  SerializedSample recorded{serialize_typed(original)};
  ASSERT_TRUE(writer->write(&recorded));
  bag_test_msgs::msg::Sample decoded;
  ASSERT_TRUE(take_one(reader, decoded));
  EXPECT_EQ(decoded, original);
  EXPECT_EQ(serialize_typed(decoded), recorded.bytes);
}

TEST(PassthroughType, RefusesASampleWithoutAnEncapsulationHeader) {
  PassthroughType type("x");
  SerializedSample sample{{0x00, 0x01}};
  SerializedPayload_t payload(64);
  EXPECT_FALSE(type.serialize(&sample, &payload));
}

}  // namespace
}  // namespace usv::bag
