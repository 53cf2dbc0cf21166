#include "sample_queue.hpp"

#include <iterator>
#include <utility>

namespace usv::bag {

SampleQueue::SampleQueue(Options options, Consumer consumer, std::function<void()> on_error)
    : options_(options), consumer_(std::move(consumer)), on_error_(std::move(on_error)) {}

SampleQueue::~SampleQueue() { stop(); }

void SampleQueue::start() {
  thread_ = std::thread([this] {
    try {
      write_until_stopped();
    } catch (...) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        error_ = std::current_exception();
      }
      room_.notify_all();
      if (on_error_) on_error_();
    }
  });
}

void SampleQueue::push(std::vector<RecordedSample>& samples) {
  std::unique_lock<std::mutex> lock(mutex_);
  room_.wait(lock, [&] { return queued_bytes_ < options_.max_bytes || error_; });
  if (!error_) {
    for (const RecordedSample& s : samples) queued_bytes_ += s.bytes.size() + sizeof s;
    queued_.insert(queued_.end(), std::make_move_iterator(samples.begin()),
                   std::make_move_iterator(samples.end()));
  }
  samples.clear();
  const bool chunk_ready = queued_bytes_ >= options_.wake_bytes;
  lock.unlock();
  if (chunk_ready) ready_.notify_one();
}

void SampleQueue::stop() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    no_more_samples_ = true;
  }
  ready_.notify_one();
  thread_.join();
}

void SampleQueue::rethrow_error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (error_) std::rethrow_exception(error_);
}

// Ends once stop() has said no more samples will come and the queue is empty.
void SampleQueue::write_until_stopped() {
  std::vector<RecordedSample> batch;
  for (;;) {
    bool last = false;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      ready_.wait_for(lock, options_.period,
                      [&] { return queued_bytes_ >= options_.wake_bytes || no_more_samples_; });
      batch.swap(queued_);
      queued_bytes_ = 0;
      last = no_more_samples_ && batch.empty();
    }
    room_.notify_all();
    consumer_(batch);
    batch.clear();
    if (last) return;
  }
}

}  // namespace usv::bag
