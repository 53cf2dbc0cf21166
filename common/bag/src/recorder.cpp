#include "usv/bag/recorder.hpp"

#include <fastdds/rtps/builtin/data/ReaderProxyData.h>
#include <fastdds/rtps/builtin/data/WriterProxyData.h>
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <exception>
#include <fastdds/dds/core/LoanableSequence.hpp>
#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <regex>
#include <stdexcept>
#include <thread>

#include "usv/bag/idl_schemas.hpp"
#include "usv/bag/mcap_writer.hpp"
#include "usv/bag/passthrough_type.hpp"
#include "usv/bag/recorder_qos.hpp"

namespace usv::bag {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
namespace fs = std::filesystem;

namespace {

Timestamp now_ns() {
  return static_cast<Timestamp>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                    std::chrono::system_clock::now().time_since_epoch())
                                    .count());
}

std::string ros_topic_name(const std::string& dds_name) {
  return dds_name.rfind("rt/", 0) == 0 ? dds_name.substr(2) : dds_name;
}

std::string dds_topic_name(const std::string& name) {
  return !name.empty() && name[0] == '/' ? "rt" + name : name;
}

FASTDDS_SEQUENCE(SampleSeq, SerializedSample);

struct Discovery {
  std::string topic;
  std::string type_name;
  ChannelQos qos;
  rtps::GUID_t guid;
  bool from_reader = false;  // announced by a remote reader, not a writer
};

}  // namespace

// One topic: its reader, the channel in the current file, and what was seen.
struct TopicEntry {
  TopicRecordStats stats;
  dds::Topic* topic = nullptr;
  dds::DataReader* reader = nullptr;
  std::optional<std::string> schema_text;
  std::string ros_type_name;
  std::uint16_t channel_id = 0;
  // The last sample of a latched topic, written again at the start of each split file so every
  // file replays on its own.
  std::optional<Message> last_latched;
  std::map<rtps::GUID_t, std::int64_t> last_sequence;  // per writer
};

struct Recorder::Impl : public dds::DomainParticipantListener {
  RecorderOptions options;
  std::string base_name;
  std::optional<std::regex> include, exclude;
  std::set<std::string> explicit_topics;

  dds::DomainParticipant* participant = nullptr;
  rtps::GuidPrefix_t participant_prefix;
  dds::Subscriber* subscriber = nullptr;
  dds::GuardCondition wake;
  std::atomic<bool> stopping{false};

  std::mutex queue_mutex;  // guards `discovered`, filled by the listener thread
  std::deque<Discovery> discovered;

  mutable std::mutex state_mutex;  // guards what summary() reads
  std::map<std::string, TopicEntry> entries;
  std::set<std::string> ignored_topics;
  std::vector<std::string> files;
  std::vector<std::pair<Timestamp, Timestamp>> file_times;
  std::vector<std::uint64_t> file_messages;

  // The file side. Lock order: state_mutex before writer_mutex, never the other way round.
  std::mutex writer_mutex;  // guards `writer`, channel ids and last_latched
  std::unique_ptr<McapWriter> writer;
  Timestamp file_started = 0;
  std::chrono::steady_clock::time_point file_started_steady;  // the file thread's alone

  // Samples taken but not yet written. The recorder thread moves each sample it takes in
  // here; the file thread swaps the queue out and writes it (chunking, compression, CRCs, file
  // I/O). So writing never delays taking, and the DDS readers' histories stay short (Fast DDS
  // searches them linearly per received sample).
  struct Pending {
    TopicEntry* entry;
    Timestamp log_time, publish_time;
    std::vector<std::uint8_t> bytes;
    bool latched;
  };
  // Taking waits while this much is queued: a recorder that cannot keep up slows reliable
  // writers down (their samples wait in the reader history) instead of growing without bound.
  static constexpr std::size_t kMaxPendingBytes = 256u << 20;
  // How often the file thread writes what is queued (and checks for a duration split).
  static constexpr std::chrono::milliseconds kFileThreadPeriod{10};
  std::mutex pending_mutex;
  std::condition_variable pending_ready, pending_room;
  std::vector<Pending> pending;
  std::size_t pending_bytes = 0;  // what `pending` holds, payloads and entries
  bool no_more_samples = false;
  std::exception_ptr file_error;  // what stopped the file thread (a full disk, say)
  std::thread file_thread;

