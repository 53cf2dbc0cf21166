#include "usv/core/components.hpp"

#include <algorithm>

namespace usv::core {

WaterComponents::WaterComponents(const Grid& grid, const MotionRules& rules)
    : width_(grid.width()), height_(grid.height()),
      label_(static_cast<std::size_t>(grid.width()) * grid.height(), -1) {
  std::vector<int> stack;
  for (int start = 0; start < static_cast<int>(label_.size()); ++start) {
    if (label_[start] >= 0 || !grid.is_water(grid.cell_at(start))) continue;
    const int id = static_cast<int>(members_.size());
    members_.emplace_back();
    label_[start] = id;
    stack.push_back(start);
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      members_.back().push_back(i);
      const Cell c = grid.cell_at(i);
      for (int a = 0; a < kActionCount; ++a) {
        // Moves are symmetric under the corner rule, so reachability is an
        // equivalence and one flood fill per component suffices.
        if (!can_move(grid, c, static_cast<Action>(a), rules)) continue;
        const int j = grid.index(apply(c, static_cast<Action>(a)));
        if (label_[j] < 0) {
          label_[j] = id;
          stack.push_back(j);
        }
      }
    }
    std::sort(members_.back().begin(), members_.back().end());
  }
}

int WaterComponents::id(Cell c) const {
  if (c.x < 0 || c.y < 0 || c.x >= width_ || c.y >= height_) return -1;
  return label_[static_cast<std::size_t>(c.y) * width_ + c.x];
}

int label_8_connected(const std::vector<std::uint8_t>& mask, int width, std::vector<int>& label) {
  label.assign(mask.size(), -1);
  const int height = width > 0 ? static_cast<int>(mask.size()) / width : 0;
  int count = 0;
  std::vector<int> stack;
  for (int start = 0; start < static_cast<int>(mask.size()); ++start) {
    if (mask[static_cast<std::size_t>(start)] == 0 || label[static_cast<std::size_t>(start)] >= 0)
      continue;
    label[static_cast<std::size_t>(start)] = count;
    stack.assign(1, start);
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      const int x = i % width, y = i / width;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
          const auto j = static_cast<std::size_t>(ny * width + nx);
          if (mask[j] == 0 || label[j] >= 0) continue;
          label[j] = count;
          stack.push_back(static_cast<int>(j));
        }
    }
    ++count;
  }
  return count;
}

}  // namespace usv::core
