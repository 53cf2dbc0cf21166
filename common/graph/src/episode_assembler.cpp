#include "usv/graph/episode_assembler.hpp"

namespace usv::graph {

std::optional<eval::EpisodeRecord> EpisodeAssembler::add(const usv_msgs::msg::EpisodeEvent& ev) {
  auto [it, fresh] = open_.try_emplace(ev.episode());
  Partial& p = it->second;
  if (fresh) {
    p.record.index = static_cast<int>(ev.episode());
    p.record.start = {ev.start_x(), ev.start_y()};
    p.record.goal = {ev.goal_x(), ev.goal_y()};
    p.record.path.push_back(p.record.start);
    p.from_step_0 = ev.step() == 0;
  }
  if (ev.step() != p.next_step) ++gaps_;
  p.next_step = ev.step() + 1;
  const auto outcome = static_cast<core::Outcome>(ev.outcome());
  // Blocked moves (collision, out of bounds) leave the USV where it was.
  if (outcome != core::Outcome::kCollision && outcome != core::Outcome::kOutOfBounds) {
    p.record.path.push_back({ev.cell_x(), ev.cell_y()});
  }
  p.record.steps = static_cast<int>(ev.step()) + 1;
  p.record.episode_return = ev.episode_return();
  p.record.path_length_m = ev.path_length_m();
  p.record.plan_status = {static_cast<planning::PlanCode>(ev.plan_status()), ev.plan_message()};
  if (outcome == core::Outcome::kRunning) return std::nullopt;
  p.record.outcome = outcome;
  eval::EpisodeRecord done = std::move(p.record);
  const bool whole = p.from_step_0;
  open_.erase(it);
  if (!whole) {
    ++incomplete_;
    return std::nullopt;
  }
  return done;
}

}  // namespace usv::graph
