#include "usv/dds/shutdown.hpp"

#include <pthread.h>
#include <signal.h>

#include <mutex>
#include <thread>

namespace usv::dds {

namespace {
// Held while the handler runs, so ~ShutdownHandler cannot return during a call.
std::mutex mutex;
std::function<void()> handler;
bool requested = false;
}  // namespace

void block_shutdown_signals() {
  // A process started in the background by a non-interactive shell inherits SIGINT
  // as ignored, and an ignored signal never reaches sigwait: restore the default.
  signal(SIGINT, SIG_DFL);
  signal(SIGTERM, SIG_DFL);
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread([set] {
    int sig = 0;
    // Every signal after the first repeats the request: stopping is idempotent.
    while (sigwait(&set, &sig) == 0) {
      std::lock_guard<std::mutex> lock(mutex);
      requested = true;
      if (handler) handler();
    }
  }).detach();
}

ShutdownHandler on_shutdown(std::function<void()> h) {
  std::lock_guard<std::mutex> lock(mutex);
  handler = std::move(h);
  if (requested && handler) handler();
  return ShutdownHandler();
}

ShutdownHandler::~ShutdownHandler() {
  std::lock_guard<std::mutex> lock(mutex);
  handler = nullptr;
}

}  // namespace usv::dds
