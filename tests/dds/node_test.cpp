// DdsNode's one WaitSet: what wakes wait() and wait_for_matches(), and what does not.
#include "usv/dds/node.hpp"

#include <gtest/gtest.h>

#include <future>
#include <thread>

#include "support/test_domain.hpp"
#include "usv/dds/qos.hpp"
#include "usv/dds/rosout.hpp"
#include "usv_msgs/msg/MoveCommandPubSubTypes.h"

using namespace std::chrono_literals;
using Cmd = usv_msgs::msg::MoveCommandPubSubType;
using usv::dds::DdsNode;
using Clock = std::chrono::steady_clock;

namespace {

constexpr const char* kTopic = "rt/usv_test/node";

int domain() { return usv::testing::claim_domain(0); }

std::chrono::milliseconds since(Clock::time_point t) {
  return std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - t);
}

// Another participant with a writer on kTopic, 100 ms from now, until `seen` is set.
std::future<void> writer_in_a_while(std::future<void> seen) {
  return std::async(std::launch::async, [seen = std::move(seen)] {
    std::this_thread::sleep_for(100ms);
    DdsNode pub("pub", domain());
    pub.make_writer<Cmd>(kTopic, usv::dds::profiles::kLockstepWriter);
    seen.wait_for(10s);
  });
}

}  // namespace

TEST(DdsNode, WaitForMatchesReturnsOnceAWriterAppears) {
  DdsNode sub("sub", domain());
  auto reader = sub.make_reader<Cmd>(kTopic, usv::dds::profiles::kLockstepReader);
  std::promise<void> seen;
  auto later = writer_in_a_while(seen.get_future());
  const auto start = Clock::now();
  EXPECT_TRUE(sub.wait_for_matches([&] { return reader.matched() > 0; }, 10s));
  EXPECT_LT(since(start), 10s);
  seen.set_value();
}

TEST(DdsNode, WaitWakesWhenAReaderHasData) {
  DdsNode pub("pub", domain()), sub("sub", domain());
  auto writer = pub.make_writer<Cmd>(kTopic, usv::dds::profiles::kLockstepWriter);
  auto reader = sub.make_reader<Cmd>(kTopic, usv::dds::profiles::kLockstepReader);
  ASSERT_TRUE(pub.wait_for_matches([&] { return writer.matched() > 0; }, 10s));
  ASSERT_TRUE(sub.wait_for_matches([&] { return reader.matched() > 0; }, 10s));
  usv_msgs::msg::MoveCommand cmd;
  cmd.step(7);
  writer.write(cmd);
  ASSERT_TRUE(sub.wait(10s));
  usv_msgs::msg::MoveCommand got;
  ASSERT_TRUE(reader.take(got));
  EXPECT_EQ(got.step(), 7u);
}

TEST(DdsNode, WaitTimesOutOnAReaderItStoppedWakingOnEvenWithDataUntaken) {
  DdsNode pub("pub", domain()), sub("sub", domain());
  auto writer = pub.make_writer<Cmd>(kTopic, usv::dds::profiles::kLatchedWriter);
  auto reader = sub.make_reader<Cmd>(kTopic, usv::dds::profiles::kLatchedReader);
  writer.write(usv_msgs::msg::MoveCommand());
  ASSERT_TRUE(sub.wait(10s));  // the sample is there, and stays untaken
  sub.stop_waking_on(reader);
  const auto start = Clock::now();
  EXPECT_FALSE(sub.wait(200ms));
  EXPECT_GE(since(start), 150ms);
}

TEST(DdsNode, WaitForMatchesIsNotWokenByDataLeftUntaken) {
  DdsNode pub("pub", domain()), sub("sub", domain());
  auto writer = pub.make_writer<Cmd>(kTopic, usv::dds::profiles::kLatchedWriter);
  sub.make_reader<Cmd>(kTopic, usv::dds::profiles::kLatchedReader);
  writer.write(usv_msgs::msg::MoveCommand());
  ASSERT_TRUE(sub.wait(10s));
  int checks = 0;
  EXPECT_FALSE(sub.wait_for_matches([&] { return ++checks < 0; }, 300ms));
  EXPECT_LT(checks, 10);       // woken by matches only: not once per spin of a triggered WaitSet
  EXPECT_TRUE(sub.wait(0ms));  // and the data still wakes wait() afterwards
}

TEST(DdsNode, StopEndsAWaitAndEveryStoppableWaitAfterIt) {
  DdsNode node("node", domain());
  auto stopper = std::async(std::launch::async, [&] {
    std::this_thread::sleep_for(100ms);
    node.stop();
  });
  const auto start = Clock::now();
  EXPECT_FALSE(node.wait(10s));
  EXPECT_LT(since(start), 5s);
  EXPECT_FALSE(node.wait_for_matches([] { return false; }, 10s));
  EXPECT_LT(since(start), 5s);
}

TEST(DdsNode, WaitForMatchesCanKeepWaitingAfterStopForALastFlush) {
  DdsNode sub("sub", domain());
  auto reader = sub.make_reader<Cmd>(kTopic, usv::dds::profiles::kLockstepReader);
  sub.stop();
  std::promise<void> seen;
  auto later = writer_in_a_while(seen.get_future());
  EXPECT_TRUE(sub.wait_for_matches([&] { return reader.matched() > 0; }, 10s,
                                   DdsNode::OnStop::kKeepWaiting));
  seen.set_value();
  EXPECT_FALSE(sub.wait(10ms));  // still stopped
}

// At a graph's end the logger leaves first. A node's last flush of /rosout must not then
// wait its whole budget for a reader that is gone: that kept secured nodes past the
// launcher's grace period.
TEST(RosoutLogger, DoesNotWaitOnItsWayOutForReadersThatHaveLeft) {
  DdsNode node("node", domain());
  usv::dds::RosoutLogger log(node);
  {
    DdsNode logger("logger", domain());
    auto reader = logger.make_reader<rcl_interfaces::msg::LogPubSubType>(
        usv::dds::topics::kRosout, usv::dds::profiles::kRosoutReader);
    ASSERT_TRUE(logger.wait_for_matches([&] { return reader.matched() > 0; }, 10s));
    log.info("hello");
    log.flush(5s);  // matched: waits only for the acknowledgment
  }
  std::this_thread::sleep_for(1s);  // the reader's participant is gone: let the unmatch arrive
  const auto t = Clock::now();
  log.flush(5s);
  EXPECT_LT(since(t), 1000ms);
}

TEST(RosoutLogger, WaitsForAReaderThatHasNotYetCome) {
  DdsNode node("node", domain());
  usv::dds::RosoutLogger log(node);
  const auto t = Clock::now();
  log.flush(700ms);  // nobody yet: the whole budget, for a late logger
  EXPECT_GE(since(t), 650ms);
}
