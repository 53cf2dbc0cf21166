#include "usv/launch/launcher.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/signalfd.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

namespace usv::launch {

bool NodeExit::ok() const {
  if (signal == 0) return exit_code == 0;
  return stopped_by_us && (signal == SIGINT || signal == SIGTERM);
}

namespace {

struct Child {
  NodeSpec spec;
  pid_t pid = -1;
  int out_fd = -1;
  std::string pending;  // output after the last newline
  bool running = false;
  std::chrono::steady_clock::time_point ended;  // when it was reaped
  NodeExit exit;
};

// Each node leads its own process group; signalling the group reaches the helpers
// a node started too (a shell's `sleep`, say), which would otherwise outlive it.
void signal_node(const Child& c, int sig) {
  if (kill(-c.pid, sig) != 0) kill(c.pid, sig);
}

// After a node ends, its output pipe may still be held open by an orphaned
// grandchild; read what it wrote for this long, then stop waiting on it.
constexpr std::chrono::milliseconds kDrainAfterExit{1000};

void emit_lines(Child& c, std::FILE* out, bool flush_partial) {
  std::size_t start = 0;
  while (true) {
    const auto nl = c.pending.find('\n', start);
    if (nl == std::string::npos) break;
    std::fprintf(out, "[%s] %s\n", c.spec.name.c_str(), c.pending.substr(start, nl - start).c_str());
    start = nl + 1;
  }
  c.pending.erase(0, start);
  if (flush_partial && !c.pending.empty()) {
    std::fprintf(out, "[%s] %s\n", c.spec.name.c_str(), c.pending.c_str());
    c.pending.clear();
  }
  std::fflush(out);
}

pid_t spawn(const NodeSpec& spec, int domain_id, int& out_fd, const sigset_t& old_mask) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw LaunchError(std::string("pipe: ") + std::strerror(errno));
  const pid_t pid = fork();
  if (pid < 0) throw LaunchError(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    // Child: own process group, so a terminal's Ctrl-C reaches only the launcher,
    // which forwards it; default signal handling; output into the pipe.
    setpgid(0, 0);
    sigprocmask(SIG_SETMASK, &old_mask, nullptr);
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    dup2(fds[1], STDOUT_FILENO);
    dup2(fds[1], STDERR_FILENO);
    setenv("ROS_DOMAIN_ID", std::to_string(domain_id).c_str(), 1);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(spec.executable.c_str()));
    for (const auto& a : spec.args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(spec.executable.c_str(), argv.data());
    const std::string msg = "cannot execute " + spec.executable + ": " + std::strerror(errno) + "\n";
    (void)!write(STDERR_FILENO, msg.data(), msg.size());
    _exit(127);
  }
  close(fds[1]);
  // Non-blocking: one quiet node must never stall the others' output or the reaping.
  fcntl(fds[0], F_SETFL, fcntl(fds[0], F_GETFL) | O_NONBLOCK);
  out_fd = fds[0];
  return pid;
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

  std::vector<Child> children;
  for (const auto& spec : description_.nodes) {
    Child c;
    c.spec = spec;
    c.exit.name = spec.name;
    c.pid = spawn(spec, options_.domain_id, c.out_fd, old_mask);
    c.running = true;
    std::fprintf(options_.out, "[launch] started %s (pid %d): %s\n", spec.name.c_str(), c.pid,
                 spec.executable.c_str());
    children.push_back(std::move(c));
  }
  std::fflush(options_.out);

  using clock = std::chrono::steady_clock;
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
    }
  };

  auto any_open = [&] {
    for (const auto& c : children) {
      if (c.running || c.out_fd >= 0) return true;
    }
    return false;
  };

  while (any_open()) {
    std::vector<pollfd> fds;
    fds.push_back({sfd, POLLIN, 0});
    for (const auto& c : children) {
      if (c.out_fd >= 0) fds.push_back({c.out_fd, POLLIN, 0});
    }
    poll(fds.data(), fds.size(), 100);

    signalfd_siginfo si;
    while (read(sfd, &si, sizeof si) == static_cast<ssize_t>(sizeof si)) {
      if (si.ssi_signo == SIGINT || si.ssi_signo == SIGTERM) {
        begin_stop(std::string("received ") + strsignal(static_cast<int>(si.ssi_signo)));
      }
    }
    for (auto& c : children) {
      if (c.out_fd < 0) continue;
      char buf[4096];
      const ssize_t n = read(c.out_fd, buf, sizeof buf);
      if (n < 0 && (errno == EAGAIN || errno == EINTR)) continue;
      if (n > 0) {
        c.pending.append(buf, static_cast<std::size_t>(n));
        emit_lines(c, options_.out, false);
      } else {
        emit_lines(c, options_.out, true);
        close(c.out_fd);
        c.out_fd = -1;
      }
    }
    for (auto& c : children) {
      if (!c.running) continue;
      int status = 0;
      if (waitpid(c.pid, &status, WNOHANG) != c.pid) continue;
      c.running = false;
      c.ended = clock::now();
      if (WIFEXITED(status)) c.exit.exit_code = WEXITSTATUS(status);
      if (WIFSIGNALED(status)) c.exit.signal = WTERMSIG(status);
      const std::string how = c.exit.signal ? std::string("killed by ") + strsignal(c.exit.signal)
                                            : "exited with status " + std::to_string(c.exit.exit_code);
      std::fprintf(options_.out, "[launch] %s %s\n", c.spec.name.c_str(), how.c_str());
      std::fflush(options_.out);
      if (c.spec.required && !stopping) begin_stop("required node " + c.spec.name + " ended");
      if (!c.spec.required && !c.exit.ok() && !stopping) {
        std::fprintf(options_.out, "[launch] warning: node %s failed; the graph goes on\n", c.spec.name.c_str());
      }
    }
    for (auto& c : children) {
      if (!c.running && c.out_fd >= 0 && clock::now() - c.ended > kDrainAfterExit) {
        emit_lines(c, options_.out, true);
        close(c.out_fd);
        c.out_fd = -1;
        signal_node(c, SIGKILL);  // the leftovers of a node that has ended
      }
    }
    if (stopping && clock::now() - stage_time > options_.grace && stop_stage < 3) {
      ++stop_stage;
      stage_time = clock::now();
      const int sig = stop_stage == 2 ? SIGTERM : SIGKILL;
      for (auto& c : children) {
        if (!c.running) continue;
        std::fprintf(options_.out, "[launch] %s did not stop, sending %s\n", c.spec.name.c_str(), strsignal(sig));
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
