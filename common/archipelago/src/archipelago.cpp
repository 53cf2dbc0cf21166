#include "usv/archipelago/archipelago.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "usv/core/components.hpp"
#include "usv/core/rng.hpp"

namespace usv::archipelago {

namespace {

constexpr long long kMaxCells = 4'000'000;
// Each channel, bay and rock gets a fixed number of random attempts, so a count is also a
// running time: 10,000 channels take ~5 s on the default chart and ~2 min on 2000 x 2000
// cells (rocks and bays far less). More than that many of one kind is a typo, not a chart.
constexpr int kMaxFeatures = 10'000;

// Each stage draws from its own stream, so asking for more rocks does not move the
// islands, and more channels do not move the rocks' candidates.
enum Stream : std::uint64_t { kNoise = 1, kBorder, kChannels, kBays, kRocks };

struct Problem {
  std::string field;
  std::string message;
};

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The one place the rules live: validate() and the YAML reader both report from it.
std::optional<Problem> find_problem(const ArchipelagoConfig& c) {
  if (c.width <= 0) return Problem{"width", "expected a positive number of cells, got " + std::to_string(c.width)};
  if (c.height <= 0) return Problem{"height", "expected a positive number of cells, got " + std::to_string(c.height)};
  const long long cells = static_cast<long long>(c.width) * c.height;
  if (cells > kMaxCells) {
    return Problem{"width", "width x height must be at most 4000000 cells, got " + std::to_string(c.width) +
                                " x " + std::to_string(c.height) + " = " + std::to_string(cells)};
  }
  // The cell sizes chart_io::load_chart reads back (kMinResolutionM, kMaxResolutionM).
  if (!(c.resolution_m >= 0.001 && c.resolution_m <= 1e6)) {
    return Problem{"resolution_m",
                   "expected metres per cell from 0.001 to 1e+06 (what a chart may declare), got " +
                       number(c.resolution_m)};
  }
  if (!(c.land_share >= 0.0 && c.land_share <= 0.8)) {
    return Problem{"land_share", "expected a share of land cells in [0, 0.8], got " + number(c.land_share)};
  }
  // An island larger than the chart is no island: the noise and the bays' sizes scale with it.
  const int longest_side = std::max(c.width, c.height);
  if (!(c.feature_cells >= 2.0 && c.feature_cells <= std::max(2, longest_side))) {
    return Problem{"feature_cells", "expected a typical island size of 2 to " +
                                        std::to_string(std::max(2, longest_side)) +
                                        " cells (the chart's longest side), got " +
                                        number(c.feature_cells)};
  }
  const auto count_problem = [](const char* field, int n) -> std::optional<Problem> {
    if (n >= 0 && n <= kMaxFeatures) return std::nullopt;
    return Problem{field, "expected a count of 0 to " + std::to_string(kMaxFeatures) + ", got " +
                              std::to_string(n)};
  };
  if (auto p = count_problem("channels", c.channels)) return p;
  if (auto p = count_problem("bays", c.bays)) return p;
  if (auto p = count_problem("rocks", c.rocks)) return p;
  return std::nullopt;
}

// Land (true) and water cells, plus cells later stages must leave alone.
class Chart {
 public:
  Chart(int width, int height)
      : width_(width), height_(height),
        land_(static_cast<std::size_t>(width) * height, 0),
        keep_(static_cast<std::size_t>(width) * height, 0) {}
  int width() const { return width_; }
  int height() const { return height_; }
  int size() const { return width_ * height_; }
  bool in(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  int index(int x, int y) const { return y * width_ + x; }
  bool land(int i) const { return land_[static_cast<std::size_t>(i)] != 0; }
  bool land(int x, int y) const { return land(index(x, y)); }
  void set_land(int i, bool v) { land_[static_cast<std::size_t>(i)] = v ? 1 : 0; }
  bool kept(int i) const { return keep_[static_cast<std::size_t>(i)] != 0; }
  void keep(int i) { keep_[static_cast<std::size_t>(i)] = 1; }
  // Water in every cell of the box [x0, x1] x [y0, y1], none of it kept, all on the chart.
  bool open_water(int x0, int y0, int x1, int y1) const {
    if (!in(x0, y0) || !in(x1, y1)) return false;
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        if (land(x, y) || kept(index(x, y))) return false;
      }
    }
    return true;
  }
  int land_count() const { return static_cast<int>(std::count(land_.begin(), land_.end(), 1)); }

