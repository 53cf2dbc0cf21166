#pragma once
// A launch file lists the nodes of a graph, each a separate process:
//
//   arguments:                       # overridable on the command line: name:=value
//     planner: {default: "$(share)/config/planners/astar.yaml", description: "..."}
//   nodes:
//     - name: chart                  # prefixes the node's output
//       executable: usv_chart_node   # looked up next to `usv`, then on PATH
//       args: [--chart, "$(share)/config/charts/zhoushan.yaml"]
//       required: false              # true (default): the graph stops when it exits
//       respawn: true                # restart it whenever it ends unasked (default false)
//       respawn_delay: 0.5           # seconds between its end and the restart (default 0)
//       namespace: /usv1             # ROS 2 namespace of its topics (default: the node's, /usv)
//       remap:                       # ROS 2 remap rules, resolved in that namespace
//         - {from: chart, to: /usv/chart}
//
// `namespace` and `remap` are ros2 launch's YAML keys, passed to the node as ros2 launch
// does: `--ros-args -r __ns:=/usv1 -r chart:=/usv/chart` after its args (command_line()).
// A namespace must be a valid ROS 2 namespace and each remap side a valid topic name (see
// usv/names/names.hpp); both take substitutions ("/usv$(arg n)").
//
// `respawn` and `respawn_delay` are ros2 launch's names. A respawnable node that ends
// (any exit, or a signal, that the launcher did not ask for) is started again after the
// delay, with USV_RESPAWN_COUNT=n in its environment (n = 1, 2, ...) so it can resume its
// output; its end counts as the end of a required node only once the launcher gives up
// respawning it (LauncherOptions: at most respawn_limit restarts within respawn_window).
// respawn_delay is 0..3600 s and needs respawn: true.
//
// Substitutions in `executable` and `args`: $(dir) the launch file's folder,
// $(share) the project's source folder, $(bin) the folder of the `usv` binary,
// $(out) the run's output folder, $(domain) the DDS domain id, $(arg NAME) a
// declared argument, $(env NAME) an environment variable.
#include <chrono>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace usv::launch {

class LaunchError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct NodeSpec {
  std::string name;
  std::string executable;  // resolved to a path by resolve_executables()
  std::vector<std::string> args;
  bool required = true;
  bool respawn = false;
  std::chrono::milliseconds respawn_delay{0};
  std::string ns;  // "": not given (the node's default namespace)
  std::vector<std::pair<std::string, std::string>> remaps;  // from, to
  // Environment variables set in the node's process (ros2 launch's `env`), on top of the
  // launcher's own; ROS_DOMAIN_ID and USV_RESPAWN_COUNT are the launcher's to set.
  std::vector<std::pair<std::string, std::string>> env;  // name, value
};

// The node's argv after the executable: its args, then --ros-args with the namespace and
// remaps when it has any.
std::vector<std::string> command_line(const NodeSpec& spec);

struct SubstitutionContext {
  std::string share_dir;
  std::string bin_dir;
  std::string out_dir;
  int domain_id = 0;
  std::map<std::string, std::string> argument_overrides;  // from name:=value
};

struct LaunchDescription {
  std::string file;
  std::vector<NodeSpec> nodes;
  std::map<std::string, std::string> arguments;  // final values
};

// Throws config::ConfigError for a malformed file, LaunchError for an unknown
// substitution or argument.
LaunchDescription load_launch_file(const std::filesystem::path& path,
                                   const SubstitutionContext& ctx);

// Replaces each node's executable with a path that exists and is executable;
// throws LaunchError naming the node and the executable otherwise.
void resolve_executables(LaunchDescription& description, const std::string& bin_dir);

}  // namespace usv::launch
