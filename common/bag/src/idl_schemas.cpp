#include "usv/bag/idl_schemas.hpp"

#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <vector>

namespace usv::bag {

namespace detail {
const std::map<std::string, std::string>& embedded_idl();
}

std::string ros_name_from_dds_type(const std::string& dds_type_name) {
  std::vector<std::string> parts;
  std::size_t pos = 0;
  while (true) {
    const std::size_t next = dds_type_name.find("::", pos);
    parts.push_back(dds_type_name.substr(pos, next - pos));
    if (next == std::string::npos) break;
    pos = next + 2;
  }
  if (parts.size() >= 2 && parts[parts.size() - 2] == "dds_") {
    parts.erase(parts.end() - 2);
    std::string& last = parts.back();
    if (!last.empty() && last.back() == '_') last.pop_back();
  }
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? "/" : "") + parts[i];
  return out;
}

namespace {

std::string strip_comment(const std::string& line) {
  const std::size_t at = line.find("//");
  std::string s = at == std::string::npos ? line : line.substr(0, at);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.pop_back();
  return s;
}

bool starts_with(const std::string& s, const std::string& prefix) {
  const std::size_t first = s.find_first_not_of(" \t");
  return first != std::string::npos && s.compare(first, prefix.size(), prefix) == 0;
}

// Appends `key`'s body after its dependencies; false if something is missing.
bool append_with_dependencies(const std::string& key, std::set<std::string>& done,
                              std::string& out) {
  if (done.count(key)) return true;
  done.insert(key);
  const auto& table = detail::embedded_idl();
  const auto it = table.find(key);
  if (it == table.end()) return false;
  std::istringstream in(it->second);
  std::string line, body;
  while (std::getline(in, line)) {
    if (starts_with(line, "#include")) {
      const std::size_t open = line.find('"');
      const std::size_t close = line.rfind(".idl\"");
      if (open == std::string::npos || close == std::string::npos || close <= open) return false;
      if (!append_with_dependencies(line.substr(open + 1, close - open - 1), done, out)) {
        return false;
      }
      continue;
    }
    if (starts_with(line, "#")) continue;  // include guards
    const std::string code = strip_comment(line);
    if (code.find_first_not_of(" \t") == std::string::npos) continue;
    body += code + "\n";
  }
  out += body;
  return true;
}

}  // namespace

std::vector<std::string> idl_type_names() {
  std::vector<std::string> names;
  for (const auto& entry : detail::embedded_idl()) names.push_back(entry.first);
  return names;
}

std::optional<std::string> omgidl_schema_text(const std::string& ros_name) {
  std::set<std::string> done;
  std::string out;
  if (!append_with_dependencies(ros_name, done, out)) return std::nullopt;
  return out;
}

