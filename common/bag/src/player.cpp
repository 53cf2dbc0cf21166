#include "usv/bag/player.hpp"

#include <fastdds/rtps/builtin/data/ReaderProxyData.h>
#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <fastdds/dds/core/condition/StatusCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <iostream>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "topic_filter.hpp"
#include "usv/bag/channel_qos.hpp"
#include "usv/bag/mcap_reader.hpp"
#include "usv/bag/passthrough_type.hpp"
#include "usv/dds/qos.hpp"
#include "usv/dds/security.hpp"
#include "usv/dds/topic_names.hpp"
#include "usv/dds/transport.hpp"

namespace usv::bag {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using Clock = std::chrono::steady_clock;

namespace {

using usv::dds::dds_topic_name;
using usv::dds::ros_topic_name;

// "a::b::C" (an omgidl schema name) or "a/b/C" (ros2msg, as rosbag2 writes) -> "a::b::dds_::C_",
// the name fastddsgen -typeros2 and ROS 2 register, for files that do not store dds_type_name.
std::string dds_type_from_schema_name(std::string name) {
  for (std::size_t at = name.find('/'); at != std::string::npos; at = name.find('/', at))
    name.replace(at, 1, "::");
  const std::size_t at = name.rfind("::");
  if (at == std::string::npos) return name;
  return name.substr(0, at) + "::dds_::" + name.substr(at + 2) + "_";
}

constexpr const char* kClockTopic = "rt/clock";
// How many samples a latched (transient-local, reliable) topic's writer keeps for late joiners.
constexpr std::int32_t kLatchedHistory = 1000;
constexpr const char* kClockType = "rosgraph_msgs::msg::dds_::Clock_";

}  // namespace

struct Player::Impl {
  // Remote readers as discovery announces them, so the player knows which readers exist before
  // it publishes. The callbacks only record; the player's thread decides.
  class DiscoveryListener : public dds::DomainParticipantListener {
   public:
    explicit DiscoveryListener(Impl& m) : m_(m) {}
    void on_participant_discovery(dds::DomainParticipant*,
                                  rtps::ParticipantDiscoveryInfo&& info) override {
      if (info.status != rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT) return;
      std::lock_guard<std::mutex> lock(m_.discovery_mutex);
      m_.last_discovery = Clock::now();
    }
    void on_subscriber_discovery(dds::DomainParticipant*,
                                 rtps::ReaderDiscoveryInfo&& info) override {
      std::lock_guard<std::mutex> lock(m_.discovery_mutex);
      const rtps::GUID_t guid = info.info.guid();
      if (info.status == rtps::ReaderDiscoveryInfo::DISCOVERED_READER) {
        const auto& q = info.info.m_qos;
        m_.remote_readers[guid] = {info.info.topicName().to_string(),
                                   q.m_reliability.kind == dds::RELIABLE_RELIABILITY_QOS,
                                   q.m_durability.kind != dds::VOLATILE_DURABILITY_QOS};
        m_.last_discovery = Clock::now();
      } else if (info.status == rtps::ReaderDiscoveryInfo::REMOVED_READER) {
        m_.remote_readers.erase(guid);
      }
    }

   private:
    Impl& m_;
  };
  struct RemoteReader {
    std::string topic;
    bool reliable = false;         // requests reliable
    bool transient_local = false;  // requests transient local (or more)
  };

  PlayerOptions options;
  std::vector<std::unique_ptr<McapReader>> readers;
  std::optional<TopicFilter> filter;             // --topics, -e, -x
  std::map<std::string, std::string> played_as;  // recorded DDS name -> played DDS name (--remap)

  struct Out {
    dds::DataWriter* writer = nullptr;
    bool latched = false;
    bool reliable = false;
    std::uint64_t written = 0;
  };
  std::map<std::string, Out> outs;  // by topic
  dds::DataWriter* clock_writer = nullptr;

  dds::DomainParticipant* participant = nullptr;
  dds::Publisher* publisher = nullptr;

  std::mutex discovery_mutex;  // guards what the listener writes
  std::map<rtps::GUID_t, RemoteReader> remote_readers;
  Clock::time_point last_discovery{};
  Clock::time_point writers_created{};
  std::unique_ptr<DiscoveryListener> listener;

