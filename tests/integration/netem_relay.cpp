// A software switch with netem's impairments, for the several-hosts tests: one TUN device
// in each network namespace, IPv4 packets forwarded between them by destination address
// (multicast and broadcast to every other namespace, unless --no-multicast), each copy
// dropped with probability --loss, otherwise held --delay-ms, except a --reorder share sent
// at once (netem's "delay D reorder P": those overtake the delayed ones).
// Why not tc netem: this project's VMs run a kernel without sch_netem (and without the
// gact action), so loss, delay and reordering are done here, in user space, on every kernel.
//   netem_relay --dev NAME --netns NS:IPV4 [--netns NS:IPV4 ...] [--loss P] [--delay-ms D]
//               [--reorder P] [--no-multicast] [--seed S]
// Prints "ready" once every device exists (the caller then gives it its address), and on
// SIGINT/SIGTERM the packet counts.
#include <arpa/inet.h>
#include <fcntl.h>
#include <linux/if.h>
#include <linux/if_tun.h>
#include <poll.h>
#include <sched.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <queue>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

struct Port {
  std::string netns;
  in_addr_t address = 0;  // network byte order
  int fd = -1;
};

struct Options {
  std::string dev;
  std::vector<Port> ports;
  double loss = 0, reorder = 0;
  std::chrono::microseconds delay{0};
  bool multicast = true;
  unsigned seed = 1;
};

struct Pending {
  Clock::time_point due;
  std::uint64_t order;  // first come, first out among equal due times
  std::size_t to;
  std::vector<unsigned char> packet;
  bool operator>(const Pending& o) const { return due != o.due ? due > o.due : order > o.order; }
};

volatile std::sig_atomic_t stop = 0;

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "netem_relay: %s\n", what.c_str());
  std::exit(2);
}

double probability(const std::string& flag, const char* text) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (*end != '\0' || !(v >= 0 && v <= 1))
    fail(flag + ": expected a probability 0..1, got \"" + text + "\"");
  return v;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> const char* {
      if (i + 1 >= argc) fail(a + ": missing value");
      return argv[++i];
    };
    if (a == "--dev") {
      o.dev = value();
    } else if (a == "--netns") {
      const std::string v = value();
      const auto colon = v.find(':');
      Port p;
      p.netns = v.substr(0, colon);
      if (colon == std::string::npos ||
          inet_pton(AF_INET, v.substr(colon + 1).c_str(), &p.address) != 1)
        fail("--netns: expected NAMESPACE:IPV4, got \"" + v + "\"");
      o.ports.push_back(p);
    } else if (a == "--loss") {
      o.loss = probability(a, value());
    } else if (a == "--reorder") {
      o.reorder = probability(a, value());
    } else if (a == "--delay-ms") {
      o.delay = std::chrono::microseconds(static_cast<long>(std::atof(value()) * 1000));
    } else if (a == "--no-multicast") {
      o.multicast = false;
    } else if (a == "--seed") {
      o.seed = static_cast<unsigned>(std::strtoul(value(), nullptr, 10));
    } else {
      fail("unknown argument \"" + a + "\" (see the comment at the top of netem_relay.cpp)");
    }
  }
  if (o.dev.empty() || o.dev.size() >= IFNAMSIZ || o.ports.size() < 2)
    fail("need --dev NAME and two --netns at least");
  return o;
}

