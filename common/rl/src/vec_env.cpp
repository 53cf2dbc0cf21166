#include "usv/rl/vec_env.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "usv/core/motion.hpp"
#include "usv/core/rng.hpp"
#include "usv/planning/dstar_lite.hpp"
#include "usv/planning/grid_search.hpp"

namespace usv::rl {

VecEnv::VecEnv(std::shared_ptr<const core::Grid> grid, const core::EpisodeConfig& episode,
               const scenario::StartGoalConfig& start_goal, const ObservationSpec& spec, int n_envs,
               std::uint64_t seed)
    : VecEnv(TrainingCharts{{"chart", std::move(grid)}}, episode, start_goal, spec, n_envs, seed) {}

VecEnv::VecEnv(const TrainingCharts& charts, const core::EpisodeConfig& episode,
               const scenario::StartGoalConfig& start_goal, const ObservationSpec& spec, int n_envs,
               std::uint64_t seed)
    : spec_(spec), n_charts_(static_cast<int>(charts.size())) {
  if (n_envs <= 0)
    throw std::invalid_argument("n_envs must be positive, got " + std::to_string(n_envs));
  if (charts.empty()) throw std::invalid_argument("VecEnv needs at least one chart");
  if (start_goal.mode == scenario::StartGoalMode::kFixed && start_goal.pairs.empty()) {
    throw core::EpisodeSetupError("start_goal: mode fixed needs at least one pair");
  }
  for (const auto& chart : charts) {
    try {
      check_compatible(spec_, *chart.grid, episode);
    } catch (const ObservationSpecError& e) {
      if (charts.size() == 1) throw;
      throw ObservationSpecError("chart " + chart.name + ": " + e.what());
    }
  }
  const auto slots = static_cast<std::size_t>(n_envs) * charts.size();
  envs_.reserve(slots);
  sources_.reserve(slots);
  for (int i = 0; i < n_envs; ++i) {
    const std::uint64_t env_seed = core::mix_seed(seed, static_cast<std::uint64_t>(i));
    for (std::size_t c = 0; c < charts.size(); ++c) {
      const auto& chart = charts[c];
      envs_.emplace_back(chart.grid, episode);
      try {
        sources_.emplace_back(*chart.grid, episode, start_goal,
                              c == 0 ? env_seed : core::mix_seed(env_seed, c));
      } catch (const core::EpisodeSetupError& e) {
        if (charts.size() == 1) throw;
        throw core::EpisodeSetupError("chart " + chart.name + ": " + e.what());
      }
    }
  }
  for (const auto& chart : charts) {
    believed_.push_back(chart.believed ? chart.believed : chart.grid);
    const auto& b = *believed_.back();
    if (b.width() != chart.grid->width() || b.height() != chart.grid->height()) {
      throw std::invalid_argument("chart " + chart.name +
                                  ": the believed chart has another size than the truth");
    }
  }
  encoders_.reserve(static_cast<std::size_t>(n_envs));
  for (int i = 0; i < n_envs; ++i) encoders_.emplace_back(spec_);
  distance_fields_.resize(static_cast<std::size_t>(n_envs));
  source_index_.assign(slots, 0);
  episodes_started_.assign(static_cast<std::size_t>(n_envs), 0);
  chart_.assign(static_cast<std::size_t>(n_envs), 0);
  obs_.resize(spec_.input_dim(), n_envs);
  rewards_.assign(static_cast<std::size_t>(n_envs), 0.0f);
  dones_.assign(static_cast<std::size_t>(n_envs), 0.0f);
  for (int i = 0; i < n_envs; ++i) reset_env(i);
}

void VecEnv::reset_env(int i) {
  const auto k = static_cast<std::size_t>(i);
  const int chart = (i + episodes_started_[k]++) % n_charts_;
  chart_[k] = chart;
  const auto s = slot(i, chart);
  const core::StartGoal pair = sources_[s].episode(source_index_[s]++);
  envs_[s].reset(pair.start, pair.goal);
  encoders_[k].begin_episode(*believed_[static_cast<std::size_t>(chart)],
                             envs_[s].config().motion, pair.start, pair.goal);
  if (keeps_distance_fields()) compute_distance_field(i);
  encode(i);
}

void VecEnv::compute_distance_field(int i) {
  const auto& env = current(i);
  distance_fields_[static_cast<std::size_t>(i)] =
      planning::distance_field_cells(env.grid(), env.config().motion, env.goal());
}

void VecEnv::set_shaping(const RewardShaping& shaping) {
  const bool had_fields = keeps_distance_fields();
  shaping_ = shaping;
  if (keeps_distance_fields() && !had_fields)
    for (int i = 0; i < size(); ++i) compute_distance_field(i);
}

void VecEnv::enable_oracle() {
  if (oracle_) return;
  const bool had_fields = keeps_distance_fields();
  oracle_ = true;
  if (!had_fields)
    for (int i = 0; i < size(); ++i) compute_distance_field(i);
}

std::uint8_t VecEnv::oracle_moves(int i) const {
  if (!oracle_) throw std::logic_error("VecEnv::oracle_moves before enable_oracle");
  const auto& env = current(i);
  const auto& g = env.grid();
  const auto& field = distance_fields_[static_cast<std::size_t>(i)];
  const core::Cell at = env.position();
  std::array<double, core::kActionCount> cost;
  double best = std::numeric_limits<double>::infinity();
  for (int a = 0; a < core::kActionCount; ++a) {
    const auto action = core::action_from_int(a);
    auto& c = cost[static_cast<std::size_t>(a)];
    c = std::numeric_limits<double>::infinity();
    if (!core::can_move(g, at, action, env.config().motion)) continue;
    c = (core::is_diagonal(action) ? std::sqrt(2.0) : 1.0) +
        field[static_cast<std::size_t>(g.index(core::apply(at, action)))];
    best = std::min(best, c);
  }
  std::uint8_t moves = 0;
  // Equal routes differ by rounding only (sums of 1 and sqrt 2 in another order).
  for (int a = 0; a < core::kActionCount; ++a)
    if (cost[static_cast<std::size_t>(a)] <= best + 1e-9)
      moves |= static_cast<std::uint8_t>(1u << a);
  return moves;
}

std::uint8_t VecEnv::route_tie_moves(int i) const {
  const auto& env = current(i);
  const auto costs = encoders_[static_cast<std::size_t>(i)].route_move_costs(env.position());
  if (!costs) throw std::logic_error("VecEnv::route_tie_moves: the observation has no route");
  std::array<bool, core::kActionCount> allowed;
  if (env.config().edge_policy == core::EdgePolicy::kMask)
    allowed = core::in_bounds_moves(env.grid(), env.position());
  else
    allowed.fill(true);
  // As the planner's route_tie_tolerance: 0 (planning::moves_within); with no way to the goal
  // the planner's network chooses among all moves, so every bit.
  const std::uint8_t moves = planning::moves_within(*costs, allowed, 0.0);
  return moves == 0 ? 0xFF : moves;
}

int VecEnv::route_move(int i) const {
  const auto a = encoders_[static_cast<std::size_t>(i)].route_move(current(i).position());
  return a ? static_cast<int>(*a) : -1;
}

void VecEnv::encode(int i) {
  encoders_[static_cast<std::size_t>(i)].encode(current(i).observation(), obs_.col(i).data());
}

void VecEnv::step(const std::vector<int>& actions) {
  if (static_cast<int>(actions.size()) != size()) {
    throw std::invalid_argument("VecEnv::step: " + std::to_string(actions.size()) +
                                " actions for " + std::to_string(size()) + " envs");
  }
  for (int i = 0; i < size(); ++i) {
    auto& env = current(i);
    const core::Cell before = env.position();
    const core::StepResult r =
        env.step(core::action_from_int(actions[static_cast<std::size_t>(i)]));
    ++total_steps_;
    double reward = r.reward;
    if (shaping_.geodesic_per_cell != 0.0) {
      const auto& field = distance_fields_[static_cast<std::size_t>(i)];
      const auto& g = env.grid();
      // Both cells are water of the goal's component: the field is finite there.
      reward += shaping_.geodesic_per_cell * (field[static_cast<std::size_t>(g.index(before))] -
                                              field[static_cast<std::size_t>(g.index(r.cell))]);
    }
    if (shaping_.path_length_per_cell != 0.0) {
      // The metres sailed, in cells (1 or sqrt 2 per move, 0 when the USV did not move).
      reward -= shaping_.path_length_per_cell *
                std::hypot(static_cast<double>(r.cell.x - before.x),
                           static_cast<double>(r.cell.y - before.y));
    }
    rewards_[static_cast<std::size_t>(i)] = static_cast<float>(reward);
    dones_[static_cast<std::size_t>(i)] = r.done() ? 1.0f : 0.0f;
    if (r.done()) {
      finished_.push_back({i, total_steps_, env.episode_return(), env.steps(), r.outcome, chart_of(i)});
      reset_env(i);
    } else {
      encode(i);
    }
  }
}

}  // namespace usv::rl