  core::Grid to_grid(double resolution_m) const {
    std::vector<std::int8_t> occupancy(land_.size());
    for (std::size_t i = 0; i < land_.size(); ++i) occupancy[i] = land_[i] ? core::kOccupied : core::kFree;
    return core::Grid(width_, height_, resolution_m, std::move(occupancy));
  }

 private:
  int width_;
  int height_;
  std::vector<std::uint8_t> land_;
  std::vector<std::uint8_t> keep_;
};

// One octave of value noise: random values on a square lattice of the given spacing,
// shifted by a random offset, smoothstep-interpolated; values in [0, 1]. Points off the
// lattice's cover read its nearest edge.
class ValueNoise {
 public:
  ValueNoise(int width, int height, double spacing, double margin, core::Rng& rng)
      : spacing_(spacing),
        nx_(static_cast<int>((width + 2.0 * margin) / spacing) + 3),
        ny_(static_cast<int>((height + 2.0 * margin) / spacing) + 3),
        lattice_(static_cast<std::size_t>(nx_) * ny_) {
    for (auto& v : lattice_) v = rng.uniform01();
    ox_ = margin + rng.uniform01() * spacing;
    oy_ = margin + rng.uniform01() * spacing;
  }

  double at(double x, double y) const {
    const double fx = std::clamp((x + ox_) / spacing_, 0.0, nx_ - 1.001);
    const double fy = std::clamp((y + oy_) / spacing_, 0.0, ny_ - 1.001);
    const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
    const double tx = fx - ix, ty = fy - iy;
    const double sx = tx * tx * (3.0 - 2.0 * tx), sy = ty * ty * (3.0 - 2.0 * ty);
    const double* row0 = &lattice_[static_cast<std::size_t>(iy) * nx_ + ix];
    const double* row1 = row0 + nx_;
    const double a = row0[0] + (row0[1] - row0[0]) * sx;
    const double b = row1[0] + (row1[1] - row1[0]) * sx;
    return a + (b - a) * sy;
  }

 private:
  double spacing_;
  int nx_, ny_;
  double ox_ = 0.0, oy_ = 0.0;
  std::vector<double> lattice_;
};

// The height field whose top land_share becomes land: octaves of value noise from twice
// the island size down to a few cells (ragged coasts, islets near the threshold), a
// broad octave that gathers islands into groups with open sea between, and a domain warp
// (the sampling point pushed about by two more noises) that bends blobs into the long,
// crooked islands and inlets of a real archipelago.
std::vector<double> height_field(int width, int height, double feature, core::Rng& rng) {
  const double warp = 0.6 * feature;
  const ValueNoise warp_x(width, height, 2.0 * feature, warp, rng);
  const ValueNoise warp_y(width, height, 2.0 * feature, warp, rng);
  const ValueNoise groups(width, height, 4.0 * feature, warp, rng);
  std::vector<ValueNoise> octaves;
  std::vector<double> amplitudes;
  double amplitude = 1.0;
  for (double spacing = feature; octaves.size() < 5 && spacing >= 1.5; spacing *= 0.5) {
    octaves.emplace_back(width, height, spacing, warp, rng);
    amplitudes.push_back(amplitude);
    amplitude *= 0.55;
  }
  std::vector<double> field(static_cast<std::size_t>(width) * height, 0.0);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const double px = x + 0.5 + warp * (2.0 * warp_x.at(x + 0.5, y + 0.5) - 1.0);
      const double py = y + 0.5 + warp * (2.0 * warp_y.at(x + 0.5, y + 0.5) - 1.0);
      double v = 0.0, total = 0.0;
      for (std::size_t o = 0; o < octaves.size(); ++o) {
        v += amplitudes[o] * octaves[o].at(px, py);
        total += amplitudes[o];
      }
      field[static_cast<std::size_t>(y) * width + x] = 0.75 * v / total + 0.25 * groups.at(px, py);
    }
  }
  return field;
}