  template <class Qos>
  static ChannelQos channel_qos(const Qos& q) {
    ChannelQos c;
    switch (q.m_durability.kind) {
      case dds::VOLATILE_DURABILITY_QOS:
        c.durability = Durability::kVolatile;
        break;
      case dds::TRANSIENT_LOCAL_DURABILITY_QOS:
        c.durability = Durability::kTransientLocal;
        break;
      case dds::TRANSIENT_DURABILITY_QOS:
        c.durability = Durability::kTransient;
        break;
      case dds::PERSISTENT_DURABILITY_QOS:
        c.durability = Durability::kPersistent;
        break;
    }
    c.reliability = q.m_reliability.kind == dds::RELIABLE_RELIABILITY_QOS
                        ? Reliability::kReliable
                        : Reliability::kBestEffort;
    // Discovery does not carry the writer's history: latched topics are replayed with their
    // last sample (depth 1, what a late joiner of a ROS 2 latched topic expects), others with
    // every sample kept.
    c.history = c.durability == Durability::kVolatile ? History::kKeepAll : History::kKeepLast;
    c.depth = 1;
    return c;
  }

  void queue(Discovery d) {
    {
      std::lock_guard<std::mutex> lock(queue_mutex);
      discovered.push_back(std::move(d));
    }
    wake.set_trigger_value(true);
  }

  void on_publisher_discovery(dds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    if (std::getenv("USV_BAG_DEBUG")) {
      std::fprintf(stderr, "writer discovery status %d topic %s\n", static_cast<int>(info.status),
                   info.info.topicName().c_str());
    }
    if (info.status != rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) return;
    Discovery d;
    d.topic = info.info.topicName().to_string();
    d.type_name = info.info.typeName().to_string();
    d.guid = info.info.guid();
    d.qos = channel_qos(info.info.m_qos);
    queue(std::move(d));
  }

  // A remote reader announces a topic before its writer may exist (the planner's /usv/state
  // reader is up before the simulator starts). Subscribing then, with the reader's QoS (any
  // writer that reader matches, ours matches too), means our reader already exists when the
  // writer appears and is matched with the others: subscribing only on writer discovery loses
  // a volatile topic's first samples to the race between the writer's first write and our
  // reader's creation.
  void on_subscriber_discovery(dds::DomainParticipant*, rtps::ReaderDiscoveryInfo&& info) override {
    if (info.status != rtps::ReaderDiscoveryInfo::DISCOVERED_READER) return;
    if (info.info.guid().guidPrefix == participant_prefix) return;
    Discovery d;
    d.topic = info.info.topicName().to_string();
    d.type_name = info.info.typeName().to_string();
    d.guid = info.info.guid();
    d.qos = channel_qos(info.info.m_qos);
    d.from_reader = true;
    queue(std::move(d));
  }

  bool wanted(const std::string& topic) const {
    const std::string ros = ros_topic_name(topic);
    bool ok = options.all_topics || explicit_topics.count(topic) ||
              (include && (std::regex_search(topic, *include) || std::regex_search(ros, *include)));
    if (ok && exclude && (std::regex_search(topic, *exclude) || std::regex_search(ros, *exclude))) {
      ok = false;
    }
    return ok;
  }

  std::string file_path(std::size_t index) const {
    return (fs::path(options.output) / (base_name + "_" + std::to_string(index) + ".mcap"))
        .string();
  }

  // Called with writer_mutex held.
  void add_channel(TopicEntry& e) {
    std::uint16_t schema_id = 0;
    if (e.schema_text) {
      schema_id =
          writer->add_schema(ros_name_to_idl_scoped(e.ros_type_name), "omgidl", *e.schema_text);
    }
    KeyValueMap metadata;
    write_qos(e.stats.qos, metadata);
    metadata[kDdsTypeNameKey] = e.stats.dds_type_name;
    metadata[kRosTypeNameKey] = e.ros_type_name;
    e.channel_id = writer->add_channel(schema_id, e.stats.topic, "cdr", metadata);
  }

