#pragma once
// Runs a launch description: starts every node as a child process (in its own
// process group, with ROS_DOMAIN_ID set), prefixes each output line with the node's
// name, forwards Ctrl-C/SIGTERM as SIGINT to every node, and stops the graph when
// a required node exits. Nodes that do not stop within the grace period get
// SIGTERM, then SIGKILL.
#include <chrono>
#include <cstdio>

#include "usv/launch/launch_file.hpp"

namespace usv::launch {

struct LauncherOptions {
  int domain_id = 0;
  std::chrono::milliseconds grace{5000};  // SIGINT -> SIGTERM -> SIGKILL steps
  std::FILE* out = stdout;
};

struct NodeExit {
  std::string name;
  int exit_code = 0;     // meaningful when signal == 0
  int signal = 0;        // the signal that ended it, 0 if it exited
  bool stopped_by_us = false;
  bool ok() const;       // exit 0, or ended by our own stop request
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
