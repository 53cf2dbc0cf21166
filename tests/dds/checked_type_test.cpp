#include "usv/dds/checked_type.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "nav_msgs/msg/OccupancyGridPubSubTypes.h"
#include "usv_msgs/msg/EpisodeEventPubSubTypes.h"

using eprosima::fastrtps::rtps::SerializedPayload_t;
using Grid = nav_msgs::msg::OccupancyGridPubSubType;

namespace {

SerializedPayload_t payload_of(const std::vector<std::uint8_t>& bytes) {
  SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  return payload;
}

std::vector<std::uint8_t> serialized_grid() {
  Grid type;
  nav_msgs::msg::OccupancyGrid grid;
  grid.header().frame_id("map");
  grid.info().width(2);
  grid.info().height(1);
  grid.data({0, 100});
  SerializedPayload_t payload(type.getSerializedSizeProvider(&grid)());
  EXPECT_TRUE(type.serialize(&grid, &payload));
  return {payload.data, payload.data + payload.length};
}

}  // namespace

TEST(CheckedType, DecodesAWellFormedSampleAsTheGeneratedTypeDoes) {
  usv::dds::CheckedType<Grid> type;
  nav_msgs::msg::OccupancyGrid grid;
  auto payload = payload_of(serialized_grid());
  ASSERT_TRUE(type.deserialize(&payload, &grid));
  EXPECT_EQ(grid.header().frame_id(), "map");
  EXPECT_EQ(grid.data(), (std::vector<std::int8_t>{0, 100}));
}

// Found while writing fuzz_cdr: an encapsulation kind other than CDR big/little endian makes fastcdr
// throw BadParamException, which fastddsgen's deserialize() does not catch, so it escaped
// DataReader::take() and ended the node.
TEST(CheckedType, RejectsAnUnknownEncapsulationInsteadOfThrowing) {
  std::vector<std::uint8_t> bytes = serialized_grid();
  bytes[1] = 0x07;
  nav_msgs::msg::OccupancyGrid grid;
  Grid generated;
  auto raw = payload_of(bytes);
  EXPECT_ANY_THROW(generated.deserialize(&raw, &grid));
  usv::dds::CheckedType<Grid> checked;
  auto payload = payload_of(bytes);
  EXPECT_FALSE(checked.deserialize(&payload, &grid));
}

TEST(CheckedType, RejectsASequenceLongerThanThePayload) {
  std::vector<std::uint8_t> bytes = serialized_grid();
  // The data sequence's length is the 4 bytes before its 2 elements, at the end.
  const std::size_t length_at = bytes.size() - 6;
  bytes[length_at] = 0xff;
  bytes[length_at + 1] = 0xff;
  bytes[length_at + 2] = 0xff;
  bytes[length_at + 3] = 0x7f;
  usv::dds::CheckedType<Grid> type;
  nav_msgs::msg::OccupancyGrid grid;
  auto payload = payload_of(bytes);
  EXPECT_FALSE(type.deserialize(&payload, &grid));
}

// fastcdr refuses a boolean byte other than 0 and 1 with BadParamException (EpisodeEvent's
// last_episode): also a false, not an exception.
TEST(CheckedType, RejectsABooleanThatIsNeitherZeroNorOne) {
  usv_msgs::msg::EpisodeEventPubSubType generated;
  auto encode = [&generated](bool last) {
    usv_msgs::msg::EpisodeEvent event;
    event.last_episode(last);
    SerializedPayload_t payload(generated.getSerializedSizeProvider(&event)());
    EXPECT_TRUE(generated.serialize(&event, &payload));
    return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
  };
  std::vector<std::uint8_t> bytes = encode(false);
  const std::vector<std::uint8_t> last = encode(true);
  ASSERT_EQ(bytes.size(), last.size());
  std::size_t at = 0;
  while (at < bytes.size() && bytes[at] == last[at]) ++at;
  ASSERT_LT(at, bytes.size());
  bytes[at] = 2;
  usv::dds::CheckedType<usv_msgs::msg::EpisodeEventPubSubType> checked;
  usv_msgs::msg::EpisodeEvent event;
  auto payload = payload_of(bytes);
  EXPECT_FALSE(checked.deserialize(&payload, &event));
}
