#include "usv/core/components.hpp"

#include <algorithm>

namespace usv::core {

WaterComponents::WaterComponents(const Grid& grid, const MotionRules& rules)
    : width_(grid.width()), height_(grid.height()),
      label_(static_cast<std::size_t>(grid.width()) * grid.height(), -1) {
  // The moves of can_move() on a water mask, by index: the generated archipelagos label a
  // 2000 x 2000 chart up to 65 times, and the call per move (with its bounds checks) and
  // a sort per component took 95 % of `usv chart-generate`'s 21 s there.
  const int w = width_, h = height_;
  std::vector<std::uint8_t> water(label_.size());
  for (int i = 0; i < static_cast<int>(water.size()); ++i)
    water[static_cast<std::size_t>(i)] = grid.is_water(grid.cell_at(i));
  const auto wet = [&](int x, int y) { return water[static_cast<std::size_t>(y) * w + x] != 0; };
  std::vector<int> stack;
  int count = 0;
  for (int start = 0; start < static_cast<int>(label_.size()); ++start) {
    if (label_[static_cast<std::size_t>(start)] >= 0 || !water[static_cast<std::size_t>(start)])
      continue;
    const int id = count++;
    label_[static_cast<std::size_t>(start)] = id;
    stack.push_back(start);
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      const int x = i % w, y = i / w;
      for (const auto& d : kActionDeltas) {
        // Moves are symmetric under the corner rule, so reachability is an
        // equivalence and one flood fill per component suffices.
        const int nx = x + d.dx, ny = y + d.dy;
        if (nx < 0 || ny < 0 || nx >= w || ny >= h || !wet(nx, ny)) continue;
        if (d.dx != 0 && d.dy != 0 && !rules.allow_corner_cutting && (!wet(nx, y) || !wet(x, ny)))
          continue;
        const auto j = static_cast<std::size_t>(ny) * w + nx;
        if (label_[j] < 0) {
          label_[j] = id;
          stack.push_back(static_cast<int>(j));
        }
      }
    }
  }
  // Each component's cells in ascending order: one scan, no sort.
  std::vector<int> sizes(static_cast<std::size_t>(count), 0);
  for (const int l : label_) {
    if (l >= 0) ++sizes[static_cast<std::size_t>(l)];
  }
  members_.resize(static_cast<std::size_t>(count));
  for (int c = 0; c < count; ++c)
    members_[static_cast<std::size_t>(c)].reserve(
        static_cast<std::size_t>(sizes[static_cast<std::size_t>(c)]));
  for (int i = 0; i < static_cast<int>(label_.size()); ++i) {
    if (const int l = label_[static_cast<std::size_t>(i)]; l >= 0)
      members_[static_cast<std::size_t>(l)].push_back(i);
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