// A mainland: the noise raised towards one edge, so its coast is as ragged as the islands'.
void raise_border(std::vector<double>& field, int width, int height, core::Rng& rng) {
  const int side = static_cast<int>(rng.uniform_int(4));  // 0 west, 1 east, 2 south, 3 north
  const int extent = side < 2 ? width : height;
  const double depth = std::max(3.0, 0.18 * extent);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const int d = side == 0 ? x : side == 1 ? width - 1 - x : side == 2 ? y : height - 1 - y;
      if (d < depth) field[static_cast<std::size_t>(y) * width + x] += 1.0 - d / depth;
    }
  }
}

// Land where the field is highest, n_land cells of it (ties at the threshold: a few more).
void threshold(Chart& chart, const std::vector<double>& field, int n_land) {
  if (n_land <= 0) return;
  std::vector<double> sorted = field;
  const auto kth = sorted.begin() + (static_cast<long>(sorted.size()) - n_land);
  std::nth_element(sorted.begin(), kth, sorted.end());
  const double t = *kth;
  for (int i = 0; i < chart.size(); ++i) chart.set_land(i, field[static_cast<std::size_t>(i)] >= t);
}

// The cells of a 4-connected digital line from a towards b, a excluded: a boat that follows
// it never needs a diagonal move, so a one-cell-wide cut along it is navigable under the
// corner rule.
std::vector<std::pair<int, int>> line4(int x0, int y0, int x1, int y1) {
  std::vector<std::pair<int, int>> cells;
  const int dx = std::abs(x1 - x0), dy = std::abs(y1 - y0);
  const int sx = x1 > x0 ? 1 : -1, sy = y1 > y0 ? 1 : -1;
  int ix = 0, iy = 0, x = x0, y = y0;
  while (ix < dx || iy < dy) {
    if (iy >= dy || (ix < dx && (1 + 2 * ix) * dy < (1 + 2 * iy) * dx)) {
      x += sx;
      ++ix;
    } else {
      y += sy;
      ++iy;
    }
    cells.emplace_back(x, y);
  }
  return cells;
}

// A bounded search's scratch, kept between searches: only the cells a search reached are reset
// before the next (resetting the whole chart for every attempt made 10,000 channels on a chart of
// 2000 x 2000 cells take two minutes).
struct WaterSearch {
  std::vector<int> dist;     // -1: not reached
  std::vector<int> reached;  // the cells whose dist is set
};

// Length of the shortest 4-connected water path from a to b, or -1 when it is longer than
// limit steps.
int water_distance(const Chart& chart, int a, int b, int limit, WaterSearch& search) {
  std::vector<int>& dist = search.dist;
  if (dist.size() != static_cast<std::size_t>(chart.size()))
    dist.assign(static_cast<std::size_t>(chart.size()), -1);
  for (int i : search.reached) dist[static_cast<std::size_t>(i)] = -1;
  search.reached.clear();
  std::vector<int> frontier{a}, next;
  dist[static_cast<std::size_t>(a)] = 0;
  search.reached.push_back(a);
  for (int d = 1; d <= limit && !frontier.empty(); ++d) {
    next.clear();
    for (int i : frontier) {
      const int x = i % chart.width(), y = i / chart.width();
      const int nbr[4][2] = {{x + 1, y}, {x - 1, y}, {x, y + 1}, {x, y - 1}};
      for (const auto& n : nbr) {
        if (!chart.in(n[0], n[1])) continue;
        const int j = chart.index(n[0], n[1]);
        if (chart.land(j) || dist[static_cast<std::size_t>(j)] >= 0) continue;
        if (j == b) return d;
        dist[static_cast<std::size_t>(j)] = d;
        search.reached.push_back(j);
        next.push_back(j);
      }
    }
    std::swap(frontier, next);
  }
  return -1;
}

// Directions for channels: 16 compass points as small integer steps.
constexpr int kDirections[8][2] = {{1, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 1}, {-1, 2}, {-1, 1}, {-2, 1}};