  // open_file and close_file: called with state_mutex and writer_mutex held.
  void open_file() {
    WriterOptions wo;
    wo.compression = options.compression;
    wo.chunk_size = options.chunk_size;
    const std::string path = file_path(files.size());
    writer = std::make_unique<McapWriter>(path, wo);
    files.push_back(path);
    file_times.emplace_back(0, 0);
    file_messages.push_back(0);
    file_started = now_ns();
    file_started_steady = std::chrono::steady_clock::now();
    for (auto& [name, e] : entries) {
      if (!e.reader) continue;
      add_channel(e);
      if (e.last_latched) {
        Message m = *e.last_latched;
        m.channel_id = e.channel_id;
        writer->write(m.channel_id, m.log_time, m.publish_time, m.data.data(), m.data.size());
      }
    }
  }

  void close_file() {
    if (!writer) return;
    writer->close();
    const Statistics& s = writer->statistics();
    file_times.back() = {s.message_start_time, s.message_end_time};
    writer.reset();
  }

  void write_metadata_file() const {
    const fs::path path = fs::path(options.output) / "metadata.yaml";
    std::ofstream out(path.string() + ".tmp");
    out << "# usv bag record: the files of this recording, in order.\n";
    out << "storage_identifier: mcap\ncompression: \"" << to_string(options.compression) << "\"\n";
    out << "files:\n";
    for (std::size_t i = 0; i < files.size(); ++i) {
      out << "  - path: " << fs::path(files[i]).filename().string() << "\n";
      out << "    message_count: " << file_messages[i] << "\n";
      out << "    start_time_ns: " << file_times[i].first << "\n";
      out << "    end_time_ns: " << file_times[i].second << "\n";
    }
    out << "topics:\n";
    for (const auto& [name, e] : entries) {
      if (!e.reader) continue;
      out << "  - name: " << name << "\n    type: " << e.stats.dds_type_name
          << "\n    message_count: " << e.stats.messages << "\n    lost: " << e.stats.missing()
          << "\n";
    }
    out.close();
    fs::rename(path.string() + ".tmp", path);
  }

  void handle_discoveries() {
    std::deque<Discovery> batch;
    {
      std::lock_guard<std::mutex> lock(queue_mutex);
      batch.swap(discovered);
    }
    for (Discovery& d : batch) {
      if (ignored_topics.count(d.topic)) continue;
      std::lock_guard<std::mutex> lock(state_mutex);
      auto it = entries.find(d.topic);
      if (it != entries.end()) {
        if (!d.from_reader) {
          ++it->second.stats.writers;
          const ChannelQos& have = it->second.stats.qos;
          if ((have.reliability == Reliability::kReliable &&
               d.qos.reliability == Reliability::kBestEffort) ||
              (have.durability == Durability::kVolatile &&
               d.qos.durability != Durability::kVolatile)) {
            std::fprintf(
                stderr,
                "usv bag record: %s: a writer offers other QoS than the topic was subscribed "
                "with; its samples may be missed or not latched\n",
                d.topic.c_str());
          }
          // Subscribed on a reader's announcement: the first writer's QoS is what to replay with.
          if (it->second.stats.writers == 1) it->second.stats.qos = d.qos;
        }
        continue;
      }
      if (!wanted(d.topic)) {
        ignored_topics.insert(d.topic);
        continue;
      }
      create_reader(d);
    }
  }

