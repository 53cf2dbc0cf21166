// The recorder's sample queue and its file thread, with a consumer that records what it gets.
#include "sample_queue.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <future>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace usv::bag {
namespace {

using namespace std::chrono_literals;

std::vector<RecordedSample> samples(Timestamp first, int count, std::size_t size = 16) {
  std::vector<RecordedSample> out;
  for (int i = 0; i < count; ++i) {
    RecordedSample s;
    s.log_time = first + static_cast<Timestamp>(i);
    s.bytes.assign(size, 0);
    out.push_back(std::move(s));
  }
  return out;
}

// What the file thread was handed, readable from the test's thread.
struct Consumed {
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<Timestamp> log_times;
  int calls = 0;

  SampleQueue::Consumer consumer() {
    return [this](std::vector<RecordedSample>& batch) {
      std::lock_guard<std::mutex> lock(mutex);
      for (const RecordedSample& s : batch) log_times.push_back(s.log_time);
      ++calls;
      changed.notify_all();
    };
  }
  bool wait_for_samples(std::size_t n, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex);
    return changed.wait_for(lock, timeout, [&] { return log_times.size() >= n; });
  }
};

SampleQueue::Options slow_period() {
  SampleQueue::Options o;
  o.period = std::chrono::milliseconds(60'000);  // the test decides when the thread wakes
  return o;
}

TEST(SampleQueue, HandsSamplesToTheConsumerInPushOrder) {
  Consumed got;
  SampleQueue queue({}, got.consumer());
  queue.start();
  std::vector<Timestamp> expected;
  for (int batch = 0; batch < 50; ++batch) {
    auto s = samples(static_cast<Timestamp>(batch * 10), 10);
    for (const auto& x : s) expected.push_back(x.log_time);
    queue.push(s);
    EXPECT_TRUE(s.empty());                                // moved in
    if (batch % 7 == 0) std::this_thread::sleep_for(3ms);  // let some batches be split up
  }
  queue.stop();
  EXPECT_EQ(got.log_times, expected);
}

TEST(SampleQueue, DrainsEverythingPushedBeforeStop) {
  Consumed got;
  SampleQueue queue(slow_period(), got.consumer());
  queue.start();
  auto s = samples(1, 1000);
  queue.push(s);
  queue.stop();  // long before the period ends
  EXPECT_EQ(got.log_times.size(), 1000u);
  queue.stop();  // idempotent
}

TEST(SampleQueue, CallsTheConsumerEveryPeriodEvenWithNothingQueued) {
  Consumed got;
  SampleQueue::Options o;
  o.period = 5ms;
  SampleQueue queue(o, got.consumer());
  queue.start();
  std::this_thread::sleep_for(200ms);
  queue.stop();
  EXPECT_GE(got.calls, 3);  // a duration split is checked on these calls
  EXPECT_TRUE(got.log_times.empty());
}

TEST(SampleQueue, WakesTheFileThreadEarlyOnceAChunkIsQueued) {
  Consumed got;
  SampleQueue::Options o = slow_period();
  o.wake_bytes = 4096;
  SampleQueue queue(o, got.consumer());
  queue.start();
  auto small = samples(1, 1);
  queue.push(small);
  EXPECT_FALSE(got.wait_for_samples(1, 100ms));  // below wake_bytes: waits for the period
  auto big = samples(2, 1, 8192);
  queue.push(big);
  EXPECT_TRUE(got.wait_for_samples(2, 10s));
  queue.stop();
}

TEST(SampleQueue, PushWaitsWhileTheQueueIsFull) {
  Consumed got;
  SampleQueue::Options o = slow_period();
  o.max_bytes = 1000;
  o.wake_bytes = 1u << 30;
  SampleQueue queue(o, got.consumer());
  auto first = samples(1, 1, 2000);
  queue.push(first);  // over the limit: the next push waits for the file thread
  auto second_push = std::async(std::launch::async, [&] {
    auto second = samples(2, 1);
    queue.push(second);
  });
  EXPECT_EQ(second_push.wait_for(100ms), std::future_status::timeout);
  queue.start();
  queue.stop();  // the thread takes the first batch, which makes room
  second_push.wait();
  queue.rethrow_error();
  // The second sample may have come after the thread's last look; stop() was called first.
  EXPECT_GE(got.log_times.size(), 1u);
}

TEST(SampleQueue, AfterTheConsumerFailsPushDropsSamplesAndTheErrorIsRethrown) {
  std::atomic<int> errors{0};
  SampleQueue queue(
      slow_period(),
      [](std::vector<RecordedSample>& batch) {
        if (!batch.empty()) throw std::runtime_error("disk full");
      },
      [&] { ++errors; });
  queue.start();
  auto s = samples(1, 3);
  queue.push(s);
  queue.stop();
  EXPECT_EQ(errors, 1);
  auto more = samples(10, 3);
  queue.push(more);  // returns at once, dropped
  EXPECT_TRUE(more.empty());
  EXPECT_THROW(queue.rethrow_error(), std::runtime_error);
}

}  // namespace
}  // namespace usv::bag