// Narrow channels: a straight cut through land between two waters that are far apart by
// water (a shortcut a planner must find, too narrow to see from afar).
int carve_channels(Chart& chart, const ArchipelagoConfig& config, core::Rng& rng) {
  const int max_run = std::max(6, static_cast<int>(3.0 * config.feature_cells));
  const int reach = max_run + 2;
  WaterSearch search;
  int carved = 0;
  for (long long attempt = 0; attempt < 200LL * config.channels && carved < config.channels;
       ++attempt) {
    const int seed_cell = static_cast<int>(rng.uniform_int(static_cast<std::uint64_t>(chart.size())));
    const int dir = static_cast<int>(rng.uniform_int(8));
    const bool wide = rng.uniform_int(2) == 1;
    if (!chart.land(seed_cell) || chart.kept(seed_cell)) continue;
    const int cx = seed_cell % chart.width(), cy = seed_cell / chart.width();
    const int ax = kDirections[dir][0], ay = kDirections[dir][1];
    const int span = reach / std::max(std::abs(ax), std::abs(ay)) + 1;
    // Walk both ways from the seed to the first water cell.
    int ends[2] = {-1, -1};
    std::vector<int> cut{seed_cell};
    for (int side = 0; side < 2; ++side) {
      const int s = side == 0 ? 1 : -1;
      for (const auto& [x, y] : line4(cx, cy, cx + s * ax * span, cy + s * ay * span)) {
        if (!chart.in(x, y)) break;
        const int i = chart.index(x, y);
        if (!chart.land(i)) {
          ends[side] = i;
          break;
        }
        cut.push_back(i);
      }
    }
    const int run = static_cast<int>(cut.size());
    if (ends[0] < 0 || ends[1] < 0 || run < 3 || run > max_run) continue;
    const int detour = water_distance(chart, ends[0], ends[1], 4 * run + 8, search);
    if (detour >= 0) continue;  // the waters already meet nearby: the cut would be no channel
    // A second lane beside the first, across the main direction of the cut.
    const int px = std::abs(ax) >= std::abs(ay) ? 0 : 1, py = 1 - px;
    for (int i : cut) {
      chart.set_land(i, false);
      chart.keep(i);
      if (!wide) continue;
      const int x = i % chart.width() + px, y = i / chart.width() + py;
      if (chart.in(x, y)) {
        chart.set_land(chart.index(x, y), false);
        chart.keep(chart.index(x, y));
      }
    }
    ++carved;
  }
  return carved;
}

// Bays: a land horseshoe opening towards open water, a back wall and two arms round a
// dead-end inlet; where it meets a coast, the coast becomes part of it. A goal just behind
// the back wall draws a reactive planner into the bay.
int place_bays(Chart& chart, const ArchipelagoConfig& config, core::Rng& rng) {
  const double f = config.feature_cells;
  int placed = 0;
  for (long long attempt = 0; attempt < 300LL * config.bays && placed < config.bays; ++attempt) {
    const int inner = 3 + static_cast<int>(rng.uniform_int(static_cast<std::uint64_t>(std::max(1.0, f / 3.0))));
    const int depth_min = std::max(4, static_cast<int>(f / 2.0));
    const int depth = depth_min + static_cast<int>(rng.uniform_int(static_cast<std::uint64_t>(depth_min)));
    const int wall = 2 + static_cast<int>(rng.uniform_int(2));
    const int front = 3;  // open water the mouth must face
    const int turn = static_cast<int>(rng.uniform_int(4));
    const int x0 = static_cast<int>(rng.uniform_int(static_cast<std::uint64_t>(chart.width())));
    const int y0 = static_cast<int>(rng.uniform_int(static_cast<std::uint64_t>(chart.height())));
    // Local frame: u from the back wall towards the mouth, v across.
    const int closed = wall + depth, length = closed + front, across = inner + 2 * wall;
    auto to_xy = [&](int u, int v) -> std::pair<int, int> {
      switch (turn) {
        case 0: return {x0 + v, y0 + u};   // mouth north
        case 1: return {x0 + u, y0 + v};   // mouth east
        case 2: return {x0 + v, y0 - u};   // mouth south
        default: return {x0 - u, y0 + v};  // mouth west
      }
    };
    auto is_wall = [&](int u, int v) { return u < closed && (u < wall || v < wall || v >= inner + wall); };
    // The inlet and the water before its mouth (one cell wider all round) must be open;
    // the walls may lie on land but not on a channel or another bay.
    bool fits = true;
    for (int u = 0; u <= length && fits; ++u) {
      for (int v = -1; v <= across && fits; ++v) {
        const auto [x, y] = to_xy(u, v);
        if (!chart.in(x, y)) {
          fits = false;
        } else if (u >= closed || (u >= wall && v >= wall && v < inner + wall)) {
          const bool edge = v < 0 || v >= across;  // beside the walls: need not be water
          if (!edge || u >= closed) fits = !chart.land(x, y) && !chart.kept(chart.index(x, y));
        } else if (v >= 0 && v < across) {
          fits = !chart.kept(chart.index(x, y));
        }
      }
    }
    if (!fits) continue;
    for (int u = 0; u < length; ++u) {
      for (int v = 0; v < across; ++v) {
        const auto [x, y] = to_xy(u, v);
        const int i = chart.index(x, y);
        if (is_wall(u, v)) chart.set_land(i, true);
        chart.keep(i);
      }
    }
    ++placed;
  }
  return placed;
}