  std::atomic<bool> stopping{false};
  std::mutex mutex;
  std::condition_variable cv;
  PlayStats stats;
  double error_sum = 0;
  std::uint64_t timed = 0;
  int passes = 0;  // of --loop, for the progress reports
  std::uint64_t pass_messages = 0;  // of the window, published by the last pass (no latched)

  // The playback clock, for --clock: bag time = base + (now - wall0) * rate while playing.
  std::mutex clock_mutex;
  std::optional<std::pair<Clock::time_point, Timestamp>> clock_origin;

  bool selected(const std::string& topic) const { return filter->wanted(topic); }

  // The DDS name a recorded channel's topic is played on.
  std::string played(const std::string& recorded_topic) const {
    const std::string recorded = dds_topic_name(recorded_topic);
    const auto it = played_as.find(recorded);
    return it == played_as.end() ? recorded : it->second;
  }

  // The topics --topics, -e, -x and --remap choose, checked before any DDS entity exists: each
  // remapped topic one of the files', no two played on one name, and at least one topic chosen.
  void check_topic_choice() const {
    std::set<std::string> recorded_topics;
    std::map<std::string, std::string> recorded_of;  // played DDS name -> recorded DDS name
    for (const auto& r : readers) {
      for (const auto& [id, c] : r->channels()) {
        const std::string recorded = dds_topic_name(c.topic);
        recorded_topics.insert(recorded);
        if (!selected(recorded) || (options.clock && recorded == kClockTopic)) continue;
        const auto [it, added] = recorded_of.emplace(played(recorded), recorded);
        // --clock publishes /clock itself (rosgraph_msgs/Clock); a recorded topic remapped onto
        // it would be a second writer of another type on that name, which Fast DDS refuses.
        if (options.clock && it->first == kClockTopic) {
          throw std::invalid_argument("--remap: " + ros_topic_name(recorded) +
                                      " would be played on /clock, which --clock publishes");
        }
        if (!added && it->second != recorded) {
          throw std::invalid_argument("--remap: " + ros_topic_name(it->second) + " and " +
                                      ros_topic_name(recorded) + " would both be played on " +
                                      ros_topic_name(it->first));
        }
      }
    }
    // A --topics name that is not in the files is most likely a slip: said, and nothing chosen at
    // all (0 messages played, exit 0, before) is an error listing what the files hold.
    for (const auto& t : options.topics) {
      if (!recorded_topics.count(dds_topic_name(t))) {
        std::cerr << "usv bag play: warning: --topics " << t << ": not a topic of "
                  << options.files.front() << "\n";
      }
    }
    if (recorded_of.empty() && !recorded_topics.empty() && !options.clock) {
      std::string held;
      for (const auto& t : recorded_topics) held += (held.empty() ? "" : ", ") + ros_topic_name(t);
      throw std::invalid_argument(
          "nothing to play: --topics, -e and -x choose none of the topics of " +
          options.files.front() + " (" + held + ")");
    }
    for (const auto& [from, to] : options.remap) {
      if (!recorded_topics.count(dds_topic_name(from))) {
        throw std::invalid_argument("--remap " + from + ":=" + to + ": " + from +
                                    " is not a topic of " + options.files.front());
      }
    }
  }