  void create_reader(const Discovery& d) {
    TopicEntry e;
    e.stats.topic = d.topic;
    e.stats.dds_type_name = d.type_name;
    e.stats.qos = d.qos;
    e.stats.writers = d.from_reader ? 0 : 1;
    e.ros_type_name = ros_name_from_dds_type(d.type_name);
    e.schema_text = omgidl_schema_text(e.ros_type_name);
    e.stats.has_schema = e.schema_text.has_value();

    if (participant->find_type(d.type_name).empty()) {
      dds::TypeSupport type(new PassthroughType(d.type_name, 4096));
      if (type.register_type(participant) != ReturnCode_t::RETCODE_OK) {
        throw std::runtime_error("cannot register pass-through type " + d.type_name);
      }
    }
    e.topic = participant->create_topic(d.topic, d.type_name, dds::TOPIC_QOS_DEFAULT);
    if (!e.topic) {
      // Same topic name with another type: record the first one only.
      ignored_topics.insert(d.topic);
      return;
    }
    const dds::DataReaderQos qos = recorder_reader_qos(d.qos);
    e.reader = subscriber->create_datareader(e.topic, qos);
    if (!e.reader) throw std::runtime_error("cannot create a reader on " + d.topic);
    e.reader->get_statuscondition().set_enabled_statuses(dds::StatusMask::data_available());
    auto [it, inserted] = entries.emplace(d.topic, std::move(e));
    {
      std::lock_guard<std::mutex> lock(writer_mutex);
      add_channel(it->second);
    }
    waitset.attach_condition(it->second.reader->get_statuscondition());
  }

  // The recorder thread's take buffers: our own (not loaned) samples. Fast DDS deserializes
  // into them, and enqueue() moves each sample's bytes into the queue: one copy per sample in
  // all, where a loan would need a second.
  static constexpr int kTakeBatch = 1024;
  SampleSeq take_data{kTakeBatch};
  dds::SampleInfoSeq take_infos{kTakeBatch};

  std::size_t take_all(TopicEntry& e) {
    std::size_t taken = 0;
    // Batches under one lock of the reader: taking one sample at a time hands the reader's
    // mutex back and forth with the receiving thread, a futex wake per sample.
    SampleSeq& data = take_data;
    dds::SampleInfoSeq& infos = take_infos;
    for (;;) {
      // take() appends after a sequence's current length.
      data.length(0);
      infos.length(0);
      if (e.reader->take(data, infos, kTakeBatch) != ReturnCode_t::RETCODE_OK) break;
      taken += infos.length();
      const Timestamp log_time = now_ns();
      bool latched = false;
      {
        std::lock_guard<std::mutex> lock(state_mutex);
        latched = e.stats.qos.durability != Durability::kVolatile;
        for (dds::LoanableCollection::size_type i = 0; i < infos.length(); ++i) {
          const dds::SampleInfo& info = infos[i];
          if (!info.valid_data) continue;
          const std::int64_t seq = info.sample_identity.sequence_number().to64long();
          auto [it, first] = e.last_sequence.emplace(info.sample_identity.writer_guid(), seq);
          if (!first) {
            if (seq > it->second + 1)
              e.stats.sequence_gaps += static_cast<std::uint64_t>(seq - it->second - 1);
            it->second = std::max(it->second, seq);
          }
          ++e.stats.messages;
          e.stats.bytes += data[i].bytes.size();
        }
      }
      enqueue(e, log_time, latched, data, infos);
    }
    dds::SampleLostStatus lost;
    if (e.reader->get_sample_lost_status(lost) == ReturnCode_t::RETCODE_OK) {
      std::lock_guard<std::mutex> lock(state_mutex);
      e.stats.lost = static_cast<std::uint64_t>(lost.total_count);
    }
    dds::SampleRejectedStatus rejected;
    if (e.reader->get_sample_rejected_status(rejected) == ReturnCode_t::RETCODE_OK) {
      std::lock_guard<std::mutex> lock(state_mutex);
      e.stats.rejected = static_cast<std::uint64_t>(rejected.total_count);
    }
    return taken;
  }

  // Leaves the taken samples' byte vectors empty (moved into the queue).
  void enqueue(TopicEntry& e, Timestamp log_time, bool latched, SampleSeq& data,
               const dds::SampleInfoSeq& infos) {
    std::unique_lock<std::mutex> lock(pending_mutex);
    pending_room.wait(lock, [&] { return pending_bytes < kMaxPendingBytes || file_error; });
    if (file_error) return;  // run() reports it
    for (dds::LoanableCollection::size_type i = 0; i < infos.length(); ++i) {
      if (!infos[i].valid_data) continue;
      pending_bytes += data[i].bytes.size() + sizeof(Pending);
      pending.push_back({&e, log_time, static_cast<Timestamp>(infos[i].source_timestamp.to_ns()),
                         std::move(data[i].bytes), latched});
    }
    // Waking the file thread per batch cost more (thread hand-offs on a busy machine) than
    // writing saved; it wakes on its own every kFileThreadPeriod, or for a full chunk.
    const bool chunk_ready = pending_bytes >= options.chunk_size;
    lock.unlock();
    if (chunk_ready) pending_ready.notify_one();
  }

