#pragma once
// A child process: spawn() starts an executable with the signal state a node needs (nothing
// blocked, SIGINT and SIGTERM at their defaults, whatever the parent did), usually as the
// leader of a process group of its own, with its stdout and stderr in a pipe or a file. A
// failure to execute is reported by spawn() itself, as a SpawnError naming the file, not by
// an exit status the caller has to decode.
#include <signal.h>
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace usv::process {

class SpawnError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ExitStatus {
  int exit_code = 0;  // meaningful when signal == 0
  int signal = 0;     // the signal that ended it, 0 if it exited
  // As a shell reports it: the exit code, or 128 + the signal.
  int shell_code() const { return signal != 0 ? 128 + signal : exit_code; }
};

struct SpawnOptions {
  enum class Output {
    kInherit,         // the parent's stdout and stderr
    kPipe,            // both into one pipe: Child::output_fd(), non-blocking
    kAppendToFile,    // both appended to `output_file`
    kTruncateToFile,  // both written to `output_file`, emptied first
  };
  Output output = Output::kInherit;
  std::filesystem::path output_file;
  // Set (or replaced) in the child's environment.
  std::vector<std::pair<std::string, std::string>> environment;
  // Leader of a new process group, so signal_group() reaches whatever it starts in turn and a
  // terminal's Ctrl-C reaches only the parent.
  bool own_process_group = true;
  // The child's working directory (empty: the parent's). A relative argv[0] is found from
  // there. Tools that litter their working folder (GMT's gmt.history) get a temporary one.
  std::filesystem::path working_directory;
  // Sent to the child when the thread that spawned it ends, however it ends (SIGKILL
  // included), so no child outlives a parent that could not stop it; 0: none. Linux's
  // PR_SET_PDEATHSIG: the parent is the spawning *thread*, so spawn from one that lives as
  // long as the child should. A parent already gone when the child starts is caught too.
  int parent_death_signal = SIGTERM;
};

class Child {
 public:
  Child() = default;
  // Still running: SIGKILL to its group (or to it) and reaped, so nothing outlives the handle.
  ~Child();
  Child(Child&& other) noexcept;
  Child& operator=(Child&& other) noexcept;
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  pid_t pid() const { return pid_; }
  // The read end of the output pipe (SpawnOptions::Output::kPipe), else -1.
  int output_fd() const { return output_fd_; }
  void close_output();

  // To the process, while it has not been reaped.
  void signal(int sig);
  // To its process group (which may outlive it), or to the process if it leads none.
  void signal_group(int sig);

  // Reaps it if it has ended; nullopt while it runs.
  std::optional<ExitStatus> try_wait();
  // Waits at most `timeout`; nullopt if it is still running then.
  std::optional<ExitStatus> wait_for(std::chrono::milliseconds timeout);
  ExitStatus wait();
  bool running() { return !try_wait(); }

 private:
  friend Child spawn(const std::vector<std::string>& argv, const SpawnOptions& options);
  void release();

  pid_t pid_ = -1;
  int pidfd_ = -1;  // to wait with a timeout without polling
  int output_fd_ = -1;
  bool own_group_ = false;
  std::optional<ExitStatus> status_;
};

// The executable file `name` in the first PATH folder that has one (empty entries
// skipped), or an empty path: spawn() itself does not search PATH.
std::filesystem::path find_on_path(const std::string& name);

// Starts argv[0], a path (no PATH search), with argv. Throws SpawnError naming the file when
// it cannot be executed, or the output file when it cannot be opened.
Child spawn(const std::vector<std::string>& argv, const SpawnOptions& options = {});

}  // namespace usv::process
