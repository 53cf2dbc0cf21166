#pragma once
// What a navigator knows of the chart during one episode: the believed chart it
// started with, corrected by every radar scan since. Planners that replan (D* Lite)
// and learners with memory read this, never the true chart.
//
// Cells hold occupancy values as a Grid does (kFree, kOccupied, kUnknown). A scan
// overwrites every in-bounds cell within the radar's radius with what the radar saw
// (the truth); cells beyond the radius keep their belief. Each cell also counts how
// often the USV has been in it.
#include <cstdint>
#include <vector>

#include "usv/core/grid.hpp"
#include "usv/core/radar.hpp"

namespace usv::core {

class BeliefMap {
 public:
  BeliefMap() = default;

  // Starts an episode from `believed`: its cells, no visits.
  void reset(const Grid& believed);

  // Writes a radar image centred on `centre` over the belief. Cells whose belief
  // changed are appended to `changed` when it is given; cells seen for the first time
  // that the belief already had right are appended to `first_seen` (it may be the same
  // vector): a search that costs unseen cells apart from seen ones needs both.
  void observe(const RadarImage& radar, Cell centre, std::vector<Cell>* changed = nullptr,
               std::vector<Cell>* first_seen = nullptr);

  // Counts a visit of the USV to `cell` (saturating).
  void visit(Cell cell);

  // Distrusts the chart: every cell no scan has shown becomes unknown. For when the
  // believed chart leaves no way to the goal (an outdated chart can close a channel
  // that is open).
  void forget_unseen();
  bool seen(Cell c) const { return seen_[index(c)] != 0; }

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  bool in_bounds(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_; }
  std::int8_t value(Cell c) const { return cells_[index(c)]; }
  std::uint16_t visits(Cell c) const { return visits_[index(c)]; }
  bool is_unknown(Cell c) const { return value(c) < 0; }
  // In bounds and either water or unknown: what an optimistic planner may cross.
  bool passable(Cell c) const {
    if (!in_bounds(c)) return false;
    const std::int8_t v = value(c);
    return v < kWaterBelow;  // kUnknown (-1) counts, as "assumed free"
  }
  // The belief as a chart in which unknown cells are free (for searches and tests).
  Grid optimistic_grid() const;

 private:
  std::size_t index(Cell c) const {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(c.x);
  }

  int width_ = 0;
  int height_ = 0;
  double resolution_ = 1.0;
  double origin_x_ = 0.0;
  double origin_y_ = 0.0;
  std::vector<std::int8_t> cells_;
  std::vector<std::uint16_t> visits_;
  std::vector<std::uint8_t> seen_;
};

}  // namespace usv::core
