#include "usv/bag/recorder.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "sample_queue.hpp"
#include "split_writer.hpp"
#include "topic_subscriber.hpp"
#include "usv/bag/idl_schemas.hpp"

namespace usv::bag {

namespace fs = std::filesystem;

namespace {

// How long the recorder thread waits for discovery or data before looking at `stopping` again.
constexpr std::chrono::milliseconds kWaitTimeout{100};

}  // namespace

// Wires the three parts: the subscriber takes samples on the recorder thread (run()'s caller)
// and pushes them into the queue, whose file thread hands them to the split writer; topics go
// from the subscriber to the split writer directly, so a channel is in the file as soon as its
// reader exists. Each part has its own lock and none calls another while holding it.
struct Recorder::Impl final : SampleSink {
  explicit Impl(RecorderOptions o) : options(std::move(o)) {
    // Checked before the folder is created, and the folder before any DDS entity.
    TopicFilter filter(options.all_topics, options.topics, options.include_regex,
                       options.exclude_regex);
    SplitWriterOptions so;
    so.folder = options.output;
    so.compression = options.compression;
    so.max_bytes = options.max_bag_size;
    so.max_duration_s = options.max_bag_duration_s;
    WriterOptions wo;
    wo.compression = options.compression;
    wo.chunk_size = options.chunk_size;
    // The ros2 profile promises ros2msg schemas and offered_qos_profiles (spec, profiles).
    if (options.schema_encoding == SchemaEncoding::kRos2Msg) wo.profile = "ros2";
    writer = std::make_unique<SplitWriter>(so, mcap_files(wo), [this] { return topic_stats(); });

    SampleQueue::Options qo;
    qo.wake_bytes = options.chunk_size;
    queue = std::make_unique<SampleQueue>(
        qo,
        [this](std::vector<RecordedSample>& batch) {
          if (!batch.empty()) writer->write(batch);
          writer->split_if_due();
        },
        [this] { stop(); });
    subscriber = std::make_unique<TopicSubscriber>(options.domain_id, std::move(filter), *this);
  }

  // The file thread first, so that what it writes is all written; the participant; the file.
  ~Impl() override {
    queue->stop();
    subscriber.reset();
  }

  // The subscriber describes a topic with its omgidl text; the schema the files carry is chosen
  // here, where the option is known.
  TopicId add_topic(const TopicChannel& channel) override {
    TopicChannel c = channel;
    c.schema_encoding = options.schema_encoding;
    if (c.schema_encoding == SchemaEncoding::kRos2Msg && c.schema_text)
      c.schema_text = ros2msg_schema_text(c.ros_type_name);
    return writer->add_topic(std::move(c));
  }
  void update_topic_qos(TopicId topic, const ChannelQos& qos) override {
    writer->update_topic_qos(topic, qos);
  }
  void push(std::vector<RecordedSample>& samples) override { queue->push(samples); }

  std::vector<TopicRecordStats> topic_stats() const {
    return subscriber ? subscriber->topics() : std::vector<TopicRecordStats>{};
  }

  void stop() {
    stopping = true;
    if (subscriber) subscriber->wake();
  }

  const RecorderOptions options;
  std::atomic<bool> stopping{false};
  // Built in this order by the constructor; each one's pointer is set before the next uses it.
  std::unique_ptr<SplitWriter> writer;
  std::unique_ptr<SampleQueue> queue;
  std::unique_ptr<TopicSubscriber> subscriber;
};

Recorder::Recorder(RecorderOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}

Recorder::~Recorder() = default;

void Recorder::run() {
  Impl& m = *impl_;
  m.queue->start();
  // However run() ends, the file thread writes what was queued and stops.
  struct StopQueue {
    SampleQueue& queue;
    ~StopQueue() { queue.stop(); }
  } stop_queue{*m.queue};
  while (!m.stopping) {
    const std::size_t taken = m.subscriber->wait_and_take(kWaitTimeout);
    // Let the next batch gather instead of waking for every sample (RecorderOptions::batch_wait).
    if (taken > 0 && m.options.batch_wait.count() > 0 && !m.stopping)
      std::this_thread::sleep_for(m.options.batch_wait);
  }
  m.subscriber->take_all();
  m.queue->stop();
  m.queue->rethrow_error();
  m.writer->close();
}

void Recorder::stop() { impl_->stop(); }

RecordSummary Recorder::summary() const {
  RecordSummary s;
  s.files = impl_->writer->files();
  s.topics = impl_->subscriber->topics();
  s.peers = impl_->subscriber->peer_report();
  for (const TopicRecordStats& t : s.topics) {
    s.messages += t.messages;
    s.lost += t.missing();
  }
  return s;
}

std::vector<std::string> bag_files(const std::string& path) {
  // The error_code overloads: a path the file system refuses (a name over NAME_MAX, a folder
  // without read or search permission) is named with the reason, not called missing or left
  // to escape as filesystem_error.
  std::error_code ec;
  const bool exists = fs::exists(path, ec);
  if (ec) throw std::runtime_error(path + ": cannot be looked up: " + ec.message());
  if (!exists) throw std::runtime_error(path + ": no such file or folder");
  if (!fs::is_directory(path, ec)) return {path};
  std::vector<std::pair<long long, std::string>> found;
  fs::directory_iterator entries(path, ec);
  if (ec) throw std::runtime_error(path + ": cannot list the folder: " + ec.message());
  for (const auto& entry : entries) {
    if (entry.path().extension() != ".mcap") continue;
    const std::string stem = entry.path().stem().string();
    const std::size_t underscore = stem.rfind('_');
    long long index = -1;
    if (underscore != std::string::npos) {
      try {
        index = std::stoll(stem.substr(underscore + 1));
      } catch (...) {
      }
    }
    found.emplace_back(index, entry.path().string());
  }
  if (found.empty()) throw std::runtime_error(path + ": folder holds no .mcap file");
  std::sort(found.begin(), found.end());
  std::vector<std::string> out;
  for (auto& f : found) out.push_back(f.second);
  return out;
}

}  // namespace usv::bag
