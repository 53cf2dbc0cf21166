#pragma once
// D* Lite (Koenig & Likhachev, "D* Lite", AAAI 2002; the optimised version, their
// Figure 4): shortest routes on a belief map that changes as the radar sees more,
// repaired incrementally instead of searched again. It searches from the goal, so
// g(s) is the cost from s to the goal and the USV's moves only shift the heuristic
// (the km offset).
//
// Costs are in cells: 1 straight, sqrt(2) diagonal, with the corner rule of
// core::MotionRules. A cell may be crossed when the belief says water or unknown
// ("unknown is free": the optimistic assumption of the paper), and the goal is
// always crossable (it is water by the episode's definition). With
// RouteCosts::unseen_land set, charted land that no scan has shown yet may be crossed
// too, at that cost per cell: the chart's land is then a prior, not a wall.
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "usv/core/belief_map.hpp"
#include "usv/core/motion.hpp"
#include "usv/planning/planner.hpp"
#include "usv/planning/route_costs.hpp"

namespace usv::planning {

// How a route chooses among the moves its search finds equally short (DStarLite::next_cell(),
// route()): the search's costs are the same either way, only which of the equals is taken.
enum class TieBreak {
  kActionOrder,  // the lowest action index (the default, as before the choice existed)
  kGoalBearing,  // the one whose heading is nearest the bearing from its cell to the goal
};

// The moves, as bits (bit a: action a), whose cost in `costs` (DStarLite::successor_costs) is
// within `tolerance` cells of the cheapest among those `allowed`; 0 when none is finite.
// Equal within rounding counts as equal (the same length summed in another order). The
// search's goal-bearing tie-break, the policy planner's route_tie_tolerance and the trainer's
// ppo.route_ties all take their sets from here, so they agree.
std::uint8_t moves_within(const std::array<double, core::kActionCount>& costs,
                          const std::array<bool, core::kActionCount>& allowed, double tolerance);

class DStarLite {
 public:
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();

  // Starts a search on `belief` (which must outlive the search and be the map that
  // cells_changed() reports on). Call compute() next.
  // Throws std::invalid_argument for costs that RouteCosts::check() refuses.
  void reset(const core::BeliefMap& belief, const core::MotionRules& rules, core::Cell start,
             core::Cell goal, const RouteCosts& costs = {});
  // The USV is now at `start` (no search work until the map changes).
  void move_to(core::Cell start);
  // The belief of these cells changed: repairs the costs around them.
  void cells_changed(const std::vector<core::Cell>& cells);
  // Repairs g until the start's cost is exact (ComputeShortestPath).
  void compute();

  // Cost in cells from `c` to the goal on the current belief; kInfinity if none. Exact
  // for the start after compute(); an upper bound elsewhere.
  double cost_to_goal(core::Cell c) const;
  // Kept across reset(): how next_cell() and route() choose among equally short moves.
  void set_tie_break(TieBreak tie_break) { tie_break_ = tie_break; }
  TieBreak tie_break() const { return tie_break_; }
  // The neighbour of the start on a shortest route, or nullopt when there is none.
  std::optional<core::Cell> next_cell() const { return best_successor(start_); }
  // For each move from `c`: its edge cost plus g of the cell it leads to (kInfinity where
  // it cannot be made); the smallest is next_cell()'s from the start.
  std::array<double, core::kActionCount> successor_costs(core::Cell c) const;
  // The route from the start, up to max_cells cells after it (start included first).
  std::vector<core::Cell> route(int max_cells) const;
  core::Cell start() const { return start_; }
  core::Cell goal() const { return goal_; }
  long expanded() const { return expanded_; }  // cells popped and processed, all calls

  // Prices unseen charted land by slot instead of one RouteCosts::unseen_land: `slots`
  // (one per cell, outliving the search; 0 for a cell that is not charted land) picks a
  // cost from `slot_costs` (BeliefRoute's slots: a class of land, or a class of one
  // landmass). Call after reset(); when a slot's cost changes, set it with set_slot_cost()
  // and pass that slot's unseen cells to repriced().
  void price_land_by_slot(const std::vector<std::uint32_t>* slots,
                          const std::vector<double>& slot_costs);
  void set_slot_cost(std::size_t slot, double cost) {
    slot_costs_[slot] = static_cast<float>(cost);
  }
  // As cells_changed(), for cells whose belief stands but whose price changed (a class
  // cost): repairs only round those the search has reached.
  void repriced(const std::vector<core::Cell>& cells);

