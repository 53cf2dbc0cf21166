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
// Adding a planner is one factory and one line in register_builtin_planners().
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "usv/config/config_node.hpp"
#include "usv/planning/planner.hpp"

namespace usv::planning {

class UnknownPlannerError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// A factory reads its own parameters from `params` (the whole planner mapping, the
// `plugin` key included) and rejects unknown ones.
using PlannerFactory = std::function<std::unique_ptr<Planner>(const config::ConfigNode& params)>;

class PlannerRegistry {
 public:
  void add(const std::string& type, std::string description, PlannerFactory factory);
  // Throws UnknownPlannerError listing the known types.
  std::unique_ptr<Planner> create(const std::string& type, const config::ConfigNode& params) const;
  std::vector<std::string> types() const;
  const std::string& description(const std::string& type) const;

 private:
  struct Entry {
    std::string description;
    PlannerFactory factory;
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