// Bodies joined one a round, at most; the rest are then filled.
constexpr int kMaxJoinRounds = 64;

// One navigable body of water: water bodies cut off from the largest one are joined to it
// by the shortest cut through land when they are large, and filled with land when small.
void connect_water(Chart& chart, const ArchipelagoConfig& config, ArchipelagoStats& stats) {
  // An island's area; capped at the largest chart, so that the conversion stays in range.
  const double island_area =
      std::min(config.feature_cells * config.feature_cells / 4.0, double(kMaxCells));
  const int join_min = std::max(12, static_cast<int>(island_area));
  const core::MotionRules rules{};
  for (int round = 0;; ++round) {
    const core::Grid grid = chart.to_grid(config.resolution_m);
    const core::WaterComponents components(grid, rules);
    if (components.count() <= 1) return;
    // Each round joins one body; past kMaxJoinRounds the bodies left are filled, so the chart
    // still has one body of water (a 2000 x 2000 chart stopped after 64 joins with 4,416 left).
    const bool last_round = round >= kMaxJoinRounds;
    int main_id = 0;
    for (int id = 1; id < components.count(); ++id) {
      if (components.members(id).size() > components.members(main_id).size()) main_id = id;
    }
    // The largest other body worth joining, if any.
    int join_id = -1;
    for (int id = 0; id < components.count(); ++id) {
      if (id == main_id || static_cast<int>(components.members(id).size()) < join_min) continue;
      if (join_id < 0 || components.members(id).size() > components.members(join_id).size()) join_id = id;
    }
    if (join_id < 0 || last_round) {
      for (int id = 0; id < components.count(); ++id) {
        if (id == main_id) continue;
        for (int i : components.members(id)) chart.set_land(i, true);
        ++stats.filled_pockets;
      }
      return;
    }
    // Breadth-first from the body over 4-connected cells (not through bay walls) until the
    // main body's water; the land on the way becomes water.
    std::vector<int> parent(static_cast<std::size_t>(chart.size()), -2);
    std::vector<int> frontier = components.members(join_id), next;
    for (int i : frontier) parent[static_cast<std::size_t>(i)] = -1;
    int reached = -1;
    while (!frontier.empty() && reached < 0) {
      next.clear();
      for (int i : frontier) {
        const int x = i % chart.width(), y = i / chart.width();
        const int nbr[4][2] = {{x + 1, y}, {x - 1, y}, {x, y + 1}, {x, y - 1}};
        for (const auto& n : nbr) {
          if (!chart.in(n[0], n[1])) continue;
          const int j = chart.index(n[0], n[1]);
          if (parent[static_cast<std::size_t>(j)] != -2) continue;
          if (chart.land(j) && chart.kept(j)) continue;
          parent[static_cast<std::size_t>(j)] = i;
          if (components.id(grid.cell_at(j)) == main_id) {
            reached = j;
            break;
          }
          next.push_back(j);
        }
        if (reached >= 0) break;
      }
      std::swap(frontier, next);
    }
    if (reached < 0) {  // walled in by bays: fill it instead
      for (int i : components.members(join_id)) chart.set_land(i, true);
      ++stats.filled_pockets;
      continue;
    }
    for (int i = parent[static_cast<std::size_t>(reached)]; i >= 0; i = parent[static_cast<std::size_t>(i)]) {
      chart.set_land(i, false);
      chart.keep(i);
    }
    ++stats.joined_pockets;
  }
}

