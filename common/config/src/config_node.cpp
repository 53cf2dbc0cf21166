#include "usv/config/config_node.hpp"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <sstream>

namespace usv::config {

namespace {
// The largest YAML file load_file reads (the shipped configs are a few kB; README.md, "What is
// promised and how it is tested").
constexpr std::uintmax_t kMaxYamlBytes = std::uintmax_t{16} << 20;

std::string compose(const std::string& file, const std::string& key, const std::string& message) {
  std::string where = file.empty() ? std::string("<config>") : file;
  if (!key.empty()) where += ": " + key;
  return where + ": " + message;
}
}  // namespace

ConfigError::ConfigError(const std::string& file, const std::string& key,
                         const std::string& message)
    : std::runtime_error(compose(file, key, message)), file_(file), key_(key) {}


std::string describe_value(const YAML::Node& node) {
  if (!node || node.IsNull()) return "nothing (null)";
  if (node.IsSequence()) return "a list of " + std::to_string(node.size()) + " items";
  if (node.IsMap()) return "a mapping";
  return "\"" + node.Scalar() + "\"";
}

ConfigNode ConfigNode::load_file(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::ifstream in(path);
  if (!in) throw ConfigError(name, "", "cannot open file (does it exist and is it readable?)");
  // Read in pieces up to the limit: a huge file is refused without being read whole, and a
  // device that never ends (/dev/zero) is refused at the limit. Pipes (`<(...)`) still work.
  std::string text;
  char piece[1 << 16];
  while (in.read(piece, sizeof(piece)) || in.gcount() > 0) {
    text.append(piece, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxYamlBytes) {
      throw ConfigError(name, "", "larger than the limit of " + std::to_string(kMaxYamlBytes) +
                                      " bytes for a YAML file");
    }
  }
  try {
    return ConfigNode(YAML::Load(text), name, "");
  } catch (const YAML::Exception& e) {
    throw ConfigError(name, "", "not valid YAML: " + e.msg + " at line " +
                                    std::to_string(e.mark.line + 1));
  }
}

ConfigNode ConfigNode::load_string(const std::string& text, const std::string& origin) {
  try {
    return ConfigNode(YAML::Load(text), origin, "");
  } catch (const YAML::Exception& e) {
    throw ConfigError(origin, "", "not valid YAML: " + e.msg);
  }
}

ConfigNode::ConfigNode(YAML::Node node, std::string file, std::string key_path)
    : node_(std::move(node)), file_(std::move(file)), key_path_(std::move(key_path)) {}

std::string ConfigNode::key_path(const std::string& key) const {
  if (key.empty()) return key_path_;
  if (key_path_.empty()) return key;
  return key_path_ + "." + key;
}

YAML::Node ConfigNode::at(const std::string& key) const {
  // operator[] on a const node never inserts.
  const YAML::Node& self = node_;
  return self[key];
}

bool ConfigNode::has(const std::string& key) const {
  if (!node_.IsMap()) return false;
  const YAML::Node value = at(key);
  return value.IsDefined() && !value.IsNull();
}

void ConfigNode::fail(const std::string& key, const std::string& message) const {
  throw ConfigError(file_, key_path(key), message);
}

ConfigNode ConfigNode::child(const std::string& key) const {
  if (!has(key)) fail(key, "missing required section (expected a mapping)");
  ConfigNode sub(at(key), file_, key_path(key));
  if (!sub.node_.IsMap()) sub.fail("", "expected a mapping, found " + describe_value(sub.node_));
  return sub;
}

std::optional<ConfigNode> ConfigNode::optional_child(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return child(key);
}

std::vector<ConfigNode> ConfigNode::elements(const std::string& key) const {
  if (!has(key)) fail(key, "missing required key (expected a list)");
  const YAML::Node seq = at(key);
  if (!seq.IsSequence()) fail(key, "expected a list, found " + describe_value(seq));
  std::vector<ConfigNode> out;
  for (std::size_t i = 0; i < seq.size(); ++i) {
    out.emplace_back(seq[i], file_, key_path(key) + "[" + std::to_string(i) + "]");
  }
  return out;
}

std::vector<std::string> ConfigNode::keys() const {
  std::vector<std::string> out;
  if (!node_.IsMap()) return out;
  for (const auto& kv : node_) {
    // YAML allows a list or a mapping as a key ({[a, b]: 1}); no setting is named so, and
    // converting one to a string would throw yaml-cpp's exception instead of ours.
    if (!kv.first.IsScalar()) fail("", "a key must be a plain name, found " + describe_value(kv.first));
    out.push_back(kv.first.Scalar());
  }
  return out;
}

void ConfigNode::allow_only(const std::vector<std::string>& known) const {
  if (!node_.IsMap()) {
    if (is_null()) return;
    fail("", "expected a mapping, found " + describe_value(node_));
  }
  for (const auto& key : keys()) {
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    fail(key, "unknown key (known keys: " + list + ")");
  }
}

std::filesystem::path ConfigNode::resolve_path(const std::string& value) const {
  std::filesystem::path p(value);
  if (p.is_absolute() || file_.empty()) return p;
  return std::filesystem::path(file_).parent_path() / p;
}

}  // namespace usv::config
