#pragma once
// The 8 moves, in one order shared by the simulator, planners, policies and model
// files (and usv_msgs/MoveCommand's constants): counter-clockwise from east.
#include <array>
#include <optional>
#include <string>

#include "usv/core/grid.hpp"

namespace usv::core {

enum class Action : int {
  kEast = 0,
  kNorthEast = 1,
  kNorth = 2,
  kNorthWest = 3,
  kWest = 4,
  kSouthWest = 5,
  kSouth = 6,
  kSouthEast = 7,
};

constexpr int kActionCount = 8;

struct Delta {
  int dx;
  int dy;
};

constexpr std::array<Delta, kActionCount> kActionDeltas = {{
    {1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}}};

inline Delta delta(Action a) { return kActionDeltas[static_cast<int>(a)]; }
inline bool is_diagonal(Action a) { return static_cast<int>(a) % 2 == 1; }
inline Cell apply(Cell c, Action a) { return {c.x + delta(a).dx, c.y + delta(a).dy}; }

// "E", "NE", ...: for logs and tables.
const char* action_name(Action a);
// The move from `from` to an 8-neighbour `to`; nullopt when they are not neighbours.
std::optional<Action> action_between(Cell from, Cell to);
// Checks an integer from a message or a policy; throws std::out_of_range otherwise.
Action action_from_int(int value);

}  // namespace usv::core
