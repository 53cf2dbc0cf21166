#pragma once
// Typed access to one YAML mapping, remembering where it came from, so that every
// error can say "file: key: what was expected, what was found". Every settings
// struct in the project is read through this class and validated in one place.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace usv::config {

// A setting is missing, of the wrong type, out of range, or the file is unreadable.
class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& file, const std::string& key, const std::string& message);
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  std::string key_;
};

class ConfigNode {
 public:
  // Parses a YAML file; a missing file or a syntax error is a ConfigError naming it.
  static ConfigNode load_file(const std::filesystem::path& path);
  // Parses YAML text; `origin` names it in errors (e.g. "--set" or a launch file).
  static ConfigNode load_string(const std::string& text, const std::string& origin);

  ConfigNode(YAML::Node node, std::string file, std::string key_path);

  bool has(const std::string& key) const;
  bool is_map() const { return node_.IsMap(); }
  bool is_null() const { return !node_ || node_.IsNull(); }

  template <class T>
  T required(const std::string& key) const;
  template <class T>
  T optional(const std::string& key, const T& fallback) const;
  // The value of this node itself (used for sequence elements).
  template <class T>
  T as() const;

  ConfigNode child(const std::string& key) const;  // a required mapping
  std::optional<ConfigNode> optional_child(const std::string& key) const;
  std::vector<ConfigNode> elements(const std::string& key) const;  // a required sequence
  std::vector<std::string> keys() const;

  // Rejects keys not listed: a misspelt setting is an error, not silently ignored.
  void allow_only(const std::vector<std::string>& known) const;

  // Throws a ConfigError about `key` (a key of this node, or "" for the node itself).
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

  // Resolves a path given in this file relative to the file's own folder.
  std::filesystem::path resolve_path(const std::string& value) const;

  const std::string& file() const { return file_; }
  std::string key_path(const std::string& key) const;
  const YAML::Node& yaml() const { return node_; }

 private:
  YAML::Node at(const std::string& key) const;
  YAML::Node node_;
  std::string file_;
  std::string key_path_;
};

// What a YAML value looks like, for error messages: `"abc" (a string)`.
std::string describe_value(const YAML::Node& node);

// What a setting of type T is called in an error message ("an integer", ...).
template <class T>
const char* type_name();
template <> inline const char* type_name<bool>() { return "a boolean (true/false)"; }
template <> inline const char* type_name<int>() { return "an integer"; }
template <> inline const char* type_name<long>() { return "an integer"; }
template <> inline const char* type_name<long long>() { return "an integer"; }
template <> inline const char* type_name<unsigned>() { return "a non-negative integer"; }
template <> inline const char* type_name<unsigned long>() { return "a non-negative integer"; }
template <> inline const char* type_name<unsigned long long>() { return "a non-negative integer"; }
template <> inline const char* type_name<float>() { return "a number"; }
template <> inline const char* type_name<double>() { return "a number"; }
template <> inline const char* type_name<std::string>() { return "a string"; }
template <> inline const char* type_name<std::vector<double>>() { return "a list of numbers"; }
template <> inline const char* type_name<std::vector<int>>() { return "a list of integers"; }
template <> inline const char* type_name<std::vector<std::string>>() { return "a list of strings"; }

template <class T>
T ConfigNode::as() const {
  try {
    return node_.as<T>();
  } catch (const YAML::Exception&) {
    fail("", std::string("expected ") + type_name<T>() + ", found " + describe_value(node_));
  }
}

template <class T>
T ConfigNode::required(const std::string& key) const {
  if (!has(key)) fail(key, std::string("missing required key (expected ") + type_name<T>() + ")");
  return ConfigNode(at(key), file_, key_path(key)).as<T>();
}

template <class T>
T ConfigNode::optional(const std::string& key, const T& fallback) const {
  if (!has(key)) return fallback;
  return ConfigNode(at(key), file_, key_path(key)).as<T>();
}

}  // namespace usv::config
