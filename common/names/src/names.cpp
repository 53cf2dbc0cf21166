#include "usv/names/names.hpp"

#include <cctype>

namespace usv::names {

namespace {

bool name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '/';
}

// The rules a namespace and a topic name share, for the part after a leading '/'.
std::string token_problem(const std::string& name) {
  for (char c : name) {
    if (!name_char(c))
      return std::string("contains '") + c + "' (allowed: A-Z a-z 0-9 _ and / between tokens)";
  }
  if (name.find("//") != std::string::npos) return "contains '//' (an empty token)";
  if (name.size() > 1 && name.back() == '/') return "ends with '/'";
  for (std::size_t i = 0; i < name.size(); ++i) {
    const bool token_start = i == 0 || name[i - 1] == '/';
    if (token_start && std::isdigit(static_cast<unsigned char>(name[i])))
      return "has a token that starts with a digit";
  }
  return "";
}

}  // namespace

std::string namespace_problem(const std::string& ns) {
  if (ns.empty()) return "is empty (the root namespace is \"/\")";
  if (ns[0] != '/') return "must start with '/'";
  return token_problem(ns);
}

std::string topic_problem(const std::string& name) {
  if (name.empty()) return "is empty";
  if (name == "/") return "is only '/'";
  return token_problem(name);
}

Remap parse_remap(const std::string& rule) {
  const auto pos = rule.find(":=");
  if (pos == std::string::npos)
    throw NameError("remap \"" + rule + "\": expected FROM:=TO (e.g. chart:=/usv/chart)");
  Remap r{rule.substr(0, pos), rule.substr(pos + 2)};
  if (r.from == "__ns") {
    if (const auto why = namespace_problem(r.to); !why.empty())
      throw NameError("__ns:=" + r.to + ": \"" + r.to + "\" is not a valid ROS 2 namespace: it " +
                      why);
    return r;
  }
  for (const auto* part : {&r.from, &r.to}) {
    if (const auto why = topic_problem(*part); !why.empty())
      throw NameError("remap \"" + rule + "\": \"" + *part +
                      "\" is not a valid ROS 2 topic name: it " + why);
  }
  return r;
}

NameResolver::NameResolver(std::string ns, std::vector<Remap> remaps)
    : ns_(std::move(ns)), remaps_(std::move(remaps)) {
  if (const auto why = namespace_problem(ns_); !why.empty())
    throw NameError("namespace \"" + ns_ + "\" is not a valid ROS 2 namespace: it " + why);
  for (const auto& r : remaps_) parse_remap(r.from + ":=" + r.to);
}

std::string NameResolver::plain(const std::string& name) const {
  if (!name.empty() && name[0] == '/') return name;
  return (ns_ == "/" ? "" : ns_) + "/" + name;
}

std::string NameResolver::resolve(const std::string& name) const {
  const std::string resolved = plain(name);
  for (const auto& r : remaps_) {
    if (plain(r.from) == resolved) return plain(r.to);
  }
  return resolved;
}

std::string NameResolver::logger_name(const std::string& node) const {
  if (ns_ == kDefaultNamespace || ns_ == "/") return node;
  std::string dotted = ns_.substr(1);
  for (auto& c : dotted) {
    if (c == '/') c = '.';
  }
  return dotted + "." + node;
}

RosArgs take_ros_args(const std::vector<std::string>& args) {
  RosArgs out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] != "--ros-args") {
      out.rest.push_back(args[i]);
      continue;
    }
    for (++i; i < args.size() && args[i] != "--"; ++i) {
      if (args[i] != "-r" && args[i] != "--remap") {
        throw NameError("--ros-args: \"" + args[i] +
                        "\" is not supported (only -r FROM:=TO and -r __ns:=/NAMESPACE)");
      }
      if (++i == args.size()) throw NameError("--ros-args: " + args[i - 1] + " needs FROM:=TO");
      const Remap r = parse_remap(args[i]);
      if (r.from == "__ns")
        out.ns = r.to;
      else
        out.remaps.push_back(r);
    }
  }
  return out;
}

NameResolver make_resolver(const std::optional<std::string>& namespace_option,
                           const RosArgs& ros_args) {
  if (namespace_option && ros_args.ns && *namespace_option != *ros_args.ns) {
    throw NameError("--namespace " + *namespace_option +
                    " and --ros-args -r __ns:=" + *ros_args.ns + " disagree: give one");
  }
  const std::string ns = namespace_option.value_or(ros_args.ns.value_or(kDefaultNamespace));
  if (const auto why = namespace_problem(ns); !why.empty()) {
    throw NameError((namespace_option ? "--namespace " : "--ros-args -r __ns:=") + ns + ": \"" +
                    ns + "\" is not a valid ROS 2 namespace: it " + why);
  }
  return NameResolver(ns, ros_args.remaps);
}

}  // namespace usv::names
