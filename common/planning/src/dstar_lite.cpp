#include "usv/planning/dstar_lite.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "usv/core/components.hpp"

namespace usv::planning {

namespace {
constexpr double kSqrt2 = 1.4142135623730951;
}

void DStarLite::refresh_weight(core::Cell c) {
  float w = 1.0f;
  if (c != goal_ && !belief_->passable(c)) {
    if (costs_.trusts_chart() || belief_->seen(c)) {
      w = kInfinityF;
    } else if (land_slots_) {
      w = slot_costs_[(*land_slots_)[static_cast<std::size_t>(index_of(c))]];
    } else {
      w = static_cast<float>(costs_.unseen_land);
    }
  } else if (c != goal_ && belief_->is_unknown(c)) {
    w = static_cast<float>(costs_.unknown);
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
  costs.check();
  costs_ = costs;
  land_slots_ = nullptr;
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
  heap_.clear();
  heap_place_.assign(n, -1);
  queued_.assign(n, Key{-1.0, 0.0});
  to_update_.assign(n, 0);
  const int gi = index_of(goal);
  rhs_[static_cast<std::size_t>(gi)] = 0.0;
  push(gi, key_of(gi));
}

void DStarLite::price_land_by_slot(const std::vector<std::uint32_t>* slots,
                                   const std::vector<double>& slot_costs) {
  land_slots_ = slots;
  slot_costs_.assign(slot_costs.begin(), slot_costs.end());
  // reset() weighed every cell already; only charted land takes its slot's price.
  for (int i = 0; i < width_ * height_; ++i)
    if ((*slots)[static_cast<std::size_t>(i)] != 0) refresh_weight(cell_of(i));
}

void DStarLite::repriced(const std::vector<core::Cell>& cells) {
  if (cells.empty()) return;
  km_ += heuristic(last_, start_);
  last_ = start_;
  std::vector<core::Cell> touched;
  for (const core::Cell& c : cells) {
    refresh_weight(c);
    // A price is only a price: with no finite g at the cell or round it, no rhs can
    // change (every edge through it leads to or from infinity), so most charted land,
    // far from anything the search reached, needs no repair.
    bool reached = false;
    for (int dy = -1; dy <= 1 && !reached; ++dy)
      for (int dx = -1; dx <= 1 && !reached; ++dx) {
        const core::Cell u{c.x + dx, c.y + dy};
        reached = belief_->in_bounds(u) && g_[static_cast<std::size_t>(index_of(u))] != kInfinity;
      }
    if (reached) touched.push_back(c);
  }
  update_around(touched);
}

void DStarLite::update_around(const std::vector<core::Cell>& cells) {
  // A changed cell alters the edges it ends and the diagonals it is a corner of; the ends
  // of all of them are the cell and its 8 neighbours. Changed cells lie side by side (a
  // scan's disc, a class of charted land), so most vertices border several of them: each
  // is updated once, which gives the rhs that updating it again would, at less cost (a
  // learned price's repairs took 1.3x as long before; the marks are cleared on return).
  repair_.clear();
  for (const core::Cell& c : cells)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const core::Cell u{c.x + dx, c.y + dy};
        if (!belief_->in_bounds(u)) continue;
        auto& mark = to_update_[static_cast<std::size_t>(index_of(u))];
        if (mark) continue;
        mark = 1;
        repair_.push_back(u);
      }
  for (const core::Cell& u : repair_) {
    update_vertex(u);
    to_update_[static_cast<std::size_t>(index_of(u))] = 0;
  }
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

void DStarLite::sift_up(std::size_t place) {
  const int cell = heap_[place];
  while (place > 0) {
    const std::size_t parent = (place - 1) / 2;
    if (!heap_before(cell, heap_[parent])) break;
    heap_[place] = heap_[parent];
    heap_place_[static_cast<std::size_t>(heap_[place])] = static_cast<int>(place);
    place = parent;
  }
  heap_[place] = cell;
  heap_place_[static_cast<std::size_t>(cell)] = static_cast<int>(place);
}

void DStarLite::sift_down(std::size_t place) {
  const int cell = heap_[place];
  const std::size_t n = heap_.size();
  for (;;) {
    std::size_t child = 2 * place + 1;
    if (child >= n) break;
    if (child + 1 < n && heap_before(heap_[child + 1], heap_[child])) ++child;
    if (!heap_before(heap_[child], cell)) break;
    heap_[place] = heap_[child];
    heap_place_[static_cast<std::size_t>(heap_[place])] = static_cast<int>(place);
    place = child;
  }
  heap_[place] = cell;
  heap_place_[static_cast<std::size_t>(cell)] = static_cast<int>(place);
}

void DStarLite::pop() {
  const int top = heap_.front();
  queued_[static_cast<std::size_t>(top)] = Key{-1.0, 0.0};
  heap_place_[static_cast<std::size_t>(top)] = -1;
  const int last = heap_.back();
  heap_.pop_back();
  if (heap_.empty()) return;
  heap_[0] = last;
  sift_down(0);
}

void DStarLite::push(int index, const Key& key) {
  const auto i = static_cast<std::size_t>(index);
  const int place = heap_place_[i];
  if (place < 0) {
    queued_[i] = key;
    heap_.push_back(index);
    sift_up(heap_.size() - 1);
    return;
  }
  const bool earlier = key < queued_[i];
  queued_[i] = key;
  if (earlier)
    sift_up(static_cast<std::size_t>(place));
  else
    sift_down(static_cast<std::size_t>(place));
}

void DStarLite::cells_changed(const std::vector<core::Cell>& cells) {
  if (cells.empty()) return;
  km_ += heuristic(last_, start_);
  last_ = start_;
  for (const core::Cell& c : cells)
    if (belief_->in_bounds(c)) refresh_weight(c);
  update_around(cells);
}

// The paper stops once the top key is not below the start's. But a cell on a straight
// octile line from the start towards the goal has, exactly, the start's k1 (its g plus the
// heuristic is the start's g), and its k2 (its own g) then decides; in floating point the
// two k1 sums round apart by an ulp either way, so a raised cell on the route could be
// left unrepaired with the start's cost stale. So the loop runs on while any k1 is within
// rounding of the start's: expanding those costs a few cells and can never make a cost
// wrong (the brute-force tests caught the early stop once learned prices could rise).
bool DStarLite::past(const Key& top, const Key& start) {
  return top.k1 > start.k1 + 1e-9 * std::max(1.0, std::abs(start.k1));
}

void DStarLite::compute() {
  const int si = index_of(start_);
  const auto s = static_cast<std::size_t>(si);
  while (!heap_.empty()) {
    const int top = heap_.front();
    const auto u = static_cast<std::size_t>(top);
    if (g_[u] == rhs_[u]) {  // consistent since it was queued
      pop();
      continue;
    }
    // Keys go stale as km grows and the start moves: only a cell queued at its
    // current key is expanded, any other moves to that key.
    const Key now = key_of(top);
    if (!(queued_[u] == now)) {
      push(top, now);
      continue;
    }
    if (rhs_[s] == g_[s] && past(now, key_of(si))) break;
    pop();
    ++expanded_;
    const core::Cell c = cell_of(top);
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

std::uint8_t moves_within(const std::array<double, core::kActionCount>& costs,
                          const std::array<bool, core::kActionCount>& allowed, double tolerance) {
  double cheapest = DStarLite::kInfinity;
  for (int a = 0; a < core::kActionCount; ++a)
    if (allowed[static_cast<std::size_t>(a)])
      cheapest = std::min(cheapest, costs[static_cast<std::size_t>(a)]);
  if (cheapest == DStarLite::kInfinity) return 0;
  std::uint8_t moves = 0;
  for (int a = 0; a < core::kActionCount; ++a) {
    const auto u = static_cast<std::size_t>(a);
    if (allowed[u] && costs[u] <= cheapest + tolerance + 1e-9)
      moves |= static_cast<std::uint8_t>(1u << a);
  }
  return moves;
}

std::optional<core::Cell> DStarLite::best_successor(core::Cell c) const {
  if (!belief_ || c == goal_) return std::nullopt;
  const auto totals = successor_costs(c);
  const auto step = [&](int a) {
    const auto d = core::kActionDeltas[static_cast<std::size_t>(a)];
    return core::Cell{c.x + d.dx, c.y + d.dy};
  };
  double best = kInfinity;
  std::optional<core::Cell> out;
  for (int a = 0; a < core::kActionCount; ++a) {
    if (totals[static_cast<std::size_t>(a)] < best) {  // ties: the lower action index
      best = totals[static_cast<std::size_t>(a)];
      out = step(a);
    }
  }
  if (tie_break_ == TieBreak::kActionOrder || !out) return out;
  // Among the equally short moves, the one whose heading is nearest the bearing to the goal:
  // the largest cosine of the angle between move and goal bearing (the lower action index on
  // equal ones). A true cosine, in [-1, 1], so that among moves that all head away from the
  // goal (out of a pocket) the least-away one wins too.
  std::array<bool, core::kActionCount> any;
  any.fill(true);
  const std::uint8_t equals = moves_within(totals, any, 0.0);
  const double gx = goal_.x - c.x, gy = goal_.y - c.y;
  const double goal_distance = std::hypot(gx, gy);  // > 0: c is not the goal
  double best_cosine = -2.0;
  for (int a = 0; a < core::kActionCount; ++a) {
    if (((equals >> a) & 1u) == 0) continue;
    const auto d = core::kActionDeltas[static_cast<std::size_t>(a)];
    const double cosine =
        (d.dx * gx + d.dy * gy) / (std::hypot(double(d.dx), double(d.dy)) * goal_distance);
    if (cosine > best_cosine + 1e-12) {
      best_cosine = cosine;
      out = step(a);
    }
  }
  return out;
}

std::array<double, core::kActionCount> DStarLite::successor_costs(core::Cell c) const {
  std::array<double, core::kActionCount> out;
  out.fill(kInfinity);
  if (!belief_) return out;
  for (int a = 0; a < core::kActionCount; ++a) {
    const double cost = edge_cost(c, a);
    if (cost == kInfinity) continue;
    const auto d = core::kActionDeltas[static_cast<std::size_t>(a)];
    out[static_cast<std::size_t>(a)] =
        cost + g_[static_cast<std::size_t>(index_of({c.x + d.dx, c.y + d.dy}))];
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
  repricing_due_ = false;
  land_class_.clear();
  land_slot_.clear();
  belief_.reset(believed);
  search_.reset(belief_, rules_, start, goal, costs_);
  if (costs_.learns_unseen_land()) {
    classify_charted_land(believed);
    search_.price_land_by_slot(&land_slot_, slot_cost_);
  }
  search_.compute();
}

namespace {
// Chessboard distance of each charted land cell to the nearest charted water or unknown
// cell, capped at 3 (0 for a cell that is not land): a breadth-first search from them.
void chessboard_depth(const core::Grid& chart, std::vector<std::uint8_t>& depth) {
  const int w = chart.width(), h = chart.height();
  depth.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
  std::vector<int> frontier, next;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (chart.value({x, y}) >= core::kWaterBelow)
        depth[static_cast<std::size_t>(y * w + x)] = 255;  // land, depth not yet known
      else
        frontier.push_back(y * w + x);
    }
  for (std::uint8_t d = 1; d <= 3 && !frontier.empty(); ++d) {
    next.clear();
    for (int i : frontier) {
      const int x = i % w, y = i / w;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          auto& v = depth[static_cast<std::size_t>(ny * w + nx)];
          if (v == 255) {
            v = d;
            next.push_back(ny * w + nx);
          }
        }
    }
    frontier.swap(next);
  }
  for (auto& v : depth)
    if (v == 255) v = 3;
}
}  // namespace

void BeliefRoute::classify_charted_land(const core::Grid& believed) {
  chessboard_depth(believed, land_class_);
  std::vector<int> landmass;
  const int landmasses = costs_.learns_per_landmass()
                             ? core::label_8_connected(land_class_, believed.width(), landmass)
                             : 1;
  const auto slots = static_cast<std::size_t>(kClasses * landmasses + 1);
  land_slot_.assign(land_class_.size(), 0);
  slot_cells_.assign(slots, {});
  for (int y = 0; y < believed.height(); ++y)
    for (int x = 0; x < believed.width(); ++x) {
      const auto i = static_cast<std::size_t>(y * believed.width() + x);
      const auto k = land_class_[i];
      if (k == 0) continue;
      const auto slot =
          static_cast<std::uint32_t>(kClasses * (landmass.empty() ? 0 : landmass[i]) + k);
      land_slot_[i] = slot;
      slot_cells_[slot].push_back({x, y});
    }
  land_seen_.fill(0);
  water_seen_.fill(0);
  class_cost_.fill(costs_.unseen_land);
  slot_land_seen_.assign(slots, 0);
  slot_water_seen_.assign(slots, 0);
  slot_cost_.assign(slots, costs_.unseen_land);
  slot_marked_.assign(slots, 0);
  slots_seen_.clear();
}

double BeliefRoute::unseen_land_cost(core::Cell c) const {
  if (land_class_.empty()) return costs_.unseen_land;
  return slot_cost_[land_slot_[static_cast<std::size_t>(c.y * belief_.width() + c.x)]];
}

void BeliefRoute::learn_from_first_sight(const std::vector<core::Cell>& cells) {
  for (const core::Cell& c : cells) {
    const auto i = static_cast<std::size_t>(c.y * belief_.width() + c.x);
    const auto k = land_class_[i];
    if (k == 0) continue;
    const bool water = belief_.passable(c);
    ++land_seen_[k];
    if (water) ++water_seen_[k];
    if (!costs_.learns_per_landmass()) continue;
    const auto slot = land_slot_[i];
    ++slot_land_seen_[slot];
    if (water) ++slot_water_seen_[slot];
    if (!slot_marked_[slot]) {
      slot_marked_[slot] = 1;
      slots_seen_.push_back(slot);
    }
  }
}

namespace {
// Powers of two only, so that the route is repaired only when an estimate has moved by
// about a factor of two.
double rounded_cost(double estimate, double most) {
  return std::clamp(std::exp2(std::round(std::log2(estimate))), 1.0, most);
}
}  // namespace

// A landmass's price for its slot's class: its cells' own odds against
// water under a Beta prior whose mean is the class's chart-wide odds (1 / class_cost) and
// that weighs as RouteCosts::landmass_prior_cells cells. Unlike the class's, it may rise
// above unseen_land: a landmass seen solid is dearer than the chart's word alone.
double BeliefRoute::slot_cost(std::size_t slot) const {
  const double class_cost = class_cost_[class_of_slot(slot)];
  if (!costs_.learns_per_landmass() || slot_land_seen_[slot] == 0) return class_cost;
  const double prior = costs_.landmass_prior_cells;
  const double estimate =
      (slot_land_seen_[slot] + prior) / (slot_water_seen_[slot] + prior / class_cost);
  // Never below the class's own cap: with a prior above kMaxLearnedCost, a landmass seen
  // solid must not come out cheaper than one nothing is known of.
  return rounded_cost(estimate, std::max(RouteCosts::kMaxLearnedCost, costs_.unseen_land));
}

// Per class, the cost that makes crossing a cell as dear as the odds against its being
// water: 1 / P(water), P the posterior mean under a Beta prior of mean 1 / c0 (c0 the
// configured unseen_land) that weighs as N cells (unseen_land_prior_cells):
// (seen + N) / (water + N / c0). Rounded to a power of two and kept within [1, c0]: a chart
// that proves right keeps the prior (raising it made no route shorter on the training
// charts, and every repair costs a search). With landmass_prior_cells each landmass's slot
// is priced from its own cells too (slot_cost()): all of a class's slots when the class's
// price moved, else those the last scan showed.
void BeliefRoute::reprice_land_classes() {
  const bool per_landmass = costs_.learns_per_landmass();
  const auto slots = slot_cost_.size();
  for (int k = 1; k <= kClasses; ++k) {
    const double prior = costs_.unseen_land_prior_cells;
    const double estimate = (land_seen_[k] + prior) / (water_seen_[k] + prior / costs_.unseen_land);
    const double cost = rounded_cost(estimate, costs_.unseen_land);
    const bool class_moved = cost != class_cost_[k];
    if (!class_moved && !per_landmass) continue;
    class_cost_[k] = cost;
    repriced_.clear();
    const auto reprice = [&](std::size_t slot) {
      const double now = slot_cost(slot);
      if (now == slot_cost_[slot]) return;
      slot_cost_[slot] = now;
      search_.set_slot_cost(slot, now);
      for (const core::Cell& c : slot_cells_[slot])
        if (!belief_.seen(c)) repriced_.push_back(c);
    };
    if (class_moved) {
      for (auto slot = static_cast<std::size_t>(k); slot < slots; slot += kClasses) reprice(slot);
    } else {
      for (const std::uint32_t slot : slots_seen_)
        if (class_of_slot(slot) == static_cast<std::size_t>(k)) reprice(slot);
    }
    search_.repriced(repriced_);
  }
  for (const std::uint32_t slot : slots_seen_) slot_marked_[slot] = 0;
  slots_seen_.clear();
}

void BeliefRoute::learn() {
  if (!repricing_due_) return;
  repricing_due_ = false;
  if (land_class_.empty()) return;  // distrusted since: no unseen charted land to price
  reprice_land_classes();
  search_.compute();
}

void BeliefRoute::observe(const core::Observation& observation) {
  learn();
  changed_.clear();
  first_seen_.clear();
  belief_.observe(observation.radar, observation.position, &changed_,
                  costs_.trusts_chart() ? nullptr : &first_seen_);
  if (!land_class_.empty()) {
    learn_from_first_sight(changed_);
    learn_from_first_sight(first_seen_);
  }
  // Charted land the radar now shows for the first time turns from a prior into a wall.
  for (const core::Cell& c : first_seen_)
    if (!belief_.passable(c)) changed_.push_back(c);
  belief_.visit(observation.position);
  search_.move_to(observation.position);
  search_.cells_changed(changed_);
  if (!land_class_.empty()) {
    if (costs_.defer_repricing)
      repricing_due_ = true;
    else
      reprice_land_classes();
  }
  search_.compute();
  if (!has_route() && !distrusted_) {
    distrusted_ = true;
    belief_.forget_unseen();
    land_class_.clear();  // no unseen charted land is left to price
    land_slot_.clear();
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