// The device is created inside the namespace; its descriptor stays ours after we leave.
int open_tun_in(const std::string& netns, const std::string& dev) {
  const int home = open("/proc/self/ns/net", O_RDONLY);
  const int there = open(("/var/run/netns/" + netns).c_str(), O_RDONLY);
  if (home < 0 || there < 0)
    fail("cannot open network namespace " + netns + ": " + std::strerror(errno));
  if (setns(there, CLONE_NEWNET) != 0) fail("setns " + netns + ": " + std::strerror(errno));
  const int fd = open("/dev/net/tun", O_RDWR | O_NONBLOCK);
  if (fd < 0) fail(std::string("/dev/net/tun: ") + std::strerror(errno));
  ifreq ifr{};
  ifr.ifr_flags = IFF_TUN | IFF_NO_PI;
  std::strncpy(ifr.ifr_name, dev.c_str(), IFNAMSIZ - 1);
  if (ioctl(fd, TUNSETIFF, &ifr) != 0)
    fail("TUNSETIFF " + dev + " in " + netns + ": " + std::strerror(errno));
  if (setns(home, CLONE_NEWNET) != 0) fail(std::string("setns back: ") + std::strerror(errno));
  close(there);
  close(home);
  return fd;
}

bool is_multicast_or_broadcast(in_addr_t a) {
  const std::uint32_t h = ntohl(a);
  return (h >> 28) == 0xE || h == 0xFFFFFFFFu || (h & 0xFF) == 0xFF;
}

}  // namespace

int main(int argc, char** argv) {
  Options o = parse(argc, argv);
  for (auto& p : o.ports) p.fd = open_tun_in(p.netns, o.dev);
  std::signal(SIGINT, [](int) { stop = 1; });
  std::signal(SIGTERM, [](int) { stop = 1; });
  std::printf("ready\n");
  std::fflush(stdout);

  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> uniform(0, 1);
  std::priority_queue<Pending, std::vector<Pending>, std::greater<>> queue;
  std::uint64_t order = 0, received = 0, forwarded = 0, dropped = 0, undelayed = 0;
  std::vector<pollfd> fds;
  for (const auto& p : o.ports) fds.push_back({p.fd, POLLIN, 0});
  std::vector<unsigned char> buf(65536);

  while (!stop) {
    int timeout_ms = 100;
    if (!queue.empty()) {
      const auto left =
          std::chrono::duration_cast<std::chrono::microseconds>(queue.top().due - Clock::now());
      timeout_ms = left.count() <= 0 ? 0 : static_cast<int>((left.count() + 999) / 1000);
    }
    if (poll(fds.data(), fds.size(), timeout_ms) < 0 && errno != EINTR)
      fail(std::string("poll: ") + std::strerror(errno));
    for (std::size_t from = 0; from < fds.size(); ++from) {
      if (!(fds[from].revents & POLLIN)) continue;
      while (true) {
        const ssize_t n = read(fds[from].fd, buf.data(), buf.size());
        if (n <= 0) break;  // EAGAIN: this device is drained
        if (n < 20 || (buf[0] >> 4) != 4)
          continue;  // IPv4 only (the kernel sends IPv6 router solicitations)
        ++received;
        in_addr_t dst;
        std::memcpy(&dst, &buf[16], 4);
        const bool flood = is_multicast_or_broadcast(dst);
        if (flood && !o.multicast) {
          ++dropped;
          continue;
        }
        for (std::size_t to = 0; to < o.ports.size(); ++to) {
          if (to == from || (!flood && o.ports[to].address != dst)) continue;
          if (uniform(rng) < o.loss) {
            ++dropped;
            continue;
          }
          const bool now = uniform(rng) < o.reorder;
          undelayed += now;
          queue.push({Clock::now() + (now ? std::chrono::microseconds(0) : o.delay), order++, to,
                      std::vector<unsigned char>(buf.begin(), buf.begin() + n)});
        }
      }
    }
    while (!queue.empty() && queue.top().due <= Clock::now()) {
      const Pending& p = queue.top();
      if (write(o.ports[p.to].fd, p.packet.data(), p.packet.size()) > 0) ++forwarded;
      queue.pop();
    }
  }
  std::fprintf(
      stderr, "netem_relay: received %llu, forwarded %llu, dropped %llu, sent undelayed %llu\n",
      static_cast<unsigned long long>(received), static_cast<unsigned long long>(forwarded),
      static_cast<unsigned long long>(dropped), static_cast<unsigned long long>(undelayed));
  return 0;
}
