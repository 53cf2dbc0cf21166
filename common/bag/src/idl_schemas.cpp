#include "usv/bag/idl_schemas.hpp"

#include <map>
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

std::optional<std::string> omgidl_schema_text(const std::string& ros_name) {
  std::set<std::string> done;
  std::string out;
  if (!append_with_dependencies(ros_name, done, out)) return std::nullopt;
  return out;
}

}  // namespace usv::bag
