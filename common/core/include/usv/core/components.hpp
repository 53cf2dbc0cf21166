#pragma once
// Which water cells can reach which: connected components under the motion rules.
#include <cstdint>
#include <vector>

#include "usv/core/grid.hpp"
#include "usv/core/motion.hpp"

namespace usv::core {

class WaterComponents {
 public:
  WaterComponents(const Grid& grid, const MotionRules& rules);
  // Component id of a cell, or -1 for land and off-chart cells.
  int id(Cell c) const;
  bool connected(Cell a, Cell b) const { return id(a) >= 0 && id(a) == id(b); }
  int count() const { return static_cast<int>(members_.size()); }
  // Grid indices of a component's cells, ascending.
  const std::vector<int>& members(int id) const { return members_[static_cast<std::size_t>(id)]; }

 private:
  int width_;
  int height_;
  std::vector<int> label_;
  std::vector<std::vector<int>> members_;
};

// The 8-connected pieces of the cells of a `width`-wide row-major grid where `mask` is
// non-zero (land: an island, a rock, a stretch of coast): label[i] the piece's number, from
// 0 in the order a row-major scan meets them, -1 where mask is 0. Returns how many.
int label_8_connected(const std::vector<std::uint8_t>& mask, int width, std::vector<int>& label);

}  // namespace usv::core
