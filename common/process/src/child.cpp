#include "usv/process/child.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <thread>

extern char** environ;

namespace usv::process {

namespace {

std::string errno_text(int err) { return std::strerror(err); }

ExitStatus decode(int status) {
  ExitStatus s;
  if (WIFEXITED(status)) s.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) s.signal = WTERMSIG(status);
  return s;
}

// "NAME=value" strings for execve: the parent's environment with `overrides` applied.
std::vector<std::string> child_environment(
    const std::vector<std::pair<std::string, std::string>>& overrides) {
  std::vector<std::string> env;
  for (char** e = environ; e && *e; ++e) {
    const std::string entry(*e);
    const std::string name = entry.substr(0, entry.find('='));
    bool replaced = false;
    for (const auto& [key, value] : overrides) replaced = replaced || key == name;
    if (!replaced) env.push_back(entry);
  }
  for (const auto& [key, value] : overrides) env.push_back(key + "=" + value);
  return env;
}

std::vector<char*> c_strings(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (auto& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

// glibc 2.36's <sys/pidfd.h> declares pidfd_open without C linkage, so call it directly.
int open_pidfd(pid_t pid) { return static_cast<int>(syscall(SYS_pidfd_open, pid, 0)); }

void close_fd(int& fd) {
  if (fd >= 0) close(fd);
  fd = -1;
}

}  // namespace

Child spawn(const std::vector<std::string>& argv_in, const SpawnOptions& options) {
  if (argv_in.empty()) throw SpawnError("spawn: no executable given");
  // Everything the child needs is prepared here: between fork and exec it may only call
  // async-signal-safe functions (the parent can have other threads, Fast DDS's for one).
  std::vector<std::string> argv_strings = argv_in;
  std::vector<std::string> env_strings = child_environment(options.environment);
  std::vector<char*> argv = c_strings(argv_strings);
  std::vector<char*> envp = c_strings(env_strings);
  const std::string working_directory_string = options.working_directory.string();
  const char* working_directory =
      working_directory_string.empty() ? nullptr : working_directory_string.c_str();
  if (working_directory && !std::filesystem::is_directory(options.working_directory)) {
    throw SpawnError("cannot start " + argv_in[0] + " in " + working_directory_string +
                     ": no such directory");
  }

  using Output = SpawnOptions::Output;
  int out_read = -1, out_write = -1;
  if (options.output == Output::kPipe) {
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0) throw SpawnError("pipe: " + errno_text(errno));
    out_read = fds[0];
    out_write = fds[1];
  } else if (options.output != Output::kInherit) {
    const int mode = options.output == Output::kAppendToFile ? O_APPEND : O_TRUNC;
    out_write = open(options.output_file.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | mode, 0644);
    if (out_write < 0) {
      throw SpawnError(options.output_file.string() + ": cannot open for the output of " +
                       argv_in[0] + ": " + errno_text(errno));
    }
  }
  // The child writes its errno here when execve fails; on success exec closes it unread.
  int err_pipe[2];
  if (pipe2(err_pipe, O_CLOEXEC) != 0) {
    close_fd(out_read);
    close_fd(out_write);
    throw SpawnError("pipe: " + errno_text(errno));
  }

  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    const int err = errno;
    close_fd(out_read);
    close_fd(out_write);
    close(err_pipe[0]);
    close(err_pipe[1]);
    throw SpawnError("fork: " + errno_text(err));
  }
  if (pid == 0) {
    if (options.own_process_group) setpgid(0, 0);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    if (options.parent_death_signal != 0) {
      prctl(PR_SET_PDEATHSIG, options.parent_death_signal);
      // The parent may have died between fork and prctl: then no signal will come.
      if (getppid() != parent) raise(options.parent_death_signal);
    }
    if (out_write >= 0) {
      dup2(out_write, STDOUT_FILENO);
      dup2(out_write, STDERR_FILENO);
    }
    if (working_directory && chdir(working_directory) != 0) {
      const int err = errno;
      (void)!write(err_pipe[1], &err, sizeof err);
      _exit(127);
    }
    execve(argv[0], argv.data(), envp.data());
    const int err = errno;
    (void)!write(err_pipe[1], &err, sizeof err);
    _exit(127);
  }

