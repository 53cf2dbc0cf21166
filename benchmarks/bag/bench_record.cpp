// Recording over DDS and playback timing, end to end through the `usv` binary. Prints figures;
// asserts nothing.
//   record: this process publishes N messages (KEEP_ALL writer, settings in `Case`) to a
//           `usv bag record` child. Throughput = messages in the closed file / (first write ..
//           the later of "all acknowledged" and the last message's log time, which the
//           recorder stamps when it takes the batch it then writes). Loss = sent - messages in
//           the file; the recorder's own count (metadata.yaml) is printed beside it.
//   plain:  the same writer to a plain reader child with the recorder's participant and reader
//           QoS (recorder_qos.hpp) and its batched takes, which drops what it takes: what
//           Fast DDS itself manages here. Same formula, with its last take as the end.
//   cpu/msg: CPU time of the reading process and of this process while publishing, per
//           message sent; steadier than the rate on a shared machine.
//   play:   `usv bag play --rate 1` of a 100 Hz, 3 s file into a subscriber here; timing error =
//           |arrival - first arrival - (log time - first log time)| per message.
//
//   bench_record [USV_BINARY] [--quick] [--repeat N] [--case KEY=VALUE,...]...
//     (default: the `usv` next to this benchmark and the cases of default_cases(); --case
//     "stock,..." starts from the writer as the project's nodes create it)
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "usv/bag/mcap_reader.hpp"
#include "usv/bag/mcap_writer.hpp"
#include "usv/bag/passthrough_type.hpp"
#include "usv/bag/recorder.hpp"
#include "usv/bag/recorder_qos.hpp"
#include "usv/dds/thread_id_cache.hpp"
#include "usv/process/child.hpp"

