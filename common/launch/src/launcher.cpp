#include "usv/launch/launcher.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <deque>
#include <optional>
#include <string>

#include "usv/process/child.hpp"

namespace usv::launch {

std::string NodeExit::how() const {
  if (signal == 0) return "exited with status " + std::to_string(exit_code);
  return "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
}

bool NodeExit::ok() const {
  if (respawn_cancelled) return true;
  if (signal == 0) return exit_code == 0;
  return stopped_by_us && (signal == SIGINT || signal == SIGTERM);
}

namespace {

struct Child {
  NodeSpec spec;
  process::Child process;
  std::string pending;  // output after the last newline
  bool running = false;
  std::chrono::steady_clock::time_point ended;  // when it was reaped
  NodeExit exit;
  // Respawning: when it is due (set while it waits), and when the earlier restarts were.
  std::optional<std::chrono::steady_clock::time_point> respawn_at;
  std::deque<std::chrono::steady_clock::time_point> restarts;
};

// Each node leads its own process group; signalling the group reaches the helpers
// a node started too (a shell's `sleep`, say), which would otherwise outlive it.
void signal_node(Child& c, int sig) { c.process.signal_group(sig); }

// After a node ends, its output pipe may still be held open by an orphaned
// grandchild; read what it wrote for this long, then stop waiting on it.
constexpr std::chrono::milliseconds kDrainAfterExit{1000};

void emit_lines(Child& c, std::FILE* out, bool flush_partial) {
  std::size_t start = 0;
  while (true) {
    const auto nl = c.pending.find('\n', start);
    if (nl == std::string::npos) break;
    std::fprintf(out, "[%s] %s\n", c.spec.name.c_str(),
                 c.pending.substr(start, nl - start).c_str());
    start = nl + 1;
  }
  c.pending.erase(0, start);
  if (flush_partial && !c.pending.empty()) {
    std::fprintf(out, "[%s] %s\n", c.spec.name.c_str(), c.pending.c_str());
    c.pending.clear();
  }
  std::fflush(out);
}

// A node in a process group of its own (a terminal's Ctrl-C reaches only the launcher, which
// forwards it), its output into a pipe. A launcher killed outright (SIGKILL, a test's
// timeout -k) cannot stop its nodes, so each is sent SIGINT by the kernel when the launcher
// dies, as if the launcher had forwarded a Ctrl-C: the logger closes its files.
// USV_RESPAWN_COUNT tells a restarted node that it is one (the logger resumes its files).
process::Child spawn(const NodeSpec& spec, int domain_id, int respawn_count) {
  process::SpawnOptions o;
  o.output = process::SpawnOptions::Output::kPipe;
  o.parent_death_signal = SIGINT;
  o.environment = spec.env;
  o.environment.push_back({"ROS_DOMAIN_ID", std::to_string(domain_id)});
  o.environment.push_back({"USV_RESPAWN_COUNT", std::to_string(respawn_count)});
  std::vector<std::string> argv{spec.executable};
  const auto rest = command_line(spec);
  argv.insert(argv.end(), rest.begin(), rest.end());
  return process::spawn(argv, o);
}

}  // namespace

Launcher::Launcher(LaunchDescription description, LauncherOptions options)
    : description_(std::move(description)), options_(options) {}

int Launcher::run() {
  sigset_t mask, old_mask;
  sigemptyset(&mask);
  sigaddset(&mask, SIGINT);
  sigaddset(&mask, SIGTERM);
  sigaddset(&mask, SIGCHLD);
  sigprocmask(SIG_BLOCK, &mask, &old_mask);
  const int sfd = signalfd(-1, &mask, SFD_CLOEXEC | SFD_NONBLOCK);
  if (sfd < 0) throw LaunchError(std::string("signalfd: ") + std::strerror(errno));

  using clock = std::chrono::steady_clock;
  std::vector<Child> children;
  std::string failed_to_start;  // a required node that could not be started
  for (const auto& spec : description_.nodes) {
    Child c;
    c.spec = spec;
    c.exit.name = spec.name;
    try {
      c.process = spawn(spec, options_.domain_id, 0);
      c.running = true;
      std::fprintf(options_.out, "[launch] started %s (pid %d): %s\n", spec.name.c_str(),
                   c.process.pid(), spec.executable.c_str());
    } catch (const process::SpawnError& e) {
      // As a shell reports a command it cannot run.
      c.exit.exit_code = 127;
      c.ended = clock::now();
      std::fprintf(options_.out, "[launch] cannot start %s: %s\n", spec.name.c_str(), e.what());
      if (spec.required && failed_to_start.empty()) failed_to_start = spec.name;
    }
    children.push_back(std::move(c));
  }
  std::fflush(options_.out);

  bool stopping = false;
  int stop_stage = 0;  // 0 none, 1 SIGINT sent, 2 SIGTERM sent, 3 SIGKILL sent
  clock::time_point stage_time;
  auto begin_stop = [&](const std::string& why) {
    if (stopping) return;
    stopping = true;
    stop_stage = 1;
    stage_time = clock::now();
    std::fprintf(options_.out, "[launch] stopping the graph: %s\n", why.c_str());
    std::fflush(options_.out);
    for (auto& c : children) {
      if (c.running) {
        c.exit.stopped_by_us = true;
        signal_node(c, SIGINT);
      }
      if (c.respawn_at) {
        c.respawn_at.reset();
        c.exit.respawn_cancelled = true;
        std::fprintf(options_.out, "[launch] %s is not respawned: the graph is stopping\n",
                     c.spec.name.c_str());
      }
    }
  };

  // Whether a node that has just ended unasked is started again (and when).
  auto schedule_respawn = [&](Child& c) {
    if (!c.spec.respawn || stopping || c.exit.stopped_by_us) return false;
    const auto now = clock::now();
    while (!c.restarts.empty() && now - c.restarts.front() > options_.respawn_window)
      c.restarts.pop_front();
    if (static_cast<int>(c.restarts.size()) >= options_.respawn_limit) {
      std::fprintf(options_.out, "[launch] %s was respawned %d times within %.0f s: not again\n",
                   c.spec.name.c_str(), options_.respawn_limit,
                   std::chrono::duration<double>(options_.respawn_window).count());
      return false;
    }
    c.respawn_at = now + c.spec.respawn_delay;
    std::fprintf(options_.out, "[launch] respawning %s in %.3f s\n", c.spec.name.c_str(),
                 std::chrono::duration<double>(c.spec.respawn_delay).count());
    return true;
  };
  auto respawn = [&](Child& c) {
    c.respawn_at.reset();
    if (c.process.output_fd() >= 0) {
      emit_lines(c, options_.out, true);
      c.process.close_output();
    }
    signal_node(c, SIGKILL);  // what the ended node left behind in its group
    c.restarts.push_back(clock::now());
    ++c.exit.respawns;
    try {
      c.process = spawn(c.spec, options_.domain_id, c.exit.respawns);
    } catch (const process::SpawnError& e) {
      c.exit = NodeExit{c.spec.name, 127, 0, false, c.exit.respawns, false};
      c.ended = clock::now();
      std::fprintf(options_.out, "[launch] cannot respawn %s: %s\n", c.spec.name.c_str(), e.what());
      if (c.spec.required) begin_stop("required node " + c.spec.name + " could not be respawned");
      return;
    }
    c.running = true;
    const int respawns = c.exit.respawns;
    c.exit = NodeExit{c.spec.name, 0, 0, false, respawns, false};
    std::fprintf(options_.out, "[launch] respawned %s (pid %d, respawn %d) %.3f s after it ended\n",
                 c.spec.name.c_str(), c.process.pid(), respawns,
                 std::chrono::duration<double>(clock::now() - c.ended).count());
  };
  if (!failed_to_start.empty()) begin_stop("required node " + failed_to_start + " could not start");

  auto any_open = [&] {
    for (const auto& c : children) {
      if (c.running || c.respawn_at || c.process.output_fd() >= 0) return true;
    }
    return false;
  };

  while (any_open()) {
    std::vector<pollfd> fds;
    fds.push_back({sfd, POLLIN, 0});
    for (const auto& c : children) {
      if (c.process.output_fd() >= 0) fds.push_back({c.process.output_fd(), POLLIN, 0});
    }
    auto timeout = std::chrono::milliseconds(100);
    for (const auto& c : children) {
      if (c.respawn_at) {
        const auto due = std::chrono::ceil<std::chrono::milliseconds>(*c.respawn_at - clock::now());
        timeout = std::clamp(due, std::chrono::milliseconds(0), timeout);
      }
    }
    poll(fds.data(), fds.size(), static_cast<int>(timeout.count()));

    signalfd_siginfo si;
    while (read(sfd, &si, sizeof si) == static_cast<ssize_t>(sizeof si)) {
      if (si.ssi_signo == SIGINT || si.ssi_signo == SIGTERM) {
        begin_stop(std::string("received ") + strsignal(static_cast<int>(si.ssi_signo)));
      }
    }
    for (auto& c : children) {
      if (c.process.output_fd() < 0) continue;
      char buf[4096];
      const ssize_t n = read(c.process.output_fd(), buf, sizeof buf);
      if (n < 0 && (errno == EAGAIN || errno == EINTR)) continue;
      if (n > 0) {
        c.pending.append(buf, static_cast<std::size_t>(n));
        emit_lines(c, options_.out, false);
      } else {
        emit_lines(c, options_.out, true);
        c.process.close_output();
      }
    }
    for (auto& c : children) {
      if (!c.running) continue;
      const auto status = c.process.try_wait();
      if (!status) continue;
      c.running = false;
      c.ended = clock::now();
      c.exit.exit_code = status->exit_code;
      c.exit.signal = status->signal;
      const std::string how = c.exit.how();
      std::fprintf(options_.out, "[launch] %s %s\n", c.spec.name.c_str(), how.c_str());
      std::fflush(options_.out);
      if (schedule_respawn(c)) continue;
      if (c.spec.required && !stopping) begin_stop("required node " + c.spec.name + " ended");
      if (!c.spec.required && !c.exit.ok() && !stopping) {
        std::fprintf(options_.out, "[launch] warning: node %s failed; the graph goes on\n",
                     c.spec.name.c_str());
      }
    }
    for (auto& c : children) {
      if (c.respawn_at && clock::now() >= *c.respawn_at) respawn(c);
    }
    std::fflush(options_.out);
    for (auto& c : children) {
      if (!c.running && c.process.output_fd() >= 0 && clock::now() - c.ended > kDrainAfterExit) {
        emit_lines(c, options_.out, true);
        c.process.close_output();
        signal_node(c, SIGKILL);  // the leftovers of a node that has ended
      }
    }
    if (stopping && clock::now() - stage_time > options_.grace && stop_stage < 3) {
      ++stop_stage;
      stage_time = clock::now();
      const int sig = stop_stage == 2 ? SIGTERM : SIGKILL;
      for (auto& c : children) {
        if (!c.running) continue;
        std::fprintf(options_.out, "[launch] %s did not stop, sending %s\n", c.spec.name.c_str(),
                     strsignal(sig));
        signal_node(c, sig);
      }
      std::fflush(options_.out);
    }
  }
  close(sfd);
  sigprocmask(SIG_SETMASK, &old_mask, nullptr);

  int rc = 0;
  for (auto& c : children) {
    exits_.push_back(c.exit);
    if (!c.exit.ok()) rc = 1;
  }
  return rc;
}

}  // namespace usv::launch