  dds::DataWriter* make_writer(const std::string& topic, const std::string& type_name,
                               const std::optional<ChannelQos>& recorded) {
    if (participant->find_type(type_name).empty()) {
      dds::TypeSupport type(new PassthroughType(type_name, 4096));
      if (type.register_type(participant) != ReturnCode_t::RETCODE_OK) {
        throw std::runtime_error("cannot register type " + type_name);
      }
    }
    dds::Topic* t = participant->create_topic(topic, type_name, dds::TOPIC_QOS_DEFAULT);
    if (!t) throw std::runtime_error("cannot create topic " + topic + " of type " + type_name);
    // When the file does not say: reliable, transient local, keep all. That offers the most,
    // so every reader matches (a transient-local reader, as the logger's of /usv/episode,
    // never matches a volatile writer).
    ChannelQos qos;
    qos.history = History::kKeepAll;
    qos.durability = Durability::kTransientLocal;
    if (recorded) qos = *recorded;
    dds::DataWriterQos wq = dds::DATAWRITER_QOS_DEFAULT;
    wq.reliability().kind = qos.reliability == Reliability::kReliable
                                ? dds::RELIABLE_RELIABILITY_QOS
                                : dds::BEST_EFFORT_RELIABILITY_QOS;
    wq.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(5, 0);
    wq.durability().kind = qos.durability == Durability::kVolatile
                               ? dds::VOLATILE_DURABILITY_QOS
                               : dds::TRANSIENT_LOCAL_DURABILITY_QOS;
    const auto depth = static_cast<std::int32_t>(std::max<std::uint32_t>(qos.depth, 1));
    if (qos.history == History::kKeepAll) {
      wq.history().kind = dds::KEEP_ALL_HISTORY_QOS;
      wq.resource_limits().max_samples = 10000;
      wq.resource_limits().max_samples_per_instance = 10000;
    } else if (qos.reliability == Reliability::kReliable) {
      // A reliable KEEP_LAST writer drops its oldest sample when the history is full,
      // acknowledged or not, and a recording says keep_last/1 for every latched topic (discovery
      // carries no depth), the lockstep ones included: played like that, a reader that had not
      // acknowledged a sample when the next was written could lose it. KEEP_ALL makes write()
      // wait for the oldest sample's acknowledgement instead. Its limit is what a late joiner
      // gets: the last kLatchedHistory samples, the depth of the graph's deepest latched
      // writers (lockstep topics, /rosout). KEEP_ALL with the recorded depth 1 as the limit
      // waited for an acknowledgement at every write: the demo's steps played 1.5 s late.
      const std::int32_t limit = std::max(depth, kLatchedHistory);
      wq.history().kind = dds::KEEP_ALL_HISTORY_QOS;
      wq.resource_limits().max_samples = limit;
      wq.resource_limits().max_samples_per_instance = limit;
    } else {
      wq.history().kind = dds::KEEP_LAST_HISTORY_QOS;
      wq.history().depth = depth;
    }
    wq.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 50000000);
    wq.endpoint().history_memory_policy =
        eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
    dds::DataWriter* w = publisher->create_datawriter(t, wq);
    if (!w) throw std::runtime_error("cannot create a writer on " + topic);
    return w;
  }

  void publish(const std::string& topic, const std::vector<std::uint8_t>& data) {
    auto it = outs.find(topic);
    if (it == outs.end()) return;
    SerializedSample s;
    s.bytes = data;
    const bool ok = it->second.writer->write(&s);
    std::lock_guard<std::mutex> lock(mutex);
    if (ok) {
      ++stats.published;
      ++it->second.written;
    } else {
      ++stats.failed;
      ++stats.failed_by_topic[topic];
    }
  }

  bool wait_until(Clock::time_point t) {
    std::unique_lock<std::mutex> lock(mutex);
    return !cv.wait_until(lock, t, [this] { return stopping.load(); });
  }

  // The last log time of every file, from their summaries; 0 if a file has none (a recording
  // cut short and not recovered), so that its length is not known without reading it all.
  Timestamp last_log_time() const {
    Timestamp last = 0;
    for (const auto& r : readers) {
      if (!r->statistics() || r->statistics()->message_count == 0) return 0;
      last = std::max(last, r->statistics()->message_end_time);
    }
    return last;
  }

