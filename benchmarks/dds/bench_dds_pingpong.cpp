// A bare two-process Fast DDS reliable ping-pong, with the same QoS, WaitSet
// waiting and radar-scan message as the lockstep loop: the baseline that
// benchmarks/dds/bench_closed_loop.sh sets the simulator <-> planner loop against.
//   bench_dds_pingpong --role pong --domain D &
//   bench_dds_pingpong --role ping --domain D --count 20000
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "usv/core/percentile.hpp"
#include "usv/dds/node.hpp"
#include "usv/dds/qos.hpp"
#include "usv_msgs/msg/RadarScanPubSubTypes.h"

using namespace std::chrono_literals;
using Scan = usv_msgs::msg::RadarScanPubSubType;

int main(int argc, char** argv) {
  std::string role = "ping";
  int domain = 0, count = 20000, cells = 9;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--role")) role = argv[i + 1];
    if (!std::strcmp(argv[i], "--domain")) domain = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--count")) count = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--cells")) cells = std::atoi(argv[i + 1]);
  }
  usv::dds::DdsNode node("bench_" + role, domain);
  const bool ping = role == "ping";
  auto writer = node.make_writer<Scan>(ping ? "bench/ping" : "bench/pong", usv::dds::profiles::kLockstepWriter);
  auto reader = node.make_reader<Scan>(ping ? "bench/pong" : "bench/ping", usv::dds::profiles::kLockstepReader);
  node.wait_for_matches([&] { return writer.matched() > 0 && reader.matched() > 0; }, 10min);
  Scan::type msg, in;
  msg.data(std::vector<std::int8_t>(static_cast<std::size_t>(cells), 0));
  if (!ping) {
    const auto idle_limit = 10s;
    auto last = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() - last < idle_limit) {
      node.wait(200ms);
      while (reader.take(in)) {
        writer.write(in);
        last = std::chrono::steady_clock::now();
        if (in.step() == 0xFFFFFFFFu) return 0;
      }
    }
    return 0;
  }
  std::this_thread::sleep_for(200ms);  // let the pong side finish matching too
  std::vector<double> us;
  us.reserve(static_cast<std::size_t>(count));
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < count; ++i) {
    msg.step(static_cast<std::uint32_t>(i));
    const auto t0 = std::chrono::steady_clock::now();
    writer.write(msg);
    bool got = false;
    while (!got) {
      node.wait(1000ms);
      while (reader.take(in)) got = got || in.step() == static_cast<std::uint32_t>(i);
    }
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  msg.step(0xFFFFFFFFu);
  writer.write(msg);
  const double p50 = usv::core::percentile(us, 0.5), p99 = usv::core::percentile(us, 0.99);
  std::printf("pingpong_stats round_trips=%d seconds=%.3f round_trips_per_s=%.1f p50_us=%.1f p99_us=%.1f\n", count,
              secs, count / secs, p50, p99);
  return 0;
}
