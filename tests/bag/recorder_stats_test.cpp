// How the recorder turns its loss counters into the one "lost" figure it reports.
#include <gtest/gtest.h>

#include "usv/bag/recorder.hpp"

using usv::bag::TopicRecordStats;

using usv::bag::Reliability;

TopicRecordStats stats(std::uint64_t lost, std::uint64_t rejected, std::uint64_t gaps,
                       Reliability reliability = Reliability::kBestEffort) {
  TopicRecordStats s;
  s.qos.reliability = reliability;
  s.lost = lost;
  s.rejected = rejected;
  s.sequence_gaps = gaps;
  return s;
}

TEST(RecorderStats, SampleLostAndTheSameSequenceGapsCountOnce) {
  // A best-effort reader raises SAMPLE_LOST for the gaps the recorder also counts.
  EXPECT_EQ(stats(2823, 0, 2823).missing(), 2823u);
}

TEST(RecorderStats, ReportsTheLargerCounterWhenOneSeesMore) {
  EXPECT_EQ(stats(3, 1, 7).missing(), 7u);  // samples a writer skipped with a GAP
  EXPECT_EQ(stats(9, 0, 4).missing(), 9u);  // losses after the last received sample
  EXPECT_EQ(stats(2, 3, 4).missing(), 5u);  // rejected samples add to SAMPLE_LOST
  EXPECT_EQ(stats(0, 0, 0).missing(), 0u);
}

TEST(RecorderStats, RejectedSamplesOfAReliableTopicAreSentAgainSoNotMissing) {
  // bench_record with a 500-sample reader history: 8 449 rejected, all 10 000 in the file.
  EXPECT_EQ(stats(0, 8449, 0, Reliability::kReliable).missing(), 0u);
  EXPECT_EQ(stats(2, 8449, 3, Reliability::kReliable).missing(), 3u);
}