  void clock_loop() {
    const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
        1.0 / std::clamp(options.clock_hz, kMinClockHz, kMaxClockHz)));
    auto next = Clock::now();
    while (!stopping) {
      std::optional<std::pair<Clock::time_point, Timestamp>> origin;
      {
        std::lock_guard<std::mutex> lock(clock_mutex);
        origin = clock_origin;
      }
      if (origin) {
        const double elapsed = std::chrono::duration<double>(Clock::now() - origin->first).count();
        const auto t = static_cast<Timestamp>(static_cast<double>(origin->second) +
                                              elapsed * options.rate * 1e9);
        SerializedSample s;
        s.bytes = {0x00, 0x01, 0x00, 0x00};
        const std::int32_t sec = static_cast<std::int32_t>(t / 1000000000ull);
        const std::uint32_t nsec = static_cast<std::uint32_t>(t % 1000000000ull);
        s.bytes.resize(12);
        std::memcpy(s.bytes.data() + 4, &sec, 4);  // little endian, as the header says
        std::memcpy(s.bytes.data() + 8, &nsec, 4);
        clock_writer->write(&s);
      }
      next += period;
      if (!wait_until(next)) break;
    }
  }

  // Discovered readers of each played topic that its writer has not matched (yet): readers
  // whose requested QoS the writer offers (a reliable reader never matches a best-effort
  // writer, nor a transient-local reader a volatile one).
  std::map<std::string, int> unmatched_readers() {
    std::map<std::string, int> expected;
    {
      std::lock_guard<std::mutex> lock(discovery_mutex);
      for (const auto& [guid, r] : remote_readers) {
        auto it = outs.find(r.topic);
        if (it == outs.end()) continue;
        if (r.reliable && !it->second.reliable) continue;
        if (r.transient_local && !it->second.latched) continue;
        ++expected[r.topic];
      }
    }
    std::map<std::string, int> missing;
    for (const auto& [topic, n] : expected) {
      dds::PublicationMatchedStatus s;
      outs.at(topic).writer->get_publication_matched_status(s);
      if (s.current_count < n) missing[topic] = n - s.current_count;
    }
    return missing;
  }

  // Waits until discovery has been quiet for discovery_settle_s and every discovered reader
  // has matched, at most discovery_timeout_s. A recorder running `-a` creates its readers only
  // once it has seen our writers, so the quiet period starts again at each discovery.
  void wait_for_discovery() {
    const auto start = Clock::now();
    const auto settle = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(std::max(options.discovery_settle_s, 0.0)));
    const auto deadline = start + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(options.discovery_timeout_s));
    while (!stopping) {
      const auto now = Clock::now();
      Clock::time_point quiet_since;
      {
        std::lock_guard<std::mutex> lock(discovery_mutex);
        quiet_since = std::max(last_discovery, writers_created);
      }
      auto missing = unmatched_readers();
      if (now - quiet_since >= settle && missing.empty()) break;
      if (now >= deadline) {
        stats.unmatched_at_start = std::move(missing);
        break;
      }
      // Matching and discovery have no single condition to wait on; 10 ms steps cost nothing
      // beside a settle time of a second.
      wait_until(std::min(deadline, now + std::chrono::milliseconds(10)));
    }
    stats.settle_s = std::chrono::duration<double>(Clock::now() - start).count();
  }

  void wait_for_acknowledgments() {
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(options.ack_timeout_s));
    for (auto& [topic, out] : outs) {
      if (!out.reliable) continue;
      const double left =
          std::max(0.0, std::chrono::duration<double>(deadline - Clock::now()).count());
      if (out.writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(left)) ==
          ReturnCode_t::RETCODE_OK)
        continue;
      dds::PublicationMatchedStatus s;
      out.writer->get_publication_matched_status(s);
      stats.unacknowledged.push_back({topic, out.written, s.current_count});
    }
  }

  // One pass over every file; false when stopped.
  bool play_once() {
    const Timestamp base = earliest_log_time(readers);
    // Saturated: an offset beyond the last representable time plays nothing (a cast of a
    // double beyond the range is undefined, and 1e300 s used to play everything).
    // (Compared as doubles, cast only well below the headroom: its double may round up past it.)
    const double offset_ns = std::max(options.start_offset_s, 0.0) * 1e9;
    const double headroom_ns = static_cast<double>(std::numeric_limits<Timestamp>::max() - base);
    const Timestamp offset_time = offset_ns < headroom_ns / 2
                                      ? base + static_cast<Timestamp>(offset_ns)
                                      : std::numeric_limits<Timestamp>::max();
    // Latched topics: the last sample before the offset goes out first.
    if (offset_time > base) {
      std::map<std::string, std::vector<std::uint8_t>> last;
      MessageFilter before;
      before.end_time = offset_time - 1;
      for (auto& r : readers) {
        r->for_each_message(before, ReadOrder::kLogTime, [&](const Channel& c, const Message& m) {
          auto it = outs.find(played(c.topic));
          if (it != outs.end() && it->second.latched) last[it->first] = m.data;
        });
      }
      for (const auto& [topic, data] : last) {
        publish(topic, data);
        ++stats.latched_primed;
      }
    }
    // The end of the window --playback-duration plays, saturated as the offset is.
    Timestamp end_time = std::numeric_limits<Timestamp>::max();
    if (options.playback_duration_s >= 0) {
      const double duration_ns = options.playback_duration_s * 1e9;
      const double room_ns =
          static_cast<double>(std::numeric_limits<Timestamp>::max() - offset_time);
      if (duration_ns < room_ns / 2) end_time = offset_time + static_cast<Timestamp>(duration_ns);
    }
    PlayProgress progress;
    progress.pass = ++passes;
    const Timestamp last = std::min(last_log_time(), end_time);
    if (last > offset_time) progress.total_s = static_cast<double>(last - offset_time) / 1e9;
    const Clock::time_point wall0 = Clock::now();
    {
      std::lock_guard<std::mutex> lock(clock_mutex);
      clock_origin = std::make_pair(wall0, offset_time);
    }
    Timestamp previous_end = 0;
    bool stopped = false;
    pass_messages = 0;
    for (std::size_t i = 0; i < readers.size() && !stopped; ++i) {
      MessageFilter filter;
      // A split file repeats the latched samples of the one before; they were played already.
      filter.start_time = std::max(offset_time, i > 0 ? previous_end + 1 : offset_time);
      filter.end_time = end_time;
      Timestamp file_end = previous_end;
      for (const ChannelMessage& cm : readers[i]->messages(filter, ReadOrder::kLogTime)) {
        const Channel& c = cm.channel;
        const Message& m = cm.message;
        file_end = std::max(file_end, m.log_time);
        const std::string topic = played(c.topic);
        if (outs.find(topic) == outs.end()) continue;
        // At most kMaxWaitS ahead: the wall clock's duration must not overflow either.
        const double wait_s =
            std::min(static_cast<double>(m.log_time - offset_time) / 1e9 / options.rate, kMaxWaitS);
        const auto target = wall0 + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(wait_s));
        if (!wait_until(target)) {
          stopped = true;
          break;
        }
        publish(topic, m.data);
        ++pass_messages;
        const double error =
            std::abs(std::chrono::duration<double>(Clock::now() - target).count());
        {
          std::lock_guard<std::mutex> lock(mutex);
          error_sum += error;
          ++timed;
          stats.max_abs_timing_error_s = std::max(stats.max_abs_timing_error_s, error);
          stats.mean_abs_timing_error_s = error_sum / static_cast<double>(timed);
        }
        if (options.on_progress) {
          progress.log_time = m.log_time;
          progress.played_s = static_cast<double>(m.log_time - offset_time) / 1e9;
          options.on_progress(progress);
        }
      }
      previous_end = file_end;
    }
    if (options.on_progress && !stopped) {
      progress.pass_done = true;
      options.on_progress(progress);
    }
    return !stopped;
  }
};

