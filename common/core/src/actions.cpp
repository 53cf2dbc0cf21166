#include "usv/core/actions.hpp"

#include <stdexcept>

namespace usv::core {

const char* action_name(Action a) {
  static const char* const kNames[kActionCount] = {"E", "NE", "N", "NW", "W", "SW", "S", "SE"};
  return kNames[static_cast<int>(a)];
}

std::optional<Action> action_between(Cell from, Cell to) {
  for (int i = 0; i < kActionCount; ++i) {
    if (from.x + kActionDeltas[i].dx == to.x && from.y + kActionDeltas[i].dy == to.y) {
      return static_cast<Action>(i);
    }
  }
  return std::nullopt;
}

Action action_from_int(int value) {
  if (value < 0 || value >= kActionCount) {
    throw std::out_of_range("action " + std::to_string(value) + " is not one of the 8 moves (0-7)");
  }
  return static_cast<Action>(value);
}

}  // namespace usv::core
