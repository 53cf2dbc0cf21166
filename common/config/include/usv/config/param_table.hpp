#pragma once
// Parameters declared once, as OMPL's Planner::declareParam and ParamSet do: each
// parameter names its key, the field it fills, its range and a line of doc; its default
// is the field's value in a default-constructed struct. Reading (unknown keys rejected,
// out-of-range values named with the range), the JSON a model file records and the
// listings of `usv train --list-keys` and `usv planners` all come from the one table.
//
//   config::ParamTable<PpoConfig> t;
//   t.add("n_envs", &PpoConfig::n_envs, "parallel envs", config::Range::positive());
//   t.add("gamma", &PpoConfig::gamma, "discount", config::Range::between(0, 1));
//   PpoConfig c = t.read(node);          // ConfigError: file, key, value and range
//   nlohmann::json j = t.to_json(c);     // {"gamma": 0.99, "n_envs": 10}
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "usv/config/config_node.hpp"

namespace usv::config {

// The values a number (or every number of a list) may take: lo..hi, either end absent
// or open, and optionally one value outside that switches a feature off.
class Range {
 public:
  static Range any() { return {}; }
  static Range positive();                         // > 0
  static Range non_negative();                     // >= 0
  static Range between(double lo, double hi);      // lo..hi, both ends included
  static Range above_up_to(double lo, double hi);  // (lo, hi]
  // Also allows `off` ("0 (off) or 2..16").
  Range or_off(double off) const;

  bool is_any() const { return !lo_ && !hi_; }
  bool contains(double v) const;  // NaN is in no range but any()
  // "positive", "non-negative", "0..100", "1 or 2" (integers), "in (0, 1]", ...
  std::string text(bool integer) const;

 private:
  std::optional<double> lo_, hi_;
  bool lo_open_ = false;
  std::optional<double> off_;
};

// A number as a person writes it: 300000, 0.0001, 2.5.
std::string format_number(double v);

// One parameter in a listing.
struct ParamInfo {
  std::string key;            // dotted path, "ppo.n_envs"
  std::string type;           // "integer", "number", "boolean", "string", "path", "section", ...
  std::string default_value;  // as JSON, or "(required)"
  std::string range;          // empty: any value of the type
  std::string doc;
};

// One parameter a line, columns aligned: key, type, default, range, doc.
std::string format_params(const std::vector<ParamInfo>& params, const std::string& indent = "");

namespace detail {
template <class T>
struct is_vector : std::false_type {};
template <class T>
struct is_vector<std::vector<T>> : std::true_type {};

template <class T>
constexpr bool is_number_v = std::is_arithmetic_v<T> && !std::is_same_v<T, bool>;

template <class T>
std::string short_type_name() {
  if constexpr (std::is_same_v<T, bool>)
    return "boolean";
  else if constexpr (std::is_integral_v<T>)
    return "integer";
  else if constexpr (std::is_floating_point_v<T>)
    return "number";
  else if constexpr (std::is_same_v<T, std::string>)
    return "string";
  else if constexpr (std::is_same_v<T, std::filesystem::path>)
    return "path";
  else if constexpr (is_vector<T>::value)
    return "list of " + short_type_name<typename T::value_type>() + "s";
  else
    static_assert(sizeof(T) == 0, "no parameter type name for T");
}

template <class T>
nlohmann::json value_json(const T& v) {
  if constexpr (std::is_same_v<T, std::filesystem::path>)
    return v.string();
  else
    return v;
}
}  // namespace detail

template <class S>
class ParamTable {
 public:
  using Condition = std::function<bool(const S&)>;

  // A number, boolean, string, list of numbers or path (relative to the file) at `name`.
  template <class T>
  ParamTable& add(const std::string& name, T S::*field, std::string doc,
                  Range range = Range::any()) {
    return add_at<T>(
        name, [field](S& s) -> T& { return s.*field; }, std::move(doc), range);
  }
  // The same for a field reached through `get` (a member of a member).
  template <class T>
  ParamTable& add_at(const std::string& name, std::function<T&(S&)> get, std::string doc,
                     Range range = Range::any());

  // One of a fixed set of names, stored as the value paired with it.
  template <class T>
  ParamTable& add_choice(const std::string& name, T S::*field,
                         std::vector<std::pair<std::string, T>> choices, std::string doc);

  // A nested mapping filling a member struct with its own table.
  template <class Sub>
  ParamTable& section(const std::string& name, Sub S::*field, ParamTable<Sub> table,
                      std::string doc);
  // A nested mapping whose keys fill fields of S itself (a YAML group that is no struct).
  ParamTable& group(const std::string& name, ParamTable<S> table, std::string doc);

  // A value read and written by the caller (a list another library reads, ...).
  ParamTable& custom(const std::string& name, std::string type, std::string default_text,
                     std::function<void(const ConfigNode& parent, const std::string& key, S&)> read,
                     std::function<nlohmann::json(const S&)> write, std::string doc);