  // Also here: the parent may signal the group before the child has run at all.
  if (options.own_process_group) setpgid(pid, pid);
  close(err_pipe[1]);
  close_fd(out_write);
  int exec_errno = 0;
  ssize_t n;
  do {
    n = read(err_pipe[0], &exec_errno, sizeof exec_errno);
  } while (n < 0 && errno == EINTR);
  close(err_pipe[0]);
  if (n == static_cast<ssize_t>(sizeof exec_errno)) {
    close_fd(out_read);
    int status = 0;
    waitpid(pid, &status, 0);
    throw SpawnError("cannot execute " + argv_in[0] + ": " + errno_text(exec_errno));
  }

  Child child;
  child.pid_ = pid;
  child.own_group_ = options.own_process_group;
  child.pidfd_ = open_pidfd(pid);  // -1 on an old kernel: wait_for then polls
  if (out_read >= 0) {
    // Non-blocking: one quiet child must never stall a reader that serves several.
    fcntl(out_read, F_SETFL, fcntl(out_read, F_GETFL) | O_NONBLOCK);
    child.output_fd_ = out_read;
  }
  return child;
}

Child::~Child() { release(); }

Child::Child(Child&& other) noexcept { *this = std::move(other); }

Child& Child::operator=(Child&& other) noexcept {
  if (this != &other) {
    release();
    pid_ = std::exchange(other.pid_, -1);
    pidfd_ = std::exchange(other.pidfd_, -1);
    output_fd_ = std::exchange(other.output_fd_, -1);
    own_group_ = other.own_group_;
    status_ = std::exchange(other.status_, std::nullopt);
  }
  return *this;
}

void Child::release() {
  if (pid_ > 0 && !status_) {
    signal_group(SIGKILL);
    wait();
  }
  close_fd(pidfd_);
  close_fd(output_fd_);
  pid_ = -1;
}

void Child::close_output() { close_fd(output_fd_); }

void Child::signal(int sig) {
  if (pid_ > 0 && !status_) kill(pid_, sig);
}

void Child::signal_group(int sig) {
  if (pid_ <= 0) return;
  if (own_group_ && kill(-pid_, sig) == 0) return;
  signal(sig);
}

std::optional<ExitStatus> Child::try_wait() {
  if (status_ || pid_ <= 0) return status_;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) == pid_) status_ = decode(status);
  return status_;
}

std::optional<ExitStatus> Child::wait_for(std::chrono::milliseconds timeout) {
  using clock = std::chrono::steady_clock;
  const auto deadline = clock::now() + timeout;
  while (!try_wait()) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - clock::now());
    if (left.count() <= 0) return std::nullopt;
    if (pidfd_ >= 0) {
      pollfd p{pidfd_, POLLIN, 0};
      poll(&p, 1, static_cast<int>(left.count()) + 1);
    } else {
      std::this_thread::sleep_for(std::min(left, std::chrono::milliseconds(10)));
    }
  }
  return status_;
}

ExitStatus Child::wait() {
  if (status_ || pid_ <= 0) return status_.value_or(ExitStatus{});
  int status = 0;
  pid_t r;
  do {
    r = waitpid(pid_, &status, 0);
  } while (r < 0 && errno == EINTR);
  status_ = r == pid_ ? decode(status) : ExitStatus{-1, 0};
  return *status_;
}

std::filesystem::path find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  const std::string dirs = path ? path : "";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const auto end = dirs.find(':', start);
    const auto dir = dirs.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!dir.empty()) {
      const auto candidate = std::filesystem::path(dir) / name;
      std::error_code ec;  // a name over NAME_MAX is simply not on PATH
      if (std::filesystem::is_regular_file(candidate, ec) && access(candidate.c_str(), X_OK) == 0) {
        return candidate;
      }
    }
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return {};
}

}  // namespace usv::process