namespace {

namespace dds = eprosima::fastdds::dds;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using usv::bag::SerializedSample;

// In the benchmark's own process group, so a Ctrl-C on it reaches the children too.
usv::process::Child spawn_logged(const std::vector<std::string>& argv, const std::string& log) {
  usv::process::SpawnOptions o;
  o.output = usv::process::SpawnOptions::Output::kTruncateToFile;
  o.output_file = log;
  o.own_process_group = false;
  return usv::process::spawn(argv, o);
}

// User + system CPU time of another process so far, from /proc/PID/stat; -1 if it has gone.
double proc_cpu_s(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t paren = text.rfind(')');
  if (paren == std::string::npos) return -1;
  std::istringstream fields(text.substr(paren + 2));
  std::string f;
  unsigned long long utime = 0, stime = 0;
  for (int i = 3; i <= 15 && fields >> f; ++i) {  // field 3 is the state; 14 utime, 15 stime
    if (i == 14) utime = std::stoull(f);
    if (i == 15) stime = std::stoull(f);
  }
  return static_cast<double>(utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

// This process's user + system CPU time (the publishing side).
double self_cpu_s() {
  struct rusage ru {};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
         static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) / 1e6;
}

// One measured configuration. The defaults are the writer a high-rate Fast DDS 2.9 user would
// set up (each field says why); `stock()` is the writer as this project's nodes create it.
struct Case {
  bool plain = false;  // a plain reader (recorder_qos.hpp settings) in a child, not the recorder
  std::size_t size = 200;
  int count = 200000;
  bool reliable = true;
  int rate = 0;  // offered msgs/s, written in 1 ms bursts; 0 = as fast as write() returns
  // KEEP_ALL resource limit: a full history blocks write() until the reader acknowledges.
  int history = 1000;
  // ASYNCHRONOUS_PUBLISH_MODE: write() queues and Fast DDS's sending thread packs many samples
  // into one datagram (~30 of 200 B), so the reader wakes per datagram rather than per sample.
  bool async = true;
  // disable_heartbeat_piggyback: with piggybacking, a writer whose history is full appends a
  // heartbeat to every sample, and the reader processes a heartbeat per sample. Without it the
  // periodic heartbeat below is what asks for acknowledgements.
  bool piggyback = false;
  int heartbeat_ms = 5;  // heartbeat period (Fast DDS default 3 s; usv_qos.xml 50 ms)
  // Shared-memory segment (0 = Fast DDS default, 512 KiB) and port_queue_capacity. In Fast DDS
  // 2.9 the queue capacity also caps the number of buffers the writer's segment hands out
  // (SharedMemTransport::init: create_segment(segment_size, port_queue_capacity)): with the
  // default 512, more than 512 datagrams not yet consumed by the reader make sends fail, and
  // each lost datagram is repaired by NACK (10-40% of samples resent at history 1000-5000).
  int segment_mib = 16;
  int port_queue = 16384;

  // The writer as the project's nodes create it (usv_qos.xml + default transports).
  static Case stock() {
    Case c;
    c.async = false;
    c.piggyback = true;
    c.heartbeat_ms = 50;
    c.segment_mib = 0;
    c.port_queue = 512;
    return c;
  }

  std::string describe() const {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "%-6s %-11s %6zu B  writer %-5s hist %4d hb %2d ms%s shm %2d%s/q%-5d",
                  plain ? "plain" : "record", reliable ? "reliable" : "best_effort", size,
                  async ? "async" : "sync", history, heartbeat_ms, piggyback ? " piggyback" : "",
                  segment_mib ? segment_mib : 512, segment_mib ? "M" : "K", port_queue);
    if (rate > 0)
      std::snprintf(buf + std::strlen(buf), sizeof buf - std::strlen(buf), " offered %d/s", rate);
    return buf;
  }
};

Case parse_case(const std::string& spec) {
  Case c = spec.rfind("stock", 0) == 0 ? Case::stock() : Case();
  std::size_t pos = spec.rfind("stock", 0) == 0 ? std::min(spec.size(), std::size_t{6}) : 0;
  while (pos < spec.size()) {
    const std::size_t comma = std::min(spec.find(',', pos), spec.size());
    const std::string kv = spec.substr(pos, comma - pos);
    pos = comma + 1;
    const std::size_t eq = kv.find('=');
    if (eq == std::string::npos) throw std::runtime_error("--case: expected k=v, got " + kv);
    const std::string k = kv.substr(0, eq), v = kv.substr(eq + 1);
    if (k == "reader")
      c.plain = v == "plain";
    else if (k == "size")
      c.size = std::stoul(v);
    else if (k == "count")
      c.count = std::stoi(v);
    else if (k == "reliable")
      c.reliable = v == "1";
    else if (k == "history")
      c.history = std::stoi(v);
    else if (k == "mode")
      c.async = v == "async";
    else if (k == "hb")
      c.heartbeat_ms = std::stoi(v);
    else if (k == "seg")
      c.segment_mib = std::stoi(v);
    else if (k == "piggyback")
      c.piggyback = v == "1";
    else if (k == "queue")
      c.port_queue = std::stoi(v);
    else if (k == "rate")
      c.rate = std::stoi(v);
    else
      throw std::runtime_error("--case: unknown key " + k);
  }
  return c;
}

std::int64_t system_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

struct Participant {
  // segment_mib > 0: a shared-memory segment of that size instead of Fast DDS's 512 KiB, so a
  // burst of writes does not run out of buffers before the reader has taken them.
  Participant(int domain, int segment_mib, int port_queue = 512) {
    dds::DomainParticipantQos qos = dds::PARTICIPANT_QOS_DEFAULT;
    if (segment_mib > 0) {
      auto shm = std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>();
      shm->segment_size(static_cast<std::uint32_t>(segment_mib) * 1024 * 1024);
      shm->port_queue_capacity(static_cast<std::uint32_t>(port_queue));
      qos.transport().use_builtin_transports = false;
      qos.transport().user_transports.push_back(shm);
      qos.transport().user_transports.push_back(
          std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
    }
    p = dds::DomainParticipantFactory::get_instance()->create_participant(domain, qos);
  }
  explicit Participant(int domain, const dds::DomainParticipantQos& qos) {
    p = dds::DomainParticipantFactory::get_instance()->create_participant(domain, qos);
  }
  ~Participant() {
    p->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(p);
  }
  dds::Topic* topic(const std::string& name, const std::string& type_name) {
    if (p->find_type(type_name).empty())
      dds::TypeSupport(new usv::bag::PassthroughType(type_name, 4096)).register_type(p);
    return p->create_topic(name, type_name, dds::TOPIC_QOS_DEFAULT);
  }
  dds::DomainParticipant* p;
};

std::vector<SerializedSample> payloads(std::size_t size, int variants) {
  std::mt19937 rng(7);
  std::vector<SerializedSample> out(static_cast<std::size_t>(variants));
  for (auto& s : out) {
    s.bytes.resize(size);
    s.bytes[0] = 0;
    s.bytes[1] = 1;
    s.bytes[2] = s.bytes[3] = 0;
    for (std::size_t i = 4; i < size; ++i)
      s.bytes[i] = static_cast<std::uint8_t>(rng() & (i % 7 ? 0x03 : 0xFF));
  }
  return out;
}

// Publishes c.count samples as fast as the writer accepts them; returns the system time of the
// first write and of the end of wait_for_acknowledgments (0 for best effort).
// `*reader_cpu` and `*writer_cpu` receive the reading process's and this process's CPU time from
// the first write until 300 ms after the last acknowledgement (start-up, ~0.3 s for `usv`, would
// dominate a 10 000-message run).
std::pair<std::int64_t, std::int64_t> publish(int domain, const Case& c, int* sent,
                                              pid_t reader_pid, double* reader_cpu,
                                              double* writer_cpu) {
  Participant part(domain, c.segment_mib, c.port_queue);
  auto* pub = part.p->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  dds::DataWriterQos q = dds::DATAWRITER_QOS_DEFAULT;
  q.reliability().kind =
      c.reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
  q.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(10, 0);
  // KEEP_ALL: a full history blocks write() until the reader has acknowledged, so nothing is
  // overwritten before it was delivered.
  q.history().kind = dds::KEEP_ALL_HISTORY_QOS;
  q.resource_limits().max_samples = c.history;
  q.resource_limits().max_samples_per_instance = c.history;
  q.reliable_writer_qos().times.heartbeatPeriod =
      eprosima::fastrtps::Duration_t(0, static_cast<std::uint32_t>(c.heartbeat_ms) * 1000000u);
  q.reliable_writer_qos().disable_heartbeat_piggyback = !c.piggyback;
  if (c.async) q.publish_mode().kind = dds::ASYNCHRONOUS_PUBLISH_MODE;
  q.endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  auto* w = pub->create_datawriter(part.topic("rt/bench/blob", "bench::msg::dds_::Blob_"), q);
  dds::PublicationMatchedStatus m;
  for (int i = 0; i < 1000; ++i) {
    w->get_publication_matched_status(m);
    if (m.current_count > 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  // The writer matches the reader before the reader has matched the writer: best-effort samples
  // written in between are dropped by the reader (hundreds at 50k/s), a discovery artifact that
  // no sequence gap can show, since they precede the first sample received.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  auto samples = payloads(c.size, 64);
  const double reader_cpu0 = proc_cpu_s(reader_pid);
  const double writer_cpu0 = self_cpu_s();
  const std::int64_t t0 = system_ns();
  *sent = 0;
  const auto start = Clock::now();
  while (*sent < c.count) {
    if (c.rate > 0) {
      // Offered rate: the samples due by now, then sleep to the next millisecond.
      const double due_s = static_cast<double>(*sent) / c.rate;
      const auto due =
          start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(due_s));
      if (Clock::now() < due) std::this_thread::sleep_until(due);
    }
    if (!w->write(&samples[static_cast<std::size_t>(*sent) % samples.size()])) break;
    ++*sent;
  }
  if (*sent < c.count) std::printf("  write failed after %d samples\n", *sent);
  std::int64_t acked = 0;
  if (c.reliable) {
    w->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(60, 0));
    acked = system_ns();
  } else if (c.async) {
    // Best effort in asynchronous mode: let the sending thread drain before the writer goes.
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  *reader_cpu = proc_cpu_s(reader_pid) - reader_cpu0;
  *writer_cpu = self_cpu_s() - writer_cpu0;
  return {t0, acked};
}

// CPU per message sent: the reading process (recorder or plain reader) and the publishing
// process, both from the first write to 300 ms after the last acknowledgement, in microseconds;
// on a shared machine these vary less than the wall-clock rate.
void report(const Case& c, int sent, std::int64_t t0, std::int64_t end, std::uint64_t got,
            double reader_cpu_s, double writer_cpu_s, const std::string& extra) {
  const double seconds = static_cast<double>(end - t0) / 1e9;
  std::printf(
      "%s  %7d sent  %8.0f msgs/s  %6.1f MB/s  %s %7llu  lost %lld  cpu/msg reader %.1f us "
      "writer %.1f us%s\n",
      c.describe().c_str(), sent, got / seconds, got * c.size / seconds / 1e6,
      c.plain ? "received" : "in file", static_cast<unsigned long long>(got),
      static_cast<long long>(sent) - static_cast<long long>(got), reader_cpu_s / sent * 1e6,
      writer_cpu_s / sent * 1e6, extra.c_str());
}

// Throughput = messages in the closed file / (first write .. max(last message's log time, all
// acknowledged)); the log time is stamped by the recorder when it takes the batch that it then
// writes. Loss = sent - messages in the file, and the recorder's own count (metadata.yaml).
void bench_record(const std::string& usv, int domain, const Case& c) {
  const fs::path dir =
      fs::temp_directory_path() / ("usv_bench_record_" + std::to_string(getpid()) + "_" +
                                   std::to_string(c.size) + (c.reliable ? "_r" : "_be"));
  fs::remove_all(dir);
  usv::process::Child recorder =
      spawn_logged({usv, "bag", "record", "-a", "-o", dir.string(), "--domain", std::to_string(domain)},
            dir.string() + ".log");
  const fs::path file = dir / (dir.filename().string() + "_0.mcap");
  while (!fs::exists(file)) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  int sent = 0;
  double reader_cpu = 0, writer_cpu = 0;
  const auto [t0, acked] = publish(domain, c, &sent, recorder.pid(), &reader_cpu, &writer_cpu);
  recorder.signal(SIGINT);
  recorder.wait();
  usv::bag::McapReader reader(file.string());
  std::uint64_t recorded = 0;
  std::int64_t last_written = 0;
  if (const auto& st = reader.statistics()) {
    recorded = st->message_count;
    last_written = static_cast<std::int64_t>(st->message_end_time);
  }
  std::string own_lost = "?";
  std::ifstream md((dir / "metadata.yaml").string());
  for (std::string line; std::getline(md, line);) {
    const std::size_t k = line.find("lost: ");
    if (k != std::string::npos) own_lost = line.substr(k + 6);
  }
  report(c, sent, t0, std::max(acked, last_written), recorded, reader_cpu, writer_cpu,
         "  (recorder counts lost " + own_lost + ")");
  fs::remove_all(dir);
  fs::remove(dir.string() + ".log");
}

// Baseline: the recorder's participant and reader QoS (recorder_qos.hpp) on a plain reader that
// takes in batches on a WaitSet and drops, in a child process, to tell the recorder's own cost
// from what Fast DDS manages on this machine. It writes "received last_take_ns" to `out`.
int run_sink(int domain, int count, bool reliable, const std::string& out) {
  Participant part(domain, usv::bag::recorder_participant_qos("bench_sink"));
  auto* sub = part.p->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  usv::bag::ChannelQos cq;
  cq.reliability = reliable ? usv::bag::Reliability::kReliable : usv::bag::Reliability::kBestEffort;
  auto* r = sub->create_datareader(part.topic("rt/bench/blob", "bench::msg::dds_::Blob_"),
                                   usv::bag::recorder_reader_qos(cq));
  r->get_statuscondition().set_enabled_statuses(dds::StatusMask::data_available());
  dds::WaitSet ws;
  ws.attach_condition(r->get_statuscondition());
  FASTDDS_SEQUENCE(Seq, SerializedSample);
  Seq data;
  dds::SampleInfoSeq infos;
  long long got = 0;
  std::int64_t last = 0;
  const auto deadline = Clock::now() + std::chrono::seconds(60);
  auto quiet_since = Clock::now();
  while (got < count && Clock::now() < deadline) {
    dds::ConditionSeq active;
    ws.wait(active, eprosima::fastrtps::Duration_t(0, 100000000));
    bool any = false;
    while (r->take(data, infos, 1024) == ReturnCode_t::RETCODE_OK) {
      last = system_ns();
      got += infos.length();
      r->return_loan(data, infos);
      any = true;
    }
    if (any) {
      quiet_since = Clock::now();
      // As the recorder does (RecorderOptions::batch_wait).
      std::this_thread::sleep_for(usv::bag::RecorderOptions().batch_wait);
    }
    // Best effort: stop once nothing has come for 2 s after the first sample.
    if (!reliable && got > 0 && Clock::now() - quiet_since > std::chrono::seconds(2)) break;
  }
  std::ofstream(out) << got << " " << last << "\n";
  ws.detach_condition(r->get_statuscondition());
  // Alive until the publisher has read its CPU time (300 ms after the last acknowledgement).
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  return 0;
}

void bench_sink(const std::string& self, int domain, const Case& c) {
  const std::string out =
      (fs::temp_directory_path() / ("usv_bench_sink_" + std::to_string(getpid()) + ".txt"))
          .string();
  fs::remove(out);
  usv::process::Child sink = spawn_logged({self, "--sink", std::to_string(domain), std::to_string(c.count),
                            c.reliable ? "1" : "0", out},
                           "/dev/null");
  int sent = 0;
  double reader_cpu = 0, writer_cpu = 0;
  const auto [t0, acked] = publish(domain, c, &sent, sink.pid(), &reader_cpu, &writer_cpu);
  sink.wait();
  long long got = 0;
  std::int64_t last = 0;
  std::ifstream(out) >> got >> last;
  fs::remove(out);
  report(c, sent, t0, std::max(acked, last), static_cast<std::uint64_t>(got), reader_cpu,
         writer_cpu, "");
}

void run_case(const std::string& self, const std::string& usv, int domain, const Case& c) {
  if (c.plain)
    bench_sink(self, domain, c);
  else
    bench_record(usv, domain, c);
}

void bench_play(const std::string& usv, int domain) {
  const fs::path file =
      fs::temp_directory_path() / ("usv_bench_play_" + std::to_string(getpid()) + ".mcap");
  const int n = 300;
  const std::uint64_t period_ns = 10'000'000;  // 100 Hz
  {
    usv::bag::McapWriter w(file.string());
    usv::bag::KeyValueMap md = {{"dds_type_name", "bench::msg::dds_::Blob_"},
                                {"reliability", "reliable"},
                                {"durability", "volatile"},
                                {"history", "keep_all"},
                                {"history_depth", "1"}};
    const auto ch = w.add_channel(0, "rt/bench/tick", "cdr", md);
    auto samples = payloads(200, 1);
    for (int i = 0; i < n; ++i) {
      samples[0].bytes[4] = static_cast<std::uint8_t>(i);
      w.write(ch, 1'000'000'000ull + static_cast<std::uint64_t>(i) * period_ns, 0,
              samples[0].bytes.data(), 200);
    }
    w.close();
  }
  Participant part(domain, 0);
  auto* sub = part.p->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  dds::DataReaderQos q = dds::DATAREADER_QOS_DEFAULT;
  q.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  q.history().kind = dds::KEEP_ALL_HISTORY_QOS;
  auto* r = sub->create_datareader(part.topic("rt/bench/tick", "bench::msg::dds_::Blob_"), q);
  const std::string log = file.string() + ".log";
  usv::process::Child player = spawn_logged({usv, "bag", "play", file.string(), "--rate", "1", "--domain",
                              std::to_string(domain), "--wait-for-match", "rt/bench/tick"},
                             log);
  std::vector<Clock::time_point> arrivals;
  SerializedSample s;
  dds::SampleInfo info;
  const auto deadline = Clock::now() + std::chrono::seconds(30);
  while (static_cast<int>(arrivals.size()) < n && Clock::now() < deadline) {
    if (r->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) arrivals.push_back(Clock::now());
    } else {
      std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
  }
  player.wait();
  double sum = 0, worst = 0;
  for (std::size_t i = 0; i < arrivals.size(); ++i) {
    const double actual = std::chrono::duration<double>(arrivals[i] - arrivals[0]).count();
    const double e = std::abs(actual - static_cast<double>(i * period_ns) / 1e9);
    sum += e;
    worst = std::max(worst, e);
  }
  std::printf(
      "play    --rate 1, 100 Hz, %d msgs: received %zu; timing error at the subscriber mean %.3f "
      "ms, max %.3f ms\n",
      n, arrivals.size(), arrivals.empty() ? 0.0 : sum / arrivals.size() * 1e3, worst * 1e3);
  std::FILE* f = std::fopen(log.c_str(), "r");
  char line[512];
  while (f && std::fgets(line, sizeof line, f)) std::printf("        player says: %s", line);
  if (f) std::fclose(f);
  fs::remove(file);
  fs::remove(log);
}

}  // namespace

std::vector<Case> default_cases(bool quick) {
  std::vector<Case> out;
  for (bool plain : {true, false}) {
    Case c;
    c.plain = plain;
    out.push_back(c);
  }
  if (quick) return out;
  Case stock = Case::stock();
  out.push_back(stock);
  Case chart;
  chart.size = 14000;
  chart.count = 30000;
  for (bool plain : {true, false}) {
    chart.plain = plain;
    out.push_back(chart);
  }
  Case be;
  be.reliable = false;
  be.rate = 50000;
  for (bool plain : {true, false}) {
    be.plain = plain;
    out.push_back(be);
  }
  return out;
}

int main(int argc, char** argv) {
  setvbuf(stdout, nullptr, _IOLBF, 0);
  if (argc == 6 && std::string(argv[1]) == "--sink")
    return run_sink(std::stoi(argv[2]), std::stoi(argv[3]), std::string(argv[4]) == "1", argv[5]);
  std::string usv = (fs::path(argv[0]).parent_path() / "usv").string();
  std::vector<Case> cases;
  bool quick = false;
  int repeat = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick")
      quick = true;
    else if (a == "--case" && i + 1 < argc)
      cases.push_back(parse_case(argv[++i]));
    else if (a == "--repeat" && i + 1 < argc)
      repeat = std::stoi(argv[++i]);
    else if (a.rfind("--", 0) != 0)
      usv = a;
    else {
      std::fprintf(stderr,
                   "usage: bench_record [USV] [--quick] [--repeat N] [--case [stock,]k=v,...]...\n"
                   "  keys: reader=record|plain size=B count=N reliable=0|1 rate=MSGS_PER_S "
                   "history=N mode=sync|async piggyback=0|1 hb=MS seg=MIB queue=N\n");
      return 2;
    }
  }
  const int domain = 150 + static_cast<int>(getpid() % 40);
  // The children (recorder, plain reader) inherit USV_FASTDDS_THREAD_ID_CACHE with the rest of
  // the environment, so this says what all of them run with.
#ifdef USV_HAS_FASTDDS_THREAD_ID_CACHE
  const char* cache = usv::dds::thread_id_cache_enabled()
                          ? "on"
                          : "off (USV_FASTDDS_THREAD_ID_CACHE=0)";
#else
  const char* cache = "not built";
#endif
  std::printf("bench_record: %s, domain %d, Fast DDS thread-id cache %s\n", usv.c_str(), domain,
              cache);
  const bool defaults = cases.empty();
  if (defaults) cases = default_cases(quick);
  for (int r = 0; r < repeat; ++r) {
    for (const Case& c : cases) run_case(argv[0], usv, domain, c);
  }
  if (defaults && !quick) bench_play(usv, domain);
  return 0;
}