 private:
  struct Key {
    double k1 = 0.0;
    double k2 = 0.0;
    bool operator<(const Key& o) const { return k1 < o.k1 || (k1 == o.k1 && k2 < o.k2); }
    bool operator==(const Key& o) const { return k1 == o.k1 && k2 == o.k2; }
  };

  // weight_ holds each cell's cost factor (1 water or unknown, RouteCosts::unseen_land,
  // infinity for a wall) with a one-cell border of walls round the map, so the inner
  // loops test no bounds; cells_changed() keeps it in step with the belief. An edge
  // costs its length times the mean of its two cells' factors (exactly the length
  // between two factors of 1).
  float weight(core::Cell c) const {
    return weight_[static_cast<std::size_t>((c.y + 1) * (width_ + 2) + c.x + 1)];
  }
  bool passable(core::Cell c) const { return weight(c) != kInfinityF; }
  void refresh_weight(core::Cell c);
  static constexpr float kInfinityF = std::numeric_limits<float>::infinity();
  double edge_cost(core::Cell from, int action) const;
  double heuristic(core::Cell a, core::Cell b) const;
  Key key_of(int index) const;
  static bool past(const Key& top, const Key& start);  // compute() may stop (see there)
  void update_vertex(core::Cell c);  // recompute_rhs, then queue_if_inconsistent
  void recompute_rhs(core::Cell c);  // rhs = the best of c's edges plus g (not the goal's)
  void queue_if_inconsistent(core::Cell c);
  std::optional<core::Cell> best_successor(core::Cell c) const;
  int index_of(core::Cell c) const { return c.y * width_ + c.x; }
  core::Cell cell_of(int index) const { return {index % width_, index / width_}; }

  const core::BeliefMap* belief_ = nullptr;
  core::MotionRules rules_;
  int width_ = 0;
  int height_ = 0;
  core::Cell start_;
  core::Cell last_;  // the start when the costs last changed (for km)
  core::Cell goal_;
  double km_ = 0.0;
  std::vector<double> g_;
  std::vector<double> rhs_;
  RouteCosts costs_;
  const std::vector<std::uint32_t>* land_slots_ = nullptr;
  std::vector<float> slot_costs_;
  std::vector<float> weight_;
  // update_around(): the vertices to update, each once, and a mark per cell of being one.
  std::vector<core::Cell> repair_;
  std::vector<std::uint8_t> to_update_;
  void update_around(const std::vector<core::Cell>& cells);
  // The open list: a binary min-heap of cells by (queued key, cell index), each cell at
  // most once; queued_ holds each cell's key there (k1 < 0: not queued) and heap_place_ its
  // place. Queueing a queued cell moves it to its new key, where a heap of entries kept the
  // old one as a stale duplicate to pop later (keys go stale by the thousand as km grows):
  // the p99 of a kornati partial-mode step fell from ~102 to ~58 µs (README, "An indexed open
  // list").
  std::vector<int> heap_;
  std::vector<int> heap_place_;
  std::vector<Key> queued_;
  bool heap_before(int a, int b) const {
    const Key& ka = queued_[static_cast<std::size_t>(a)];
    const Key& kb = queued_[static_cast<std::size_t>(b)];
    return ka < kb || (ka == kb && a < b);
  }
  void sift_up(std::size_t place);
  void sift_down(std::size_t place);
  void push(int index, const Key& key);  // queues the cell at `key`, or moves it there
  void pop();                            // unqueues the top cell
  long expanded_ = 0;
  TieBreak tie_break_ = TieBreak::kActionOrder;
};

// A navigator's memory and route for one episode: the belief map, fed every radar scan,
// and its D* Lite route, repaired after each. When the belief leaves no route it
// distrusts the chart once (BeliefMap::forget_unseen) and searches again: an outdated
// chart can close a channel that is open. The replanning planner and the learners'
// guided observation both use this, so they see the same route.
class BeliefRoute {
 public:
  void begin(const core::Grid& believed, const core::MotionRules& rules, core::Cell start,
             core::Cell goal, const RouteCosts& costs = {});
  // Writes the scan into the belief, counts the visit and repairs the route. With
  // RouteCosts::defer_repricing, first learn()s what the scan before showed, if that is
  // still to do.
  void observe(const core::Observation& observation);
  // RouteCosts::defer_repricing: reprices the route for what the last scan showed of the
  // chart's land and repairs it; a no-op when nothing is left to learn. The same route comes
  // out whether it runs now or at the next observe(): calling it between decisions only
  // moves the work out of the next one.
  void learn();