  // The file thread: writes what the recorder thread queued, splits files, and ends once
  // run() has said no more samples will come and the queue is empty.
  void write_queued_samples() {
    std::vector<Pending> batch;
    for (;;) {
      bool last = false;
      {
        std::unique_lock<std::mutex> lock(pending_mutex);
        pending_ready.wait_for(lock, kFileThreadPeriod, [&] {
          return pending_bytes >= options.chunk_size || no_more_samples;
        });
        batch.swap(pending);
        pending_bytes = 0;
        last = no_more_samples && batch.empty();
      }
      pending_room.notify_all();
      if (!batch.empty()) write_batch(batch);
      batch.clear();
      maybe_split();
      if (last) return;
    }
  }

  void write_batch(std::vector<Pending>& batch) {
    {
      std::lock_guard<std::mutex> lock(writer_mutex);
      for (Pending& p : batch) {
        TopicEntry& e = *p.entry;
        writer->write(e.channel_id, p.log_time, p.publish_time, p.bytes.data(), p.bytes.size());
        if (p.latched) {
          Message m;
          m.log_time = p.log_time;
          m.publish_time = p.publish_time;
          m.data = std::move(p.bytes);
          e.last_latched = std::move(m);
        }
      }
    }
    std::lock_guard<std::mutex> lock(state_mutex);
    file_messages.back() += batch.size();
  }

  void start_file_thread() {
    file_thread = std::thread([this] {
      try {
        write_queued_samples();
      } catch (...) {
        {
          std::lock_guard<std::mutex> lock(pending_mutex);
          file_error = std::current_exception();
        }
        pending_room.notify_all();
        stopping = true;
        wake.set_trigger_value(true);
      }
    });
  }

  // Idempotent; after it the file thread has written everything queued.
  void stop_file_thread() {
    if (!file_thread.joinable()) return;
    {
      std::lock_guard<std::mutex> lock(pending_mutex);
      no_more_samples = true;
    }
    pending_ready.notify_one();
    file_thread.join();
  }

  void maybe_split() {
    bool split = false;
    {
      std::lock_guard<std::mutex> lock(writer_mutex);
      if (options.max_bag_size > 0 && writer->bytes_written() >= options.max_bag_size)
        split = true;
    }
    if (options.max_bag_duration_s > 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - file_started_steady)
                .count() >= options.max_bag_duration_s) {
      split = true;
    }
    if (!split) return;
    std::lock_guard<std::mutex> lock(state_mutex);
    std::lock_guard<std::mutex> file_lock(writer_mutex);
    close_file();
    open_file();
    write_metadata_file();
  }

  dds::WaitSet waitset;
};