// Rocks: single land cells with open water two cells round them (so they never touch each
// other or a coast, and never block a passage).
int place_rocks(Chart& chart, const ArchipelagoConfig& config, core::Rng& rng) {
  int placed = 0;
  for (long long attempt = 0; attempt < 100LL * config.rocks && placed < config.rocks; ++attempt) {
    const int i = static_cast<int>(rng.uniform_int(static_cast<std::uint64_t>(chart.size())));
    const int x = i % chart.width(), y = i / chart.width();
    if (!chart.open_water(x - 2, y - 2, x + 2, y + 2)) continue;
    chart.set_land(i, true);
    chart.keep(i);
    ++placed;
  }
  return placed;
}

Chart generate(const ArchipelagoConfig& config, std::uint64_t seed, const std::vector<double>& field,
               double noise_share, ArchipelagoStats& stats) {
  Chart chart(config.width, config.height);
  const int n_land = static_cast<int>(noise_share * chart.size() + 0.5);
  threshold(chart, field, n_land);
  core::Rng channel_rng(core::mix_seed(seed, kChannels));
  core::Rng bay_rng(core::mix_seed(seed, kBays));
  core::Rng rock_rng(core::mix_seed(seed, kRocks));
  stats = ArchipelagoStats{};
  stats.channels = carve_channels(chart, config, channel_rng);
  stats.bays = place_bays(chart, config, bay_rng);
  connect_water(chart, config, stats);
  stats.rocks = place_rocks(chart, config, rock_rng);
  stats.land_share = static_cast<double>(chart.land_count()) / chart.size();
  return chart;
}

}  // namespace

void validate(const ArchipelagoConfig& config) {
  if (auto problem = find_problem(config)) {
    throw std::invalid_argument("archipelago config: " + problem->field + ": " + problem->message);
  }
}

core::Grid make_archipelago(const ArchipelagoConfig& config, std::uint64_t seed, ArchipelagoStats* stats) {
  validate(config);
  core::Rng noise_rng(core::mix_seed(seed, kNoise));
  std::vector<double> field = height_field(config.width, config.height, config.feature_cells, noise_rng);
  if (config.land_border) {
    core::Rng border_rng(core::mix_seed(seed, kBorder));
    raise_border(field, config.width, config.height, border_rng);
  }
  // Channels take land away; bays, rocks and filled pockets add it: aim the noise's own
  // share so that the finished chart lands near the target.
  double noise_share = config.land_share;
  ArchipelagoStats best_stats, trial_stats;
  std::optional<Chart> best;
  for (int round = 0; round < 6; ++round) {
    Chart chart = generate(config, seed, field, noise_share, trial_stats);
    const double error = trial_stats.land_share - config.land_share;
    if (!best || std::abs(error) < std::abs(best_stats.land_share - config.land_share)) {
      best = std::move(chart);
      best_stats = trial_stats;
    }
    if (std::abs(error) <= 0.01) break;
    noise_share = std::clamp(noise_share - error, 0.0, 0.95);
  }
  if (stats) *stats = best_stats;
  return best->to_grid(config.resolution_m);
}

ArchipelagoConfig read_archipelago_config(const config::ConfigNode& node) {
  node.allow_only({"width", "height", "resolution_m", "land_share", "feature_cells", "channels", "bays",
                   "rocks", "land_border"});
  ArchipelagoConfig c;
  c.width = node.optional<int>("width", c.width);
  c.height = node.optional<int>("height", c.height);
  c.resolution_m = node.optional<double>("resolution_m", c.resolution_m);
  c.land_share = node.optional<double>("land_share", c.land_share);
  c.feature_cells = node.optional<double>("feature_cells", c.feature_cells);
  c.channels = node.optional<int>("channels", c.channels);
  c.bays = node.optional<int>("bays", c.bays);
  c.rocks = node.optional<int>("rocks", c.rocks);
  c.land_border = node.optional<bool>("land_border", c.land_border);
  if (auto problem = find_problem(c)) node.fail(problem->field, problem->message);
  return c;
}

}  // namespace usv::archipelago