  const core::BeliefMap& belief() const { return belief_; }
  const DStarLite& search() const { return search_; }
  bool has_route() const { return search_.cost_to_goal(search_.start()) != DStarLite::kInfinity; }
  std::optional<core::Cell> next_cell() const { return search_.next_cell(); }
  // How next_cell() and route() choose among equally short moves; kept across begin().
  void set_tie_break(TieBreak tie_break) { search_.set_tie_break(tie_break); }
  std::vector<core::Cell> route(int max_cells) const { return search_.route(max_cells); }
  // What the route pays now per cell of charted land at `c` that no scan has shown:
  // RouteCosts::unseen_land, or with unseen_land_prior_cells its class's learned cost (with
  // landmass_prior_cells, its class's on its landmass).
  double unseen_land_cost(core::Cell c) const;

 private:
  core::MotionRules rules_;
  core::BeliefMap belief_;
  DStarLite search_;
  core::Cell goal_;
  RouteCosts costs_;
  bool distrusted_ = false;
  // defer_repricing: observe() has counted a scan that learn() has not priced yet.
  bool repricing_due_ = false;
  std::vector<core::Cell> changed_;
  std::vector<core::Cell> first_seen_;

  // RouteCosts::unseen_land_prior_cells: each charted land cell's class (1 its edge, next to
  // charted water or unknown; 2 the ring inside; 3 deeper; 0 not charted land), and per
  // class the charted land cells the radar has shown and how many of them were water.
  // Prices are kept per slot: the class, or with RouteCosts::landmass_prior_cells the class
  // of one landmass (slot kClasses * landmass + class, landmass 0 for every cell without),
  // each with the same counts of its own cells and its price (slot 0: no land).
  static constexpr int kClasses = 3;
  void classify_charted_land(const core::Grid& believed);
  void learn_from_first_sight(const std::vector<core::Cell>& cells);
  void reprice_land_classes();
  double slot_cost(std::size_t slot) const;
  static std::size_t class_of_slot(std::size_t slot) { return (slot - 1) % kClasses + 1; }
  std::vector<std::uint8_t> land_class_;
  std::vector<std::uint32_t> land_slot_;
  std::array<int, kClasses + 1> land_seen_{};
  std::array<int, kClasses + 1> water_seen_{};
  std::array<double, kClasses + 1> class_cost_{};
  std::vector<std::vector<core::Cell>> slot_cells_;
  std::vector<int> slot_land_seen_;
  std::vector<int> slot_water_seen_;
  std::vector<double> slot_cost_;
  // Landmass slots whose counts changed since the last repricing, each once (and its mark).
  std::vector<std::uint32_t> slots_seen_;
  std::vector<std::uint8_t> slot_marked_;
  std::vector<core::Cell> repriced_;
};

// The replanning planner's parameters.
struct DStarLiteOptions {
  RouteCosts costs;
  TieBreak tie_break = TieBreak::kActionOrder;
};

// The replanning planner (`plugin: dstar_lite`): a BeliefRoute from the believed chart
// it is given; takes the route's next move, and where there is none (or it is onto
// land the radar has not shown, with a radar too short for the diagonals) the move
// towards the goal that the belief shows free.
class DStarLitePlanner : public Planner {
 public:
  // Throws std::invalid_argument for costs that RouteCosts::check() refuses.
  explicit DStarLitePlanner(const RouteCosts& costs = {},
                            TieBreak tie_break = TieBreak::kActionOrder)
      : costs_(costs) {
    costs_.check();
    memory_.set_tie_break(tie_break);
  }
  std::string type() const override { return "dstar_lite"; }
  void set_environment(std::shared_ptr<const core::Grid> chart,
                       const core::EpisodeConfig& episode) override;
  PlanStatus begin_episode(core::Cell start, core::Cell goal) override;
  core::Action next_action(const core::Observation& observation) override;
  void after_action() override {
    if (started_) memory_.learn();
  }
  const std::vector<core::Cell>& global_plan() const override { return route_; }

  const RouteCosts& costs() const { return costs_; }
  const core::BeliefMap& belief() const { return memory_.belief(); }
  const DStarLite& search() const { return memory_.search(); }
  const BeliefRoute& memory() const { return memory_; }
  const core::BeliefMap* belief_map() const override {
    return started_ ? &memory_.belief() : nullptr;
  }
  // The repaired route from where the USV is now (global_plan() is the first one).
  std::vector<core::Cell> current_route() const override;

 private:
  std::shared_ptr<const core::Grid> chart_;
  core::MotionRules rules_;
  RouteCosts costs_;
  BeliefRoute memory_;
  bool started_ = false;  // a search exists for this episode
  std::vector<core::Cell> route_;
};

}  // namespace usv::planning
