#include "usv/planning/registry.hpp"

#include <mutex>

#include "usv/planning/dstar_lite.hpp"
#include "usv/planning/greedy_planner.hpp"
#include "usv/planning/route_planners.hpp"

namespace usv::planning {

void PlannerRegistry::add(const std::string& type, std::string description,
                          std::function<std::unique_ptr<Planner>()> make) {
  struct NoParams {};
  add<NoParams>(type, std::move(description), config::ParamTable<NoParams>(),
                [make](const NoParams&) { return make(); });
}

std::vector<std::string> PlannerRegistry::types() const {
  std::vector<std::string> out;
  for (const auto& [type, entry] : entries_) out.push_back(type);
  return out;
}

const std::string& PlannerRegistry::description(const std::string& type) const {
  return entries_.at(type).description;
}

const std::vector<config::ParamInfo>& PlannerRegistry::params(const std::string& type) const {
  return entries_.at(type).params;
}

std::unique_ptr<Planner> PlannerRegistry::create(const std::string& type,
                                                 const config::ConfigNode& params) const {
  const auto it = entries_.find(type);
  if (it == entries_.end()) {
    std::string known;
    for (const auto& t : types()) known += (known.empty() ? "" : ", ") + t;
    throw UnknownPlannerError("unknown planner type \"" + type + "\" (known types: " + known + ")");
  }
  return it->second.factory(params);
}

void register_builtin_planners(PlannerRegistry& registry) {
  registry.add("astar", "A* on the known chart (octile heuristic), then follows the route",
               [] { return std::make_unique<RoutePlanner>("astar", 1.0); });
  registry.add("dijkstra", "Dijkstra on the known chart, then follows the route",
               [] { return std::make_unique<RoutePlanner>("dijkstra", 0.0); });
  config::ParamTable<DStarLiteOptions> dstar_params;
  dstar_params.add_at<double>(
      "unseen_land_cost", [](DStarLiteOptions& o) -> double& { return o.costs.unseen_land; },
      "cost per cell of crossing charted land no radar scan has shown yet (water "
      "costs 1): 0 trusts the chart's land as a wall; c lets the route try a channel an "
      "outdated chart shows closed (README, \"Generalisation\")",
      RouteCosts::unseen_land_range());
  dstar_params.add_at<double>(
      "unseen_land_prior_cells",
      [](DStarLiteOptions& o) -> double& { return o.costs.unseen_land_prior_cells; },
      "0: unseen_land_cost stays fixed; N: it is learned from what the episode's scans show "
      "of the chart's land (its edge, the ring inside and its interior apart), "
      "unseen_land_cost the prior weighing as N cells seen, and falls where the chart "
      "proves wrong (docs/generalisation.md, \"Learning the chart's trust\")",
      RouteCosts::prior_cells_range());
  dstar_params.add_at<double>(
      "unseen_land_landmass_prior_cells",
      [](DStarLiteOptions& o) -> double& { return o.costs.landmass_prior_cells; },
      "with unseen_land_prior_cells: 0, each class's learned cost holds chart-wide; M, each "
      "landmass (8-connected charted land) learns its own from what the scans show of it, the "
      "chart-wide cost its prior weighing as M cells, so an island shown solid in a few places "
      "is dear to cross elsewhere (docs/generalisation.md, \"D* Lite's stop, and learning each "
      "landmass's trust\")",
      RouteCosts::landmass_prior_cells_range());
  dstar_params.add_at<double>(
      "unknown_cost", [](DStarLiteOptions& o) -> double& { return o.costs.unknown; },
      "cost per cell of a cell neither the chart nor a scan has shown (water "
      "costs 1; 1 is the paper's \"unknown is free\"); above 1 the route prefers "
      "water the radar has shown",
      RouteCosts::unknown_range());
  dstar_params.add_at<bool>(
      "defer_repricing", [](DStarLiteOptions& o) -> bool& { return o.costs.defer_repricing; },
      "with unseen_land_prior_cells: what a scan shows of the chart's land "
      "reprices the route from the next scan on, the repair done after the move "
      "is decided: no decision waits for a repricing, each acts one scan late on "
      "the chart's trust (docs/generalisation.md, \"Deciding before learning\")");
  dstar_params.add_choice(
      "tie_break", &DStarLiteOptions::tie_break,
      {{"action_order", TieBreak::kActionOrder}, {"goal_bearing", TieBreak::kGoalBearing}},
      "among the moves the search finds equally short: the lowest action index (action_order, "
      "as the search's own route) or the one whose heading is nearest the bearing to the goal "
      "(goal_bearing: it keeps nearer the straight line, so each scan shows more of the way "
      "ahead; docs/generalisation.md, \"Choosing among the route's equals\")");
  registry.add<DStarLiteOptions>(
      "dstar_lite",
      "D* Lite on a belief map: the believed chart, corrected by every radar scan "
      "(unknown cells assumed free), repaired and followed each step",
      dstar_params, [](const DStarLiteOptions& o) {
        return std::make_unique<DStarLitePlanner>(o.costs, o.tie_break);
      });
  registry.add("greedy", "reactive: the radar-free move closest to the goal, avoiding revisits",
               [] { return std::make_unique<GreedyPlanner>(); });
}

namespace {
std::vector<std::function<void(PlannerRegistry&)>>& hooks() {
  static std::vector<std::function<void(PlannerRegistry&)>> h;
  return h;
}
}  // namespace

void add_planner_registration(std::function<void(PlannerRegistry&)> hook) {
  hooks().push_back(std::move(hook));
}

const PlannerRegistry& builtin_registry() {
  static const PlannerRegistry registry = [] {
    PlannerRegistry r;
    register_builtin_planners(r);
    for (const auto& hook : hooks()) hook(r);
    return r;
  }();
  return registry;
}

std::unique_ptr<Planner> make_planner(const std::optional<std::string>& config_file,
                                      const std::optional<std::string>& type_override) {
  config::ConfigNode params = config_file
                                  ? config::ConfigNode::load_file(*config_file)
                                  : config::ConfigNode(YAML::Node(YAML::NodeType::Map), "", "");
  if (config_file && !params.is_map())
    params.fail("", "a planner config must be a mapping with a plugin key");
  std::string type;
  if (type_override) type = *type_override;
  else if (config_file) type = params.required<std::string>("plugin");
  else throw UnknownPlannerError("no planner given: pass a planner type or a planner config file");
  try {
    return builtin_registry().create(type, params);
  } catch (const UnknownPlannerError& e) {
    if (config_file && !type_override) params.fail("plugin", e.what());
    throw;
  }
}

}  // namespace usv::planning
