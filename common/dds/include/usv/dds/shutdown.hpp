#pragma once
// Ctrl-C and SIGTERM for a node. Call block_shutdown_signals() first thing in main,
// before any DDS entity exists: Fast DDS starts threads, which inherit the blocked
// signal mask, so the signal can only reach the one thread that sigwaits for it and
// calls the handler outside signal context. A signal that arrives before
// on_shutdown() is called is remembered and delivered then.
#include <functional>

namespace usv::dds {

void block_shutdown_signals();
void on_shutdown(std::function<void()> handler);

}  // namespace usv::dds
