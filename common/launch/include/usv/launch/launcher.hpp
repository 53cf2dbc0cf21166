#pragma once
// Runs a launch description: starts every node as a child process (in its own
// process group, with ROS_DOMAIN_ID set), prefixes each output line with the node's
// name, forwards Ctrl-C/SIGTERM as SIGINT to every node, and stops the graph when
// a required node exits. Nodes that do not stop within the grace period get
// SIGTERM, then SIGKILL. A node with `respawn: true` that ends unasked is started
// again after its respawn_delay, unless it has already been restarted respawn_limit
// times within respawn_window (a crash loop): then its end is final, as without respawn.
#include <chrono>
#include <cstdio>
#include <string>

#include "usv/launch/launch_file.hpp"

namespace usv::launch {

struct LauncherOptions {
  int domain_id = 0;
  std::chrono::milliseconds grace{5000};  // SIGINT -> SIGTERM -> SIGKILL steps
  std::FILE* out = stdout;
  int respawn_limit = 5;                            // restarts of one node ...
  std::chrono::milliseconds respawn_window{60000};  // ... within this long
};

struct NodeExit {
  std::string name;
  int exit_code = 0;  // meaningful when signal == 0
  int signal = 0;     // the signal that ended it, 0 if it exited
  bool stopped_by_us = false;
  int respawns = 0;                // how often it was started again
  bool respawn_cancelled = false;  // it was waiting to be respawned when the graph stopped
  std::string how() const;         // "exited with status 3", "killed by signal 9 (Killed)"
  bool ok() const;  // exit 0, or ended by our own stop request (or while awaiting respawn)
};

class Launcher {
 public:
  Launcher(LaunchDescription description, LauncherOptions options);
  // Blocks until every node has ended. 0 when every node ended well.
  int run();
  const std::vector<NodeExit>& exits() const { return exits_; }

 private:
  LaunchDescription description_;
  LauncherOptions options_;
  std::vector<NodeExit> exits_;
};

}  // namespace usv::launch