Recorder::Recorder(RecorderOptions options) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.options = std::move(options);
  if (m.options.output.empty()) throw std::runtime_error("no output path (-o)");
  fs::path out(m.options.output);
  while (!out.empty() && out.filename().empty()) out = out.parent_path();
  m.base_name = out.filename().string();
  if (!m.options.include_regex.empty())
    m.include.emplace(m.options.include_regex, std::regex::ECMAScript);
  if (!m.options.exclude_regex.empty())
    m.exclude.emplace(m.options.exclude_regex, std::regex::ECMAScript);
  for (const auto& t : m.options.topics) m.explicit_topics.insert(dds_topic_name(t));
  if (!m.options.all_topics && m.explicit_topics.empty() && !m.include) {
    throw std::runtime_error("nothing to record: give -a, topics or -e REGEX");
  }

  std::error_code ec;
  if (fs::exists(out, ec)) throw std::runtime_error(out.string() + ": output path already exists");
  if (!fs::create_directories(out, ec) || ec) {
    throw std::runtime_error(out.string() + ": cannot create the output folder: " +
                             (ec ? ec.message() : std::string("unknown error")));
  }
  {
    std::lock_guard<std::mutex> lock(m.state_mutex);
    std::lock_guard<std::mutex> file_lock(m.writer_mutex);
    m.open_file();
    m.write_metadata_file();
  }

  const dds::DomainParticipantQos pqos = recorder_participant_qos("usv_bag_recorder");
  // Created disabled so that no discovery callback is missed between creation and listener.
  dds::DomainParticipantFactoryQos fqos;
  dds::DomainParticipantFactory::get_instance()->get_qos(fqos);
  const bool autoenable = fqos.entity_factory().autoenable_created_entities;
  fqos.entity_factory().autoenable_created_entities = false;
  dds::DomainParticipantFactory::get_instance()->set_qos(fqos);
  m.participant = dds::DomainParticipantFactory::get_instance()->create_participant(
      m.options.domain_id, pqos, &m, dds::StatusMask::none());
  fqos.entity_factory().autoenable_created_entities = autoenable;
  dds::DomainParticipantFactory::get_instance()->set_qos(fqos);
  if (!m.participant) {
    throw std::runtime_error("cannot create a participant on domain " +
                             std::to_string(m.options.domain_id));
  }
  m.participant_prefix = m.participant->guid().guidPrefix;
  if (m.participant->enable() != ReturnCode_t::RETCODE_OK)
    throw std::runtime_error("cannot enable the participant");
  m.subscriber = m.participant->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (!m.subscriber) throw std::runtime_error("cannot create a subscriber");
  m.waitset.attach_condition(m.wake);
}

Recorder::~Recorder() {
  Impl& m = *impl_;
  m.stop_file_thread();
  if (m.participant) {
    m.participant->set_listener(nullptr);
    for (auto& [name, e] : m.entries) {
      if (e.reader) m.waitset.detach_condition(e.reader->get_statuscondition());
    }
    m.participant->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(m.participant);
  }
  if (m.writer) {
    try {
      std::lock_guard<std::mutex> lock(m.state_mutex);
      std::lock_guard<std::mutex> file_lock(m.writer_mutex);
      m.close_file();
    } catch (...) {
    }
  }
}

void Recorder::run() {
  Impl& m = *impl_;
  m.start_file_thread();
  // However run() ends, the file thread writes what was queued and stops.
  struct StopFileThread {
    Impl& m;
    ~StopFileThread() { m.stop_file_thread(); }
  } stop_file_thread{m};
  while (!m.stopping) {
    dds::ConditionSeq active;
    m.waitset.wait(active, eprosima::fastrtps::Duration_t(0, 100000000));
    m.wake.set_trigger_value(false);
    m.handle_discoveries();
    std::size_t taken = 0;
    for (auto& [name, e] : m.entries) {
      if (e.reader) taken += m.take_all(e);
    }
    // Let the next batch gather instead of waking for every sample (RecorderOptions::batch_wait).
    if (taken > 0 && m.options.batch_wait.count() > 0 && !m.stopping)
      std::this_thread::sleep_for(m.options.batch_wait);
  }
  for (auto& [name, e] : m.entries) {
    if (e.reader) m.take_all(e);
  }
  m.stop_file_thread();
  if (m.file_error) std::rethrow_exception(m.file_error);
  std::lock_guard<std::mutex> lock(m.state_mutex);
  std::lock_guard<std::mutex> file_lock(m.writer_mutex);
  m.close_file();
  m.write_metadata_file();
}

void Recorder::stop() {
  impl_->stopping = true;
  impl_->wake.set_trigger_value(true);
}

RecordSummary Recorder::summary() const {
  const Impl& m = *impl_;
  std::lock_guard<std::mutex> lock(m.state_mutex);
  RecordSummary s;
  s.files = m.files;
  for (const auto& [name, e] : m.entries) {
    if (!e.reader) continue;
    s.topics.push_back(e.stats);
    s.messages += e.stats.messages;
    s.lost += e.stats.missing();
  }
  return s;
}

std::vector<std::string> bag_files(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw std::runtime_error(path + ": no such file or folder");
  if (!fs::is_directory(path, ec)) return {path};
  std::vector<std::pair<long long, std::string>> found;
  for (const auto& entry : fs::directory_iterator(path)) {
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
