// Recording over DDS and playback timing, end to end through the `usv` binary. Prints figures;
// asserts nothing.
//   record: this process publishes N messages as fast as a reliable KEEP_ALL writer allows to a
//           `usv bag record` process; throughput = N / (first write .. all acknowledged); loss =
//           N - messages in the closed file (and the recorder's own loss count).
//   play:   `usv bag play --rate 1` of a 100 Hz, 3 s file into a subscriber here; timing error =
//           |arrival - first arrival - (log time - first log time)| per message.
//
//   bench_record [USV_BINARY [--small]]   (default: the `usv` next to this benchmark)
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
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
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "usv/bag/mcap_reader.hpp"
#include "usv/bag/mcap_writer.hpp"
#include "usv/bag/passthrough_type.hpp"

namespace {

namespace dds = eprosima::fastdds::dds;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using usv::bag::SerializedSample;

pid_t spawn(const std::vector<std::string>& argv, const std::string& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct Participant {
  // big_segment: a 16 MiB shared-memory segment instead of Fast DDS's 512 KiB, so a burst of
  // writes does not run out of buffers before the reader has taken them.
  explicit Participant(int domain, bool big_segment = false) {
    dds::DomainParticipantQos qos = dds::PARTICIPANT_QOS_DEFAULT;
    if (big_segment) {
      auto shm = std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>();
      shm->segment_size(16 * 1024 * 1024);
      qos.transport().use_builtin_transports = false;
      qos.transport().user_transports.push_back(shm);
      qos.transport().user_transports.push_back(
          std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
    }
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

void bench_record(const std::string& usv, int domain, std::size_t size, int count, bool reliable,
                  int history, bool big_segment) {
  const fs::path dir =
      fs::temp_directory_path() / ("usv_bench_record_" + std::to_string(getpid()) + "_" +
                                   std::to_string(size) + (reliable ? "_r" : "_be"));
  fs::remove_all(dir);
  const pid_t recorder =
      spawn({usv, "bag", "record", "-a", "-o", dir.string(), "--domain", std::to_string(domain)},
            dir.string() + ".log");
  while (!fs::exists(dir / (dir.filename().string() + "_0.mcap")))
    std::this_thread::sleep_for(std::chrono::milliseconds(10));

  double seconds = 0;
  {
    Participant part(domain, big_segment);
    auto* pub = part.p->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    dds::DataWriterQos q = dds::DATAWRITER_QOS_DEFAULT;
    q.reliability().kind =
        reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
    q.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(10, 0);
    q.history().kind = dds::KEEP_ALL_HISTORY_QOS;
    q.resource_limits().max_samples = history;
    q.resource_limits().max_samples_per_instance = history;
    q.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 20000000);
    q.endpoint().history_memory_policy =
        eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
    auto* w = pub->create_datawriter(part.topic("rt/bench/blob", "bench::msg::dds_::Blob_"), q);
    dds::PublicationMatchedStatus m;
    for (int i = 0; i < 1000; ++i) {
      w->get_publication_matched_status(m);
      if (m.current_count > 0) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    auto samples = payloads(size, 64);
    const auto t0 = Clock::now();
    for (int i = 0; i < count; ++i) {
      if (!w->write(&samples[static_cast<std::size_t>(i) % samples.size()])) {
        std::printf("write failed after %d samples\n", i);
        break;
      }
    }
    if (reliable) w->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(60, 0));
    seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
  }
  kill(recorder, SIGINT);
  wait_exit(recorder);
  usv::bag::McapReader reader((dir / (dir.filename().string() + "_0.mcap")).string());
  std::uint64_t recorded = 0;
  if (reader.statistics()) recorded = reader.statistics()->message_count;
  std::printf(
      "record  %-11s hist %5d seg %-4s %6zu B  %7d msgs  %8.0f msgs/s  %7.1f MB/s  recorded %7llu  "
      "lost %lld  file %.1f MB\n",
      reliable ? "reliable" : "best_effort", history, big_segment ? "16M" : "512K", size, count,
      count / seconds, count * size / seconds / 1e6, static_cast<unsigned long long>(recorded),
      static_cast<long long>(count) - static_cast<long long>(recorded),
      static_cast<double>(fs::file_size(dir / (dir.filename().string() + "_0.mcap"))) / 1e6);
  fs::remove_all(dir);
  fs::remove(dir.string() + ".log");
}

// Baseline: a plain reader that takes and drops, in a child process, to tell the recorder's cost
// from what DDS itself manages on this machine.
int run_sink(int domain, int count) {
  Participant part(domain);
  auto* sub = part.p->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  dds::DataReaderQos q = dds::DATAREADER_QOS_DEFAULT;
  q.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  q.history().kind = dds::KEEP_ALL_HISTORY_QOS;
  q.resource_limits().max_samples = 100000;
  q.resource_limits().max_samples_per_instance = 100000;
  auto* r = sub->create_datareader(part.topic("rt/bench/blob", "bench::msg::dds_::Blob_"), q);
  FASTDDS_SEQUENCE(Seq, SerializedSample);
  Seq data;
  dds::SampleInfoSeq infos;
  int got = 0;
  const auto deadline = Clock::now() + std::chrono::seconds(60);
  while (got < count && Clock::now() < deadline) {
    if (r->take(data, infos, 1024) == ReturnCode_t::RETCODE_OK) {
      got += infos.length();
      r->return_loan(data, infos);
    } else {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  return got == count ? 0 : 1;
}

void bench_sink(const std::string& self, int domain, int count, int history) {
  const pid_t sink =
      spawn({self, "--sink", std::to_string(domain), std::to_string(count)}, "/dev/null");
  double seconds = 0;
  {
    Participant part(domain);
    auto* pub = part.p->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    dds::DataWriterQos q = dds::DATAWRITER_QOS_DEFAULT;
    q.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
    q.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(10, 0);
    q.history().kind = dds::KEEP_ALL_HISTORY_QOS;
    q.resource_limits().max_samples = history;
    q.resource_limits().max_samples_per_instance = history;
    q.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 20000000);
    auto* w = pub->create_datawriter(part.topic("rt/bench/blob", "bench::msg::dds_::Blob_"), q);
    dds::PublicationMatchedStatus m;
    for (int i = 0; i < 1000; ++i) {
      w->get_publication_matched_status(m);
      if (m.current_count > 0) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    auto samples = payloads(200, 64);
    const auto t0 = Clock::now();
    int sent = 0;
    while (sent < count && w->write(&samples[static_cast<std::size_t>(sent) % samples.size()]))
      ++sent;
    if (sent < count) std::printf("baseline: write failed after %d samples\n", sent);
    w->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(60, 0));
    seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  const int rc = wait_exit(sink);
  std::printf(
      "baseline plain DDS reader (no recorder) hist %5d  200 B  %7d msgs  %8.0f msgs/s  %s\n",
      history, count, count / seconds, rc == 0 ? "all received" : "LOST SOME");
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
  Participant part(domain);
  auto* sub = part.p->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  dds::DataReaderQos q = dds::DATAREADER_QOS_DEFAULT;
  q.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  q.history().kind = dds::KEEP_ALL_HISTORY_QOS;
  auto* r = sub->create_datareader(part.topic("rt/bench/tick", "bench::msg::dds_::Blob_"), q);
  const std::string log = file.string() + ".log";
  const pid_t player = spawn({usv, "bag", "play", file.string(), "--rate", "1", "--domain",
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
  wait_exit(player);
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

int main(int argc, char** argv) {
  setvbuf(stdout, nullptr, _IOLBF, 0);
  if (argc == 4 && std::string(argv[1]) == "--sink")
    return run_sink(std::stoi(argv[2]), std::stoi(argv[3]));
  const std::string usv = argc > 1 ? argv[1] : (fs::path(argv[0]).parent_path() / "usv").string();
  const int domain = 150 + static_cast<int>(getpid() % 40);
  std::printf("bench_record: %s, domain %d\n", usv.c_str(), domain);
  const bool only_small = argc > 2 && std::string(argv[2]) == "--small";
  for (int history : {1000, 5000}) bench_sink(argv[0], domain, 200000, history);
  for (int history : {1000, 5000}) {
    for (bool big : {false, true}) bench_record(usv, domain, 200, 200000, true, history, big);
  }
  if (only_small) return 0;
  bench_record(usv, domain, 14000, 10000, true, 1000, false);
  bench_record(usv, domain, 14000, 10000, true, 1000, true);
  bench_record(usv, domain, 200, 200000, false, 1000, false);
  bench_play(usv, domain);
  return 0;
}
