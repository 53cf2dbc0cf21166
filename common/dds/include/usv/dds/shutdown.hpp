#pragma once
// Ctrl-C and SIGTERM for a node. Call block_shutdown_signals() first thing in main,
// before any DDS entity exists: Fast DDS starts threads, which inherit the blocked
// signal mask, so the signal can only reach the one thread that sigwaits for it and
// calls the handler outside signal context. A signal that arrives before
// on_shutdown() is called is remembered and delivered then.
#include <functional>

namespace usv::dds {

void block_shutdown_signals();

class ShutdownHandler;

// Registers the handler; one at a time, a second call replaces the first.
[[nodiscard]] ShutdownHandler on_shutdown(std::function<void()> handler);

// While it lives, a shutdown signal calls the handler. Its destructor removes the handler
// and waits for a call in progress, so declare it after the object the handler stops: it
// goes first. (A handler that outlived its object let a SIGTERM arriving while main
// destroyed a node call stop() on it: ASan and UBSan in the secured fleet test.)
class ShutdownHandler {
 public:
  ~ShutdownHandler();
  ShutdownHandler(const ShutdownHandler&) = delete;
  ShutdownHandler& operator=(const ShutdownHandler&) = delete;

 private:
  // Only on_shutdown makes one: a stray registration would remove another's handler.
  ShutdownHandler() = default;
  friend ShutdownHandler on_shutdown(std::function<void()> handler);
};

}  // namespace usv::dds
