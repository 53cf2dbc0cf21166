#include "usv/launch/launch_file.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <set>

#include "usv/config/config_node.hpp"
#include "usv/names/names.hpp"
#include "usv/process/child.hpp"

namespace usv::launch {

namespace {

constexpr double kMaxRespawnDelaySeconds = 3600;

std::string substitute(const std::string& text, const std::string& where,
                       const std::map<std::string, std::string>& simple,
                       const std::map<std::string, std::string>& arguments) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    const auto open = text.find("$(", i);
    if (open == std::string::npos) {
      out += text.substr(i);
      break;
    }
    out += text.substr(i, open - i);
    const auto close = text.find(')', open);
    if (close == std::string::npos) throw LaunchError(where + ": unclosed $( in \"" + text + "\"");
    const std::string expr = text.substr(open + 2, close - open - 2);
    const auto space = expr.find(' ');
    const std::string head = expr.substr(0, space);
    const std::string arg = space == std::string::npos ? "" : expr.substr(space + 1);
    if (head == "arg") {
      const auto it = arguments.find(arg);
      if (it == arguments.end())
        throw LaunchError(where + ": $(arg " + arg + ") is not a declared argument");
      out += it->second;
    } else if (head == "env") {
      const char* v = std::getenv(arg.c_str());
      if (!v) throw LaunchError(where + ": $(env " + arg + "): environment variable not set");
      out += v;
    } else if (auto it = simple.find(head); it != simple.end() && arg.empty()) {
      out += it->second;
    } else {
      throw LaunchError(where + ": unknown substitution $(" + expr +
                        ") (known: dir, share, bin, out, domain, arg NAME, env NAME)");
    }
    i = close + 1;
  }
  return out;
}

}  // namespace

