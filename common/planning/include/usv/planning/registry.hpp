#pragma once
// Builds planners by type name, as Nav2's planner server resolves `plugin:` strings.
// A planner config is a YAML mapping whose `plugin` key names the type and whose
// other keys are that planner's parameters:
//
//   plugin: astar
//
//   plugin: policy
//   model: ../models/cnn_ppo.safetensors
//
// Adding a planner is a parameter table, a factory and one call in
// register_builtin_planners(); `usv planners` lists them all.
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "usv/config/config_node.hpp"
#include "usv/config/param_table.hpp"
#include "usv/planning/planner.hpp"

namespace usv::planning {

class UnknownPlannerError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

namespace detail {
template <class T>
struct not_deduced {
  using type = T;
};
}  // namespace detail

class PlannerRegistry {
 public:
  // A planner whose parameters `params` declares: create() reads and checks them (unknown
  // keys and out-of-range values are ConfigErrors naming the file) and hands them to `make`.
  template <class Params>
  void add(
      const std::string& type, std::string description, config::ParamTable<Params> params,
      std::function<std::unique_ptr<Planner>(const typename detail::not_deduced<Params>::type&)>
          make) {
    Entry e;
    e.description = std::move(description);
    e.params = params.list();
    e.factory = [params, make](const config::ConfigNode& node) -> std::unique_ptr<Planner> {
      const Params values = params.read(node, {"plugin"});
      // A factory refuses values that are each in range but wrong together: the error
      // names the config file like a bad key's.
      try {
        return make(values);
      } catch (const std::invalid_argument& e) {
        node.fail("", e.what());
      }
    };
    entries_[type] = std::move(e);
  }
  // A planner without parameters.
  void add(const std::string& type, std::string description,
           std::function<std::unique_ptr<Planner>()> make);

  // Throws UnknownPlannerError listing the known types; config::ConfigError for bad
  // parameters. `params` is the whole planner mapping, the `plugin` key included.
  std::unique_ptr<Planner> create(const std::string& type, const config::ConfigNode& params) const;
  std::vector<std::string> types() const;
  const std::string& description(const std::string& type) const;
  // What `usv planners` lists: every parameter with its default, range and doc.
  const std::vector<config::ParamInfo>& params(const std::string& type) const;

 private:
  struct Entry {
    std::string description;
    std::vector<config::ParamInfo> params;
    std::function<std::unique_ptr<Planner>(const config::ConfigNode& params)> factory;
  };
  std::map<std::string, Entry> entries_;
};

// The registry with every planner this build knows.
const PlannerRegistry& builtin_registry();
void register_builtin_planners(PlannerRegistry& registry);

// Hooks for libraries above this one (the learned `policy` planner lives in a
// library that depends on the networks); call before the first builtin_registry().
void add_planner_registration(std::function<void(PlannerRegistry&)> hook);

// Reads a planner config: `type_override`, if given, replaces the file's `plugin`.
// With no file, the planner gets no parameters.
std::unique_ptr<Planner> make_planner(const std::optional<std::string>& config_file,
                                      const std::optional<std::string>& type_override);

}  // namespace usv::planning
