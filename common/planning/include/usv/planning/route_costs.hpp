#pragma once
// What a route on a belief map may cross, and at what cost per cell: the settings D* Lite
// (dstar_lite.hpp) plans with, shared by the `dstar_lite` planner's config and the guided
// learners' route (rl::ObservationSpec::route).
#include "usv/config/param_table.hpp"

namespace usv::planning {

// What the route may cross, and at what cost per cell (water and unknown: 1).
struct RouteCosts {
  // A cell the believed chart shows as land and no radar scan has shown yet. 0: a wall,
  // the chart is trusted (the default, and the paper's planner). c >= 1: crossable at c
  // per cell, so the route may try a channel that an outdated chart shows closed; as
  // soon as the radar shows the cell, its truth stands (land is a wall again). The
  // radar always sees the neighbours, so the USV itself never moves onto such a cell.
  double unseen_land = 0.0;
  // 0: unseen_land stays as set. N >= 1 (with unseen_land set): the cost is learned from
  // what the episode's scans show of the chart's land, for its edge, the ring inside and
  // its interior apart (BeliefRoute, dstar_lite.hpp): unseen_land is the prior, weighing as N
  // charted land cells seen, and the cost only falls below it, as far as 1, where the
  // chart proves wrong. An outdated chart's errors are mostly at its coastlines.
  double unseen_land_prior_cells = 0.0;
  // 0: each class's learned cost holds for all the chart's land. M >= 1 (with
  // unseen_land_prior_cells): each landmass (8-connected charted land: an island, a rock, a
  // stretch of mainland) learns its own cost per class from what the scans show of it, the
  // chart-wide class cost its prior weighing as M cells. Charts are wrong by whole landmasses
  // (an island that is not there) or along coasts, not cell by cell: an island the radar has
  // shown solid in a few places is dear to cross where it has not looked (dearer than
  // unseen_land, as far as kMaxLearnedCost or unseen_land if higher), one it has shown
  // missing is cheap, whatever the rest of the chart shows (README, "D* Lite's stop, and
  // learning each landmass's trust").
  double landmass_prior_cells = 0.0;
  static constexpr double kMaxLearnedCost = 1024.0;
  // A cell no scan has shown and the believed chart does not know (-1): 1 is the paper's
  // "unknown is free"; u > 1 makes the route prefer water the radar has shown.
  double unknown = 1.0;
  // With unseen_land_prior_cells: what a scan shows of the chart's land reprices the route
  // from the next scan on, and the repair that costs (much of the route, when a class's
  // price falls) runs once the move is decided (BeliefRoute::learn(), Planner::after_action())
  // instead of before it. The move waits for no repricing, at the price of acting one scan
  // late on the chart's trust (docs/generalisation.md, "Deciding before learning").
  bool defer_repricing = false;
  bool trusts_chart() const { return unseen_land == 0.0; }
  bool learns_unseen_land() const { return !trusts_chart() && unseen_land_prior_cells > 0.0; }
  bool learns_per_landmass() const { return learns_unseen_land() && landmass_prior_cells > 0.0; }
  // The values unseen_land may take, for every config that sets it: 0 (off) or 1..1e6
  // (below 1 the octile heuristic would overestimate and routes would not be shortest).
  static config::Range unseen_land_range() { return config::Range::between(1, 1e6).or_off(0); }
  static config::Range prior_cells_range() { return config::Range::between(1, 1e6).or_off(0); }
  static config::Range landmass_prior_cells_range() {
    return config::Range::between(1, 1e6).or_off(0);
  }
  static config::Range unknown_range() { return config::Range::between(1, 1e6); }
  // Throws std::invalid_argument for a value out of its range, or a count with no cost to learn.
  void check() const;
  bool operator==(const RouteCosts& o) const {
    return unseen_land == o.unseen_land && unseen_land_prior_cells == o.unseen_land_prior_cells &&
           landmass_prior_cells == o.landmass_prior_cells && unknown == o.unknown &&
           defer_repricing == o.defer_repricing;
  }
  bool operator!=(const RouteCosts& o) const { return !(*this == o); }
};

}  // namespace usv::planning