LaunchDescription load_launch_file(const std::filesystem::path& path,
                                   const SubstitutionContext& ctx) {
  const auto doc = config::ConfigNode::load_file(path);
  if (!doc.is_map()) doc.fail("", "a launch file must be a mapping with a nodes list");
  doc.allow_only({"arguments", "nodes"});
  LaunchDescription d;
  d.file = path.string();
  const std::map<std::string, std::string> simple = {
      {"dir", std::filesystem::absolute(path).parent_path().string()},
      {"share", ctx.share_dir},
      {"bin", ctx.bin_dir},
      {"out", ctx.out_dir},
      {"domain", std::to_string(ctx.domain_id)}};

  std::set<std::string> declared;
  if (auto args = doc.optional_child("arguments")) {
    for (const auto& name : args->keys()) {
      const auto spec = args->child(name);
      spec.allow_only({"default", "description"});
      declared.insert(name);
      const auto it = ctx.argument_overrides.find(name);
      const std::string raw =
          it != ctx.argument_overrides.end() ? it->second : spec.required<std::string>("default");
      d.arguments[name] = substitute(raw, d.file + ": arguments." + name, simple, {});
    }
  }
  for (const auto& [name, value] : ctx.argument_overrides) {
    if (!declared.count(name)) {
      std::string known;
      for (const auto& k : declared) known += (known.empty() ? "" : ", ") + k;
      throw LaunchError(d.file + ": " + name + ":=" + value +
                        ": no such argument (declared: " + (known.empty() ? "none" : known) + ")");
    }
  }

  std::set<std::string> names;
  for (const auto& n : doc.elements("nodes")) {
    n.allow_only({"name", "executable", "args", "required", "respawn", "respawn_delay", "namespace",
                  "remap", "env"});
    NodeSpec spec;
    spec.name = n.required<std::string>("name");
    if (spec.name.empty()) n.fail("name", "must not be empty");
    if (!names.insert(spec.name).second)
      n.fail("name", "two nodes are named \"" + spec.name + "\"");
    const std::string where = d.file + ": " + n.key_path("");
    spec.executable = substitute(n.required<std::string>("executable"), where + ".executable",
                                 simple, d.arguments);
    for (const auto& a : n.optional<std::vector<std::string>>("args", {})) {
      spec.args.push_back(substitute(a, where + ".args", simple, d.arguments));
    }
    spec.required = n.optional<bool>("required", true);
    spec.respawn = n.optional<bool>("respawn", false);
    if (n.has("respawn_delay")) {
      const double delay_s = n.required<double>("respawn_delay");
      // Beyond an hour it is a typo (milliseconds for seconds), not a plan.
      if (!std::isfinite(delay_s) || delay_s < 0 || delay_s > kMaxRespawnDelaySeconds) {
        n.fail("respawn_delay", "expected seconds in 0.." +
                                    std::to_string(int(kMaxRespawnDelaySeconds)) + ", got " +
                                    config::describe_value(n.yaml()["respawn_delay"]));
      }
      if (!spec.respawn) n.fail("respawn_delay", "has no effect without respawn: true");
      spec.respawn_delay = std::chrono::milliseconds(std::llround(delay_s * 1000.0));
    }
    if (n.has("namespace")) {
      spec.ns = substitute(n.required<std::string>("namespace"), where + ".namespace", simple,
                           d.arguments);
      if (const auto why = names::namespace_problem(spec.ns); !why.empty()) {
        throw LaunchError(d.file + ": node " + spec.name + ": " + n.key_path("namespace") + ": \"" +
                          spec.ns + "\" is not a valid ROS 2 namespace: it " + why +
                          " (e.g. /usv1)");
      }
    }
    if (n.has("remap")) {
      for (const auto& m : n.elements("remap")) {
        m.allow_only({"from", "to"});
        std::pair<std::string, std::string> rule;
        for (auto [key, value] : {std::pair{"from", &rule.first}, std::pair{"to", &rule.second}}) {
          *value = substitute(m.required<std::string>(key), where + ".remap", simple, d.arguments);
          if (const auto why = names::topic_problem(*value); !why.empty()) {
            throw LaunchError(d.file + ": node " + spec.name + ": " + m.key_path(key) + ": \"" +
                              *value + "\" is not a valid ROS 2 topic name: it " + why);
          }
        }
        spec.remaps.push_back(rule);
      }
    }
    if (n.has("env")) {
      for (const auto& e : n.elements("env")) {
        e.allow_only({"name", "value"});
        const std::string name = e.required<std::string>("name");
        const bool valid = !name.empty() && !std::isdigit(static_cast<unsigned char>(name[0])) &&
                           std::all_of(name.begin(), name.end(), [](unsigned char c) {
                             return std::isalnum(c) || c == '_';
                           });
        if (!valid) e.fail("name", "\"" + name + "\" is not an environment variable name (letters, digits, _)");
        if (name == "ROS_DOMAIN_ID" || name == "USV_RESPAWN_COUNT")
          e.fail("name", name + " is set by usv launch (--domain, respawns)");
        spec.env.emplace_back(name, substitute(e.required<std::string>("value"), where + ".env",
                                               simple, d.arguments));
      }
    }
    d.nodes.push_back(std::move(spec));
  }
  if (d.nodes.empty()) doc.fail("nodes", "a launch file needs at least one node");
  return d;
}

std::vector<std::string> command_line(const NodeSpec& spec) {
  std::vector<std::string> argv = spec.args;
  if (spec.ns.empty() && spec.remaps.empty()) return argv;
  argv.push_back("--ros-args");
  if (!spec.ns.empty()) argv.insert(argv.end(), {"-r", "__ns:=" + spec.ns});
  for (const auto& [from, to] : spec.remaps) argv.insert(argv.end(), {"-r", from + ":=" + to});
  return argv;
}

void resolve_executables(LaunchDescription& description, const std::string& bin_dir) {
  // The error_code overload: a path the file system refuses (a name over NAME_MAX) is not found,
  // reported below with the node, instead of a filesystem_error naming neither.
  const auto is_executable = [](const std::string& path) {
    std::error_code ec;
    return std::filesystem::is_regular_file(path, ec) && access(path.c_str(), X_OK) == 0;
  };
  for (auto& node : description.nodes) {
    bool found = false;
    if (node.executable.find('/') != std::string::npos) {
      found = is_executable(node.executable);
    } else if (const std::string local = bin_dir + "/" + node.executable; is_executable(local)) {
      node.executable = local;  // the build's own nodes before any on PATH
      found = true;
    } else if (const auto on_path = process::find_on_path(node.executable); !on_path.empty()) {
      node.executable = on_path.string();
      found = true;
    }
    if (!found) {
      throw LaunchError(description.file + ": node " + node.name + ": executable \"" +
                        node.executable + "\" not found (looked in " + bin_dir + " and PATH)");
    }
  }
}

}  // namespace usv::launch
