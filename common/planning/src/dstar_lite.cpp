#include "usv/planning/dstar_lite.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace usv::planning {

namespace {
constexpr double kSqrt2 = 1.4142135623730951;
}

void DStarLite::refresh_weight(core::Cell c) {
  float w = 1.0f;
  if (c != goal_ && !belief_->passable(c)) {
    w = costs_.trusts_chart() || belief_->seen(c) ? kInfinityF
                                                  : static_cast<float>(costs_.unseen_land);
  }
  weight_[static_cast<std::size_t>((c.y + 1) * (width_ + 2) + c.x + 1)] = w;
}

double DStarLite::edge_cost(core::Cell from, int action) const {
  const auto d = core::kActionDeltas[static_cast<std::size_t>(action)];
  const core::Cell to{from.x + d.dx, from.y + d.dy};
  const float w_from = weight(from), w_to = weight(to);
  if (w_from == kInfinityF || w_to == kInfinityF) return kInfinity;
  const double w = 0.5 * (static_cast<double>(w_from) + static_cast<double>(w_to));
  const bool diagonal = action % 2 == 1;
  if (!diagonal) return w;
  if (!rules_.allow_corner_cutting &&
      (!passable({from.x + d.dx, from.y}) || !passable({from.x, from.y + d.dy}))) {
    return kInfinity;
  }
  return kSqrt2 * w;
}

// Octile distance in cells: admissible (and consistent) with or without the corner rule.
double DStarLite::heuristic(core::Cell a, core::Cell b) const {
  const int dx = std::abs(a.x - b.x);
  const int dy = std::abs(a.y - b.y);
  return std::max(dx, dy) + (kSqrt2 - 1.0) * std::min(dx, dy);
}

DStarLite::Key DStarLite::key_of(int index) const {
  const auto i = static_cast<std::size_t>(index);
  const double m = std::min(g_[i], rhs_[i]);
  return {m + heuristic(start_, cell_of(index)) + km_, m};
}

void DStarLite::reset(const core::BeliefMap& belief, const core::MotionRules& rules,
                      core::Cell start, core::Cell goal, const RouteCosts& costs) {
  if (!belief.in_bounds(start) || !belief.in_bounds(goal)) {
    throw std::invalid_argument("DStarLite: start or goal off the belief map");
  }
  if (!RouteCosts::unseen_land_range().contains(costs.unseen_land)) {
    throw std::invalid_argument("DStarLite: the cost of unseen land must be " +
                                RouteCosts::unseen_land_range().text(false) + ", not " +
                                std::to_string(costs.unseen_land));
  }
  costs_ = costs;
  belief_ = &belief;
  rules_ = rules;
  width_ = belief.width();
  height_ = belief.height();
  start_ = last_ = start;
  goal_ = goal;
  km_ = 0.0;
  const auto n = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  g_.assign(n, kInfinity);
  rhs_.assign(n, kInfinity);
  weight_.assign(static_cast<std::size_t>(width_ + 2) * static_cast<std::size_t>(height_ + 2),
                 kInfinityF);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) refresh_weight({x, y});
  open_ = {};
  queued_.assign(n, Key{-1.0, 0.0});
  const int gi = index_of(goal);
  rhs_[static_cast<std::size_t>(gi)] = 0.0;
  push(gi, key_of(gi));
}

void DStarLite::move_to(core::Cell start) {
  if (!belief_->in_bounds(start)) throw std::invalid_argument("DStarLite: start off the map");
  start_ = start;
}

void DStarLite::recompute_rhs(core::Cell c) {
  if (c == goal_) return;
  double best = kInfinity;
  // A cell that cannot be crossed has no edges (edge_cost would say so 8 times).
  for (int a = 0; a < core::kActionCount && passable(c); ++a) {
    const double cost = edge_cost(c, a);
    if (cost == kInfinity) continue;
    const auto d = core::kActionDeltas[static_cast<std::size_t>(a)];
    best = std::min(best, cost + g_[static_cast<std::size_t>(index_of({c.x + d.dx, c.y + d.dy}))]);
  }
  rhs_[static_cast<std::size_t>(index_of(c))] = best;
}