Player::Player(PlayerOptions options) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.options = std::move(options);
  if (!(m.options.rate >= kMinRate && m.options.rate <= kMaxRate))
    throw std::invalid_argument("--rate must be in [1e-06, 1e+06]");
  if (m.options.files.empty()) throw std::invalid_argument("no file to play");
  m.filter.emplace(m.options.topics.empty() && m.options.include_regex.empty(),
                   std::vector<std::string>(m.options.topics.begin(), m.options.topics.end()),
                   m.options.include_regex, m.options.exclude_regex);
  for (const auto& [from, to] : m.options.remap)
    m.played_as[dds_topic_name(from)] = dds_topic_name(to);
  ReaderOptions ro;
  ro.verify_data_crc = false;  // chunks are CRC-checked as they are read
  for (const auto& f : m.options.files) m.readers.push_back(std::make_unique<McapReader>(f, ro));

  m.check_topic_choice();

  // The factory default, so a Fast DDS XML default profile still applies; its subscribers
  // may join while it plays, hence the quicker announcements.
  dds::DomainParticipantQos pqos = dds::DomainParticipantFactory::get_instance()->get_default_participant_qos();
  usv::dds::use_fast_discovery(pqos);
  usv::dds::apply_transport_environment(pqos);
  if (const int port = usv::dds::keep_off_zombie_ports(m.options.domain_id, pqos); port != 0) {
    std::cerr << "usv bag play: the shared-memory port " << port << " of a killed participant is "
              << "still mapped by live ones; playing over UDP only (README \"Crashes\")\n";
  }
  const usv::dds::SecurityOutcome security =
      usv::dds::add_security_properties(pqos, usv::dds::default_enclave("usv_bag_player"));
  m.listener = std::make_unique<Impl::DiscoveryListener>(m);
  // Discovery callbacks are not status callbacks: the mask stays empty.
  m.participant = dds::DomainParticipantFactory::get_instance()->create_participant(
      m.options.domain_id, pqos, m.listener.get(), dds::StatusMask::none());
  if (!m.participant) {
    throw std::runtime_error("cannot create a participant on domain " +
                             std::to_string(m.options.domain_id) +
                             (security.secured ? " with the security enclave " + security.enclave +
                                                     ": Fast DDS refused it"
                                               : std::string()));
  }
  m.publisher = m.participant->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  if (!m.publisher) throw std::runtime_error("cannot create a publisher");

  for (auto& r : m.readers) {
    for (const auto& [id, c] : r->channels()) {
      // Writers go by DDS name: new files name channels "/usv/chart", older ones "rt/usv/chart".
      const std::string recorded = dds_topic_name(c.topic);
      if (!m.selected(recorded)) continue;
      if (m.options.clock && recorded == kClockTopic) continue;
      const std::string topic = m.played(recorded);
      if (m.outs.count(topic)) continue;  // the same topic in another file of the recording
      std::string type_name;
      if (auto it = c.metadata.find(kDdsTypeNameKey); it != c.metadata.end())
        type_name = it->second;
      if (type_name.empty() && c.schema_id != 0) {
        auto s = r->schemas().find(c.schema_id);
        if (s != r->schemas().end()) type_name = dds_type_from_schema_name(s->second.name);
      }
      if (type_name.empty()) {
        std::cerr << "usv bag play: skipping " << c.topic << ": no type name in the file\n";
        continue;
      }
      const std::optional<ChannelQos> qos = read_qos(c.metadata);
      Impl::Out out;
      out.writer = m.make_writer(topic, type_name, qos);
      out.latched = qos && qos->durability != Durability::kVolatile;
      out.reliable = !qos || qos->reliability == Reliability::kReliable;
      m.outs[topic] = out;
    }
  }
  for (const auto& t : m.options.wait_for_match) {
    if (!m.outs.count(dds_topic_name(t))) {
      throw std::runtime_error("--wait-for-match " + t + ": topic is not played from the file");
    }
  }
  if (m.options.clock) {
    ChannelQos clock_qos;
    clock_qos.reliability = Reliability::kBestEffort;
    m.clock_writer = m.make_writer(kClockTopic, kClockType, clock_qos);
  }
  std::lock_guard<std::mutex> lock(m.discovery_mutex);
  m.writers_created = Clock::now();
}