namespace {

// IDL primitive -> .msg primitive (rosidl's mapping).
const std::map<std::string, std::string>& msg_primitives() {
  static const std::map<std::string, std::string> table = {
      {"boolean", "bool"},   {"octet", "byte"},    {"char", "char"},      {"float", "float32"},
      {"double", "float64"}, {"int8", "int8"},     {"uint8", "uint8"},    {"int16", "int16"},
      {"uint16", "uint16"},  {"int32", "int32"},   {"uint32", "uint32"},  {"int64", "int64"},
      {"uint64", "uint64"},  {"string", "string"}, {"wstring", "wstring"}};
  return table;
}

// "std_msgs::msg::Header" -> "std_msgs/Header" (the form .msg fields and rosbag2's MSG: lines
// use); a primitive -> its .msg name; "" for anything else.
std::string msg_type(const std::string& idl_type) {
  const auto& primitives = msg_primitives();
  if (const auto it = primitives.find(idl_type); it != primitives.end()) return it->second;
  static const std::regex scoped(R"(^([A-Za-z]\w*)::msg::([A-Za-z]\w*)$)");
  std::smatch m;
  if (std::regex_match(idl_type, m, scoped)) return m[1].str() + "/" + m[2].str();
  return "";
}

std::string trim(const std::string& s) {
  const std::size_t first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const std::size_t last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

// The type's own .msg text and the "pkg/Type" names of the non-primitive types it uses.
struct MsgSpec {
  std::string text;
  std::set<std::string> dependencies;
};

std::optional<MsgSpec> msg_spec(const std::string& ros_name) {
  const auto& table = detail::embedded_idl();
  const auto it = table.find(ros_name);
  if (it == table.end()) return std::nullopt;
  const std::size_t slash = ros_name.rfind('/');
  const std::string struct_name = ros_name.substr(slash + 1);
  static const std::regex constant(R"(^const\s+(\w+)\s+(\w+)\s*=\s*([^;]+);$)");
  static const std::regex sequence(R"(^sequence<\s*([\w:]+)\s*(?:,\s*(\d+)\s*)?>\s+(\w+);$)");
  static const std::regex array(R"(^([\w:]+)\s+(\w+)\[(\d+)\];$)");
  static const std::regex plain(R"(^([\w:]+)\s+(\w+);$)");
  MsgSpec spec;
  std::string constants, fields;
  bool in_struct = false, done = false;
  std::istringstream in(it->second);
  std::string line;
  while (std::getline(in, line) && !done) {
    const std::size_t slashes = line.find("//");
    const std::string comment = slashes == std::string::npos ? "" : trim(line.substr(slashes + 2));
    const std::string code = trim(slashes == std::string::npos ? line : line.substr(0, slashes));
    if (code.empty() || code[0] == '#') continue;
    std::smatch m;
    if (!in_struct) {
      if (std::regex_match(code, m, constant)) {
        const std::string type = msg_type(m[1].str());
        if (type.empty() || type.find('/') != std::string::npos) return std::nullopt;
        constants += type + " " + m[2].str() + "=" + trim(m[3].str()) + "\n";
      } else if (code == "struct " + struct_name + " {") {
        in_struct = true;
      }
      continue;
    }
    if (code == "};") {
      done = true;
      continue;
    }
    std::string type, name, suffix;
    if (std::regex_match(code, m, sequence)) {
      type = m[1].str();
      suffix = m[2].matched ? "[<=" + m[2].str() + "]" : "[]";
      name = m[3].str();
    } else if (std::regex_match(code, m, array)) {
      type = m[1].str();
      name = m[2].str();
      suffix = "[" + m[3].str() + "]";
    } else if (std::regex_match(code, m, plain)) {
      type = m[1].str();
      name = m[2].str();
    } else {
      return std::nullopt;
    }
    const std::string msg = msg_type(type);
    if (msg.empty()) return std::nullopt;
    if (msg.find('/') != std::string::npos) spec.dependencies.insert(msg);
    fields += msg + suffix + " " + name + (comment.empty() ? "" : "  # " + comment) + "\n";
  }
  if (!done) return std::nullopt;
  spec.text = constants + (constants.empty() ? "" : "\n") + fields;
  return spec;
}

// "std_msgs/Header" -> "std_msgs/msg/Header", the key of the embedded table.
std::string table_key(const std::string& msg_name) {
  const std::size_t slash = msg_name.find('/');
  return msg_name.substr(0, slash) + "/msg" + msg_name.substr(slash);
}

}  // namespace

std::optional<std::string> ros2msg_text(const std::string& ros_name) {
  const auto spec = msg_spec(ros_name);
  if (!spec) return std::nullopt;
  return spec->text;
}

std::optional<std::string> ros2msg_schema_text(const std::string& ros_name) {
  std::set<std::string> seen;
  bool missing = false;
  // Recursion as in rosbag2's MessageDefinitionCache::get_full_text, so our text is byte for
  // byte what it would write for the same .msg files.
  std::function<std::string(const std::string&)> append = [&](const std::string& key) {
    const auto spec = msg_spec(key);
    if (!spec) {
      missing = true;
      return std::string();
    }
    std::string out = spec->text;
    for (const std::string& dep : spec->dependencies) {
      if (!seen.insert(dep).second) continue;
      out += "\n" + std::string(80, '=') + "\nMSG: " + dep + "\n" + append(table_key(dep));
    }
    return out;
  };
  std::string text = append(ros_name);
  if (missing) return std::nullopt;
  return text;
}

}  // namespace usv::bag