  // Modifiers of the parameter declared last.
  ParamTable& required();
  ParamTable& written_if(Condition when);  // to_json leaves the key out otherwise
  // Set while `when` is false, the key is an error "is <why>"; also written_if(when).
  // Parameters are read in declaration order, so `when` may look at earlier ones.
  ParamTable& only_when(Condition when, std::string why);

  // A rule over several parameters, checked after all are read; report with node.fail.
  ParamTable& check(std::function<void(const ConfigNode& node, const S&)> rule);

  // Fills `into` from `node`: absent keys keep their value, unknown keys are a ConfigError
  // (naming the file and the key and listing the known ones), as is a value of the wrong
  // type or out of range. `also_allowed`: keys someone else reads (a planner's `plugin`).
  void read(const ConfigNode& node, S& into,
            const std::vector<std::string>& also_allowed = {}) const;
  S read(const ConfigNode& node, const std::vector<std::string>& also_allowed = {}) const {
    S s;
    read(node, s, also_allowed);
    return s;
  }
  nlohmann::json to_json(const S& s) const;
  // Every parameter, sections followed by their keys; defaults from `defaults`.
  std::vector<ParamInfo> list(const S& defaults = S{}, const std::string& prefix = "") const;
  std::vector<std::string> keys() const;

 private:
  struct Entry {
    std::string name;
    bool required = false;
    Condition write_if;
    Condition allowed_if;
    std::string why;
    std::function<void(const ConfigNode& parent, S&)> read;  // the key is present
    std::function<void(const S&, nlohmann::json&)> write;    // sets j[name]
    std::function<std::vector<ParamInfo>(const S& defaults, const std::string& prefix)> list;
  };
  ParamTable& push(Entry e) {
    entries_.push_back(std::move(e));
    return *this;
  }
  Entry& last() {
    if (entries_.empty()) throw std::logic_error("ParamTable: no parameter declared yet");
    return entries_.back();
  }
  std::vector<Entry> entries_;
  std::vector<std::function<void(const ConfigNode&, const S&)>> checks_;
};

// --- implementation ---

template <class S>
template <class T>
ParamTable<S>& ParamTable<S>::add_at(const std::string& name, std::function<T&(S&)> get,
                                     std::string doc, Range range) {
  Entry e;
  e.name = name;
  e.read = [name, get, range](const ConfigNode& node, S& s) {
    (void)range;  // only numbers and lists of them check it; clang warns for the other types
    if constexpr (std::is_same_v<T, std::filesystem::path>) {
      get(s) = node.resolve_path(node.required<std::string>(name));
    } else {
      const T v = node.required<T>(name);
      if constexpr (detail::is_number_v<T>) {
        if (!range.contains(static_cast<double>(v)))
          node.fail(name, "must be " + range.text(std::is_integral_v<T>) + ", got " +
                              format_number(static_cast<double>(v)));
      } else if constexpr (detail::is_vector<T>::value) {
        using V = typename T::value_type;
        if constexpr (detail::is_number_v<V>) {
          for (const V x : v) {
            if (!range.contains(static_cast<double>(x)))
              node.fail(name, "every value must be " + range.text(std::is_integral_v<V>) +
                                  ", got " + format_number(static_cast<double>(x)));
          }
        }
      }
      get(s) = v;
    }
  };
  e.write = [name, get](const S& s, nlohmann::json& j) {
    j[name] = detail::value_json(get(const_cast<S&>(s)));
  };
  e.list = [name, get, range, doc = std::move(doc)](const S& defaults, const std::string& prefix) {
    bool integer = std::is_integral_v<T>;
    if constexpr (detail::is_vector<T>::value) integer = std::is_integral_v<typename T::value_type>;
    return std::vector<ParamInfo>{{prefix + name, detail::short_type_name<T>(),
                                   detail::value_json(get(const_cast<S&>(defaults))).dump(),
                                   range.is_any() ? "" : range.text(integer), doc}};
  };
  return push(std::move(e));
}

template <class S>
template <class T>
ParamTable<S>& ParamTable<S>::add_choice(const std::string& name, T S::*field,
                                         std::vector<std::pair<std::string, T>> choices,
                                         std::string doc) {
  std::string known;
  for (const auto& c : choices) known += (known.empty() ? "" : ", ") + c.first;
  auto name_of = [choices](const T& v) {
    for (const auto& c : choices)
      if (c.second == v) return c.first;
    return std::string("?");
  };
  Entry e;
  e.name = name;
  e.read = [name, field, choices, known](const ConfigNode& node, S& s) {
    const auto v = node.required<std::string>(name);
    for (const auto& c : choices) {
      if (c.first == v) {
        s.*field = c.second;
        return;
      }
    }
    node.fail(name, "unknown " + name + " \"" + v + "\" (known: " + known + ")");
  };
  e.write = [name, field, name_of](const S& s, nlohmann::json& j) { j[name] = name_of(s.*field); };
  std::string range;
  for (const auto& c : choices) range += (range.empty() ? "" : " | ") + c.first;
  e.list = [name, field, name_of, range, doc = std::move(doc)](const S& d,
                                                               const std::string& prefix) {
    return std::vector<ParamInfo>{
        {prefix + name, "string", nlohmann::json(name_of(d.*field)).dump(), range, doc}};
  };
  return push(std::move(e));
}

template <class S>
template <class Sub>
ParamTable<S>& ParamTable<S>::section(const std::string& name, Sub S::*field, ParamTable<Sub> table,
                                      std::string doc) {
  Entry e;
  e.name = name;
  e.read = [name, field, table](const ConfigNode& node, S& s) {
    table.read(node.child(name), s.*field);
  };
  e.write = [name, field, table](const S& s, nlohmann::json& j) {
    j[name] = table.to_json(s.*field);
  };
  e.list = [name, field, table, doc = std::move(doc)](const S& d, const std::string& prefix) {
    std::vector<ParamInfo> out{{prefix + name, "section", "", "", doc}};
    for (auto& p : table.list(d.*field, prefix + name + ".")) out.push_back(std::move(p));
    return out;
  };
  return push(std::move(e));
}

template <class S>
ParamTable<S>& ParamTable<S>::group(const std::string& name, ParamTable<S> table, std::string doc) {
  Entry e;
  e.name = name;
  e.read = [name, table](const ConfigNode& node, S& s) { table.read(node.child(name), s); };
  e.write = [name, table](const S& s, nlohmann::json& j) { j[name] = table.to_json(s); };
  e.list = [name, table, doc = std::move(doc)](const S& d, const std::string& prefix) {
    std::vector<ParamInfo> out{{prefix + name, "section", "", "", doc}};
    for (auto& p : table.list(d, prefix + name + ".")) out.push_back(std::move(p));
    return out;
  };
  return push(std::move(e));
}

template <class S>
ParamTable<S>& ParamTable<S>::custom(
    const std::string& name, std::string type, std::string default_text,
    std::function<void(const ConfigNode&, const std::string&, S&)> read,
    std::function<nlohmann::json(const S&)> write, std::string doc) {
  Entry e;
  e.name = name;
  e.read = [name, read](const ConfigNode& node, S& s) { read(node, name, s); };
  e.write = [name, write](const S& s, nlohmann::json& j) { j[name] = write(s); };
  e.list = [name, type, default_text, doc = std::move(doc)](const S&, const std::string& prefix) {
    return std::vector<ParamInfo>{{prefix + name, type, default_text, "", doc}};
  };
  return push(std::move(e));
}

template <class S>
ParamTable<S>& ParamTable<S>::required() {
  Entry& e = last();
  e.required = true;
  auto list = e.list;
  e.list = [list](const S& d, const std::string& prefix) {
    auto rows = list(d, prefix);
    rows.front().default_value = "(required)";
    return rows;
  };
  return *this;
}

template <class S>
ParamTable<S>& ParamTable<S>::written_if(Condition when) {
  last().write_if = std::move(when);
  return *this;
}

template <class S>
ParamTable<S>& ParamTable<S>::only_when(Condition when, std::string why) {
  Entry& e = last();
  e.allowed_if = when;
  e.why = std::move(why);
  e.write_if = std::move(when);
  auto list = e.list;
  e.list = [list, why = e.why](const S& d, const std::string& prefix) {
    auto rows = list(d, prefix);
    rows.front().doc += " (" + why + ")";
    return rows;
  };
  return *this;
}

template <class S>
ParamTable<S>& ParamTable<S>::check(std::function<void(const ConfigNode&, const S&)> rule) {
  checks_.push_back(std::move(rule));
  return *this;
}

template <class S>
std::vector<std::string> ParamTable<S>::keys() const {
  std::vector<std::string> out;
  for (const auto& e : entries_) out.push_back(e.name);
  return out;
}

template <class S>
void ParamTable<S>::read(const ConfigNode& node, S& into,
                         const std::vector<std::string>& also_allowed) const {
  std::vector<std::string> known = keys();
  known.insert(known.end(), also_allowed.begin(), also_allowed.end());
  node.allow_only(known);
  for (const auto& e : entries_) {
    if (!node.has(e.name)) {
      // A required value's own reader says what was expected.
      if (e.required) e.read(node, into);
      continue;
    }
    if (e.allowed_if && !e.allowed_if(into)) node.fail(e.name, "is " + e.why);
    e.read(node, into);
  }
  for (const auto& rule : checks_) rule(node, into);
}

template <class S>
nlohmann::json ParamTable<S>::to_json(const S& s) const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& e : entries_) {
    if (e.write_if && !e.write_if(s)) continue;
    e.write(s, j);
  }
  return j;
}

template <class S>
std::vector<ParamInfo> ParamTable<S>::list(const S& defaults, const std::string& prefix) const {
  std::vector<ParamInfo> out;
  for (const auto& e : entries_) {
    for (auto& p : e.list(defaults, prefix)) out.push_back(std::move(p));
  }
  return out;
}

}  // namespace usv::config
