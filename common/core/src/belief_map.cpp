#include "usv/core/belief_map.hpp"

#include <limits>

namespace usv::core {

void BeliefMap::reset(const Grid& believed) {
  width_ = believed.width();
  height_ = believed.height();
  resolution_ = believed.resolution();
  origin_x_ = believed.origin_x();
  origin_y_ = believed.origin_y();
  cells_ = believed.occupancy();
  visits_.assign(cells_.size(), 0);
  seen_.assign(cells_.size(), 0);
}

void BeliefMap::forget_unseen() {
  for (std::size_t i = 0; i < cells_.size(); ++i)
    if (!seen_[i]) cells_[i] = kUnknown;
}

void BeliefMap::observe(const RadarImage& radar, Cell centre, std::vector<Cell>* changed,
                        std::vector<Cell>* first_seen) {
  const int h = radar.half_size;
  for (int dy = -h; dy <= h; ++dy) {
    for (int dx = -h; dx <= h; ++dx) {
      const std::int8_t seen = radar.at(dx, dy);
      if (seen == kUnknown) continue;  // beyond the radius
      const Cell c{centre.x + dx, centre.y + dy};
      if (!in_bounds(c)) continue;  // the edge is not part of the chart
      std::uint8_t& was_seen = seen_[index(c)];
      const bool first = was_seen == 0;
      was_seen = 1;
      std::int8_t& belief = cells_[index(c)];
      if (belief == seen) {
        if (first && first_seen) first_seen->push_back(c);
        continue;
      }
      belief = seen;
      if (changed) changed->push_back(c);
    }
  }
}

void BeliefMap::visit(Cell cell) {
  if (!in_bounds(cell)) return;
  auto& v = visits_[index(cell)];
  if (v < std::numeric_limits<std::uint16_t>::max()) ++v;
}

Grid BeliefMap::optimistic_grid() const {
  std::vector<std::int8_t> cells = cells_;
  for (auto& v : cells)
    if (v < 0) v = kFree;
  return Grid(width_, height_, resolution_, std::move(cells), origin_x_, origin_y_);
}

}  // namespace usv::core
