#pragma once
// ROS 2 names, as the graph's nodes resolve their topics. A node uses relative topic names
// ("chart", "state", ...) and resolves them in its namespace, as a ROS 2 node does: in the
// default namespace /usv, "chart" is /usv/chart, exactly today's name; in /usv1 it is
// /usv1/chart. Absolute names ("/rosout") stay themselves. A remap rule FROM:=TO replaces a
// name whose resolved form equals FROM's (both resolved in the node's namespace), so
// `-r chart:=/usv/chart` lets the vessels of /usv1, /usv2, ... share one chart.
//
// The rules are ROS 2's (rcl's topic and rmw's namespace validation), for the characters
// the graph uses: tokens of [A-Za-z0-9_] separated by single '/', no token starting with a
// digit, no trailing '/'. A namespace is absolute (starts with '/'); "/" alone is the root.
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace usv::names {

// The namespace of every node unless told otherwise: today's topic names, byte for byte.
constexpr const char* kDefaultNamespace = "/usv";

class NameError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Why `ns` is not a valid ROS 2 namespace ("must start with '/'", ...), or "" if it is one.
std::string namespace_problem(const std::string& ns);
// The same for a topic name, relative ("chart") or absolute ("/usv/chart").
std::string topic_problem(const std::string& name);

struct Remap {
  std::string from, to;
  bool operator==(const Remap& o) const { return from == o.from && to == o.to; }
};
// "chart:=/usv/chart" -> {chart, /usv/chart}; throws NameError naming `rule` when it is not
// FROM:=TO with two valid topic names.
Remap parse_remap(const std::string& rule);

class NameResolver {
 public:
  // Throws NameError for an invalid namespace or remap (naming the value and the rule broken).
  explicit NameResolver(std::string ns = kDefaultNamespace, std::vector<Remap> remaps = {});
  // The ROS name: "chart" -> "/usv1/chart", after remapping.
  std::string resolve(const std::string& name) const;
  // The DDS topic that carries it: "rt/usv1/chart".
  std::string dds_topic(const std::string& name) const { return "rt" + resolve(name); }
  // The node's name in /rosout: `node` in the default namespace (as before namespaces), else
  // ROS 2's logger name, the namespace's tokens and the node joined by '.' ("usv1.simulator").
  std::string logger_name(const std::string& node) const;
  const std::string& ns() const { return ns_; }
  const std::vector<Remap>& remaps() const { return remaps_; }

 private:
  std::string plain(const std::string& name) const;  // resolved, without remapping
  std::string ns_;
  std::vector<Remap> remaps_;
};

// A node's command line with ROS 2's --ros-args sections taken out: each runs from
// --ros-args to a lone "--" (or the end), and may hold `-r`/`--remap` rules, of which
// `__ns:=NS` sets the namespace. Throws NameError for anything else in a section (naming
// it) and for a bad rule.
struct RosArgs {
  std::vector<std::string> rest;  // the node's own arguments
  std::optional<std::string> ns;
  std::vector<Remap> remaps;
};
RosArgs take_ros_args(const std::vector<std::string>& args);

// The resolver of a node given `--namespace` (namespace_option) and its --ros-args; throws
// NameError when both set the namespace or either value is not a valid namespace.
NameResolver make_resolver(const std::optional<std::string>& namespace_option,
                           const RosArgs& ros_args);

}  // namespace usv::names
