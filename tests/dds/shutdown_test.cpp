// on_shutdown's registration: a signal calls the handler while the registration lives, never
// after it ends, and ending it waits for a call in progress. Each case runs in a forked child
// (EXPECT_EXIT): the signal mask and the one handler are per process.
#include "usv/dds/shutdown.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

using namespace std::chrono_literals;

namespace {

// Waits up to 10 s (sanitizer builds on a loaded machine) for flag.
bool eventually(const std::atomic<bool>& flag) {
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (!flag && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(1ms);
  return flag;
}

[[noreturn]] void finish(bool ok, const char* what) {
  if (!ok) std::fprintf(stderr, "FAIL: %s\n", what);
  std::exit(ok ? 0 : 1);
}

TEST(Shutdown, ASignalCallsTheHandlerWhileItsRegistrationLives) {
  EXPECT_EXIT(
      {
        usv::dds::block_shutdown_signals();
        std::atomic<bool> called{false};
        const auto registration = usv::dds::on_shutdown([&called] { called = true; });
        kill(getpid(), SIGTERM);
        finish(eventually(called), "SIGTERM did not call the handler");
      },
      ::testing::ExitedWithCode(0), "");
}

TEST(Shutdown, NoHandlerRunsAfterItsRegistrationEnds) {
  EXPECT_EXIT(
      {
        usv::dds::block_shutdown_signals();
        std::atomic<bool> first{false};
        std::atomic<bool> second{false};
        {
          const auto registration = usv::dds::on_shutdown([&first] { first = true; });
        }
        kill(getpid(), SIGINT);
        // The signal is remembered: a later registration is called at once or when it
        // arrives, so once it ran the signal has been handled without the first handler.
        const auto registration = usv::dds::on_shutdown([&second] { second = true; });
        const bool handled = eventually(second);
        finish(handled && !first, handled ? "the ended registration's handler ran"
                                          : "the signal never reached the second handler");
      },
      ::testing::ExitedWithCode(0), "");
}

TEST(Shutdown, EndingARegistrationWaitsForTheHandlerInProgress) {
  EXPECT_EXIT(
      {
        usv::dds::block_shutdown_signals();
        std::atomic<bool> started{false};
        std::atomic<bool> finished{false};
        {
          const auto live = usv::dds::on_shutdown([&started, &finished] {
            started = true;
            std::this_thread::sleep_for(300ms);
            finished = true;
          });
          kill(getpid(), SIGTERM);
          if (!eventually(started)) finish(false, "SIGTERM did not call the handler");
        }
        finish(finished, "the registration ended while its handler was still running");
      },
      ::testing::ExitedWithCode(0), "");
}

}  // namespace