void DStarLite::queue_if_inconsistent(core::Cell c) {
  const int i = index_of(c);
  const auto k = static_cast<std::size_t>(i);
  if (g_[k] != rhs_[k]) {
    const Key key = key_of(i);
    if (!(queued_[k] == key)) push(i, key);
  }
}

void DStarLite::update_vertex(core::Cell c) {
  recompute_rhs(c);
  queue_if_inconsistent(c);
}

void DStarLite::pop() {
  const Entry& top = open_.top();
  Key& queued = queued_[static_cast<std::size_t>(top.index)];
  if (queued == top.key) queued = Key{-1.0, 0.0};
  open_.pop();
}

void DStarLite::push(int index, const Key& key) {
  queued_[static_cast<std::size_t>(index)] = key;
  open_.push({key, index});
}

void DStarLite::cells_changed(const std::vector<core::Cell>& cells) {
  if (cells.empty()) return;
  km_ += heuristic(last_, start_);
  last_ = start_;
  for (const core::Cell& c : cells)
    if (belief_->in_bounds(c)) refresh_weight(c);
  // A changed cell alters the edges it ends and the diagonals it is a corner of; the
  // ends of all of them are the cell and its 8 neighbours.
  for (const core::Cell& c : cells) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const core::Cell u{c.x + dx, c.y + dy};
        if (belief_->in_bounds(u)) update_vertex(u);
      }
    }
  }
}

void DStarLite::compute() {
  const int si = index_of(start_);
  const auto s = static_cast<std::size_t>(si);
  while (!open_.empty()) {
    const Entry top = open_.top();
    const auto u = static_cast<std::size_t>(top.index);
    if (g_[u] == rhs_[u]) {  // consistent: a stale entry
      pop();
      continue;
    }
    // Keys go stale as km grows and the start moves: only a cell queued at its
    // current key is expanded, any other entry is queued again at that key.
    const Key now = key_of(top.index);
    if (!(top.key == now)) {
      pop();
      if (!(queued_[u] == now)) push(top.index, now);
      continue;
    }
    if (!(top.key < key_of(si)) && rhs_[s] == g_[s]) break;
    pop();
    ++expanded_;
    const core::Cell c = cell_of(top.index);
    // Only g(c) changes here, so a neighbour's rhs (its best edge plus g) can change only
    // through its edge to c (the paper's Figure 4): when g(c) falls, that one edge decides;
    // when it rises, the neighbour's rhs is searched again only if it came through c.
    // Both give exactly the values a search of all eight edges would.
    const bool lowered = g_[u] > rhs_[u];
    const double g_old = g_[u];
    if (lowered) {
      g_[u] = rhs_[u];
    } else {
      g_[u] = kInfinity;
      queue_if_inconsistent(c);  // rhs(c) stands: its own successors did not change
    }
    for (int a = 0; a < core::kActionCount; ++a) {
      const auto d = core::kActionDeltas[static_cast<std::size_t>(a)];
      const core::Cell p{c.x + d.dx, c.y + d.dy};
      if (!belief_->in_bounds(p)) continue;
      if (p != goal_) {
        const auto pi = static_cast<std::size_t>(index_of(p));
        const double edge = edge_cost(p, (a + core::kActionCount / 2) % core::kActionCount);
        if (lowered) {
          rhs_[pi] = std::min(rhs_[pi], edge + g_[u]);
        } else if (rhs_[pi] == edge + g_old) {
          recompute_rhs(p);
        }
      }
      queue_if_inconsistent(p);
    }
  }
}

double DStarLite::cost_to_goal(core::Cell c) const {
  if (!belief_ || !belief_->in_bounds(c)) return kInfinity;
  return g_[static_cast<std::size_t>(index_of(c))];
}

std::optional<core::Cell> DStarLite::best_successor(core::Cell c) const {
  if (!belief_ || c == goal_) return std::nullopt;
  double best = kInfinity;
  std::optional<core::Cell> out;
  for (int a = 0; a < core::kActionCount; ++a) {
    const double cost = edge_cost(c, a);
    if (cost == kInfinity) continue;
    const auto d = core::kActionDeltas[static_cast<std::size_t>(a)];
    const core::Cell n{c.x + d.dx, c.y + d.dy};
    const double total = cost + g_[static_cast<std::size_t>(index_of(n))];
    if (total < best) {  // ties: the lower action index, so the choice is deterministic
      best = total;
      out = n;
    }
  }
  return out;
}