Player::~Player() {
  Impl& m = *impl_;
  if (m.participant) {
    m.participant->set_listener(nullptr);
    m.participant->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(m.participant);
  }
}

bool Player::run() {
  Impl& m = *impl_;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(m.options.wait_timeout_s));
  for (const auto& t : m.options.wait_for_match) {
    dds::DataWriter* w = m.outs.at(dds_topic_name(t)).writer;
    // Woken by the writer's publication_matched status, not by polling; the 100 ms bound
    // only lets a stop request and the deadline through.
    dds::StatusCondition& matched = w->get_statuscondition();
    matched.set_enabled_statuses(dds::StatusMask::publication_matched());
    dds::WaitSet waitset;
    waitset.attach_condition(matched);
    dds::ConditionSeq active;
    while (!m.stopping) {
      dds::PublicationMatchedStatus s;
      w->get_publication_matched_status(s);
      if (s.current_count > 0) break;
      if (Clock::now() > deadline) return false;
      waitset.wait(active, eprosima::fastrtps::Duration_t(0, 100'000'000));
    }
  }
  m.wait_for_discovery();
  if (m.options.delay_s > 0) {
    m.wait_until(Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>(m.options.delay_s)));
  }
  std::thread clock_thread;
  if (m.clock_writer) clock_thread = std::thread([&m] { m.clock_loop(); });
  while (!m.stopping) {
    if (!m.play_once() || !m.options.loop) break;
    // A window with no message would loop as fast as the CPU goes, forever.
    if (m.pass_messages == 0) {
      m.stats.nothing_to_loop = true;
      break;
    }
  }
  if (m.options.wait_for_acks && !m.stopping) m.wait_for_acknowledgments();
  stop();
  if (clock_thread.joinable()) clock_thread.join();
  return true;
}

void Player::stop() {
  Impl& m = *impl_;
  {
    std::lock_guard<std::mutex> lock(m.mutex);
    m.stopping = true;
  }
  m.cv.notify_all();
}

const PlayStats& Player::stats() const { return impl_->stats; }

}  // namespace usv::bag
