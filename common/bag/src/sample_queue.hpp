#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "recording_types.hpp"

namespace usv::bag {

// Samples taken but not yet written, and the file thread that writes them. The recorder thread
// pushes what it takes; the file thread swaps the queue out and hands it to a consumer (the
// split writer: chunking, compression, CRCs, file I/O). So writing never delays taking, and
// the DDS readers' histories stay short (Fast DDS searches them linearly per received sample).
//
// Its one mutex guards the queue; the consumer runs without it.
class SampleQueue {
 public:
  struct Options {
    // push() waits while this much is queued (payloads and entries): a recorder that cannot
    // keep up slows reliable writers down (their samples wait in the reader history) instead of
    // growing without bound.
    std::size_t max_bytes = 256u << 20;
    // The file thread wakes early once this much is queued (a chunk's worth). Waking it per
    // pushed batch cost more (thread hand-offs on a busy machine) than writing saved.
    std::size_t wake_bytes = 1u << 20;
    // Otherwise it wakes this often, whether anything is queued or not.
    std::chrono::milliseconds period{10};
  };
  // Called on the file thread at every wake-up with what was queued, in push order; the batch
  // may be empty (a duration split is checked then). What it throws stops the file thread.
  using Consumer = std::function<void(std::vector<RecordedSample>& batch)>;

  // `on_error` is called on the file thread once the consumer has thrown (the recorder stops).
  SampleQueue(Options options, Consumer consumer, std::function<void()> on_error = {});
  // stop()
  ~SampleQueue();
  SampleQueue(const SampleQueue&) = delete;
  SampleQueue& operator=(const SampleQueue&) = delete;

  // Starts the file thread. Once.
  void start();
  // Moves the samples in, leaving `samples` empty. Waits while max_bytes are queued; once the
  // file thread has failed it drops them instead (rethrow_error() reports why).
  void push(std::vector<RecordedSample>& samples);
  // Idempotent: afterwards the consumer has had everything pushed before and the thread has
  // ended.
  void stop();
  // After stop(): rethrows what the consumer threw, if it did.
  void rethrow_error() const;

 private:
  void write_until_stopped();

  const Options options_;
  const Consumer consumer_;
  const std::function<void()> on_error_;

  mutable std::mutex mutex_;  // guards everything below
  std::condition_variable ready_, room_;
  std::vector<RecordedSample> queued_;
  std::size_t queued_bytes_ = 0;
  bool no_more_samples_ = false;
  std::exception_ptr error_;  // what stopped the file thread (a full disk, say)

  std::thread thread_;  // started and joined by the pushing thread
};

}  // namespace usv::bag