std::vector<core::Cell> DStarLite::route(int max_cells) const {
  std::vector<core::Cell> out{start_};
  if (cost_to_goal(start_) == kInfinity) return out;
  core::Cell c = start_;
  for (int i = 0; i < max_cells && c != goal_; ++i) {
    const auto n = best_successor(c);
    if (!n) break;
    c = *n;
    out.push_back(c);
  }
  return out;
}

// --- memory and route ----------------------------------------------------------------

void BeliefRoute::begin(const core::Grid& believed, const core::MotionRules& rules,
                        core::Cell start, core::Cell goal, const RouteCosts& costs) {
  rules_ = rules;
  goal_ = goal;
  costs_ = costs;
  distrusted_ = false;
  belief_.reset(believed);
  search_.reset(belief_, rules_, start, goal, costs_);
  search_.compute();
}

void BeliefRoute::observe(const core::Observation& observation) {
  changed_.clear();
  first_seen_.clear();
  belief_.observe(observation.radar, observation.position, &changed_,
                  costs_.trusts_chart() ? nullptr : &first_seen_);
  // Charted land the radar now shows for the first time turns from a prior into a wall.
  for (const core::Cell& c : first_seen_)
    if (!belief_.passable(c)) changed_.push_back(c);
  belief_.visit(observation.position);
  search_.move_to(observation.position);
  search_.cells_changed(changed_);
  search_.compute();
  if (!has_route() && !distrusted_) {
    distrusted_ = true;
    belief_.forget_unseen();
    search_.reset(belief_, rules_, observation.position, goal_, costs_);
    search_.compute();
  }
}

// --- the planner -------------------------------------------------------------------

void DStarLitePlanner::set_environment(std::shared_ptr<const core::Grid> chart,
                                       const core::EpisodeConfig& episode) {
  chart_ = std::move(chart);
  rules_ = episode.motion;
  started_ = false;
  route_.clear();
}

PlanStatus DStarLitePlanner::begin_episode(core::Cell start, core::Cell goal) {
  if (!chart_) throw std::logic_error("dstar_lite: begin_episode before set_environment");
  started_ = false;
  route_.clear();
  PlanStatus status = check_start_goal(*chart_, start, goal, /*need_water=*/false);
  if (!status.ok()) return status;
  memory_.begin(*chart_, rules_, start, goal, costs_);
  started_ = true;
  route_ = memory_.route(chart_->width() * chart_->height());
  // A believed chart without a route is no failure here: the radar may still find one.
  return PlanStatus::success();
}

std::vector<core::Cell> DStarLitePlanner::current_route() const {
  if (!started_ || !memory_.has_route()) return {};
  return memory_.route(chart_->width() * chart_->height());
}

core::Action DStarLitePlanner::next_action(const core::Observation& observation) {
  if (!started_) throw std::logic_error("dstar_lite: next_action before begin_episode");
  memory_.observe(observation);
  const core::BeliefMap& belief = memory_.belief();
  if (const auto next = memory_.next_cell();
      next && (belief.passable(*next) || *next == observation.goal)) {
    if (const auto a = core::action_between(observation.position, *next)) return *a;
  }
  // Nothing known leads to the goal: the free-looking move nearest to it; the episode
  // ends as the simulator decides.
  core::Action best = core::Action::kEast;
  double best_distance = DStarLite::kInfinity;
  for (int i = 0; i < core::kActionCount; ++i) {
    const auto a = static_cast<core::Action>(i);
    const auto d = core::delta(a);
    const core::Cell p = observation.position;
    const core::Cell n = core::apply(p, a);
    if (!observation.allowed[static_cast<std::size_t>(i)] || !belief.passable(n)) continue;
    if (core::is_diagonal(a) && !rules_.allow_corner_cutting &&
        (!belief.passable({p.x + d.dx, p.y}) || !belief.passable({p.x, p.y + d.dy}))) {
      continue;
    }
    const double dist = core::cell_distance(n, observation.goal);
    if (dist < best_distance) {
      best_distance = dist;
      best = a;
    }
  }
  return best;
}

}  // namespace usv::planning
