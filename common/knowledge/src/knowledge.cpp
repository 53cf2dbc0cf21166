#include "usv/knowledge/knowledge.hpp"

#include <algorithm>
#include <cstdlib>
#include <utility>

#include "usv/core/components.hpp"
#include "usv/core/rng.hpp"

namespace usv::knowledge {

namespace {

// One stream per perturbation (see the header), so their draws are independent.
constexpr std::uint64_t kRockStream = 1;
constexpr std::uint64_t kIslandStream = 2;
constexpr std::uint64_t kPhantomStream = 3;
constexpr std::uint64_t kUnknownStream = 4;

using Occupancy = std::vector<std::int8_t>;

bool is_water(std::int8_t v) { return v >= 0 && v < core::kWaterBelow; }
bool is_land(std::int8_t v) { return v >= core::kWaterBelow; }

// The occupancy of a grid being perturbed, with the chart's geometry.
struct Layer {
  int width;
  int height;
  Occupancy cells;

  bool in_bounds(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  int index(int x, int y) const { return y * width + x; }
  std::int8_t& at(int x, int y) { return cells[static_cast<std::size_t>(index(x, y))]; }
  std::int8_t at(int x, int y) const { return cells[static_cast<std::size_t>(index(x, y))]; }
  bool has_water() const { return std::any_of(cells.begin(), cells.end(), is_water); }
};

Layer layer_of(const core::Grid& g) { return {g.width(), g.height(), g.occupancy()}; }

std::shared_ptr<const core::Grid> grid_of(const core::Grid& geometry, Occupancy cells) {
  return std::make_shared<const core::Grid>(geometry.width(), geometry.height(),
                                            geometry.resolution(), std::move(cells),
                                            geometry.origin_x(), geometry.origin_y());
}

std::vector<int> water_indices(const Layer& a, const Layer* b = nullptr) {
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(a.cells.size()); ++i) {
    if (is_water(a.cells[i]) && (!b || is_water(b->cells[i]))) out.push_back(i);
  }
  return out;
}

void require_water(const Layer& layer, const char* key, int value, const char* which) {
  if (layer.has_water()) return;
  throw KnowledgeError(key, std::to_string(value) + " leaves no water on the " + which +
                                " chart (expected a setting that keeps some water)");
}

std::string at_least(int minimum, int got) {
  return "expected an integer >= " + std::to_string(minimum) + ", got " + std::to_string(got);
}

const int kDx4[] = {1, 0, -1, 0};
const int kDy4[] = {0, 1, 0, -1};

// Step 1. A rock is accepted only when its ring is water and 4-connected (header).
bool ring_keeps_water_connected(const Layer& truth, const std::vector<int>& rock) {
  std::vector<int> ring;
  for (const int i : rock) {
    const int x = i % truth.width, y = i / truth.width;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (!truth.in_bounds(x + dx, y + dy)) return false;
        const int j = truth.index(x + dx, y + dy);
        if (std::find(rock.begin(), rock.end(), j) != rock.end()) continue;
        if (!is_water(truth.cells[j])) return false;
        if (std::find(ring.begin(), ring.end(), j) == ring.end()) ring.push_back(j);
      }
    }
  }
  std::vector<int> reached{ring.front()};
  for (std::size_t k = 0; k < reached.size(); ++k) {
    const int x = reached[k] % truth.width, y = reached[k] / truth.width;
    for (int d = 0; d < 4; ++d) {
      if (!truth.in_bounds(x + kDx4[d], y + kDy4[d])) continue;
      const int j = truth.index(x + kDx4[d], y + kDy4[d]);
      if (std::find(ring.begin(), ring.end(), j) != ring.end() &&
          std::find(reached.begin(), reached.end(), j) == reached.end()) {
        reached.push_back(j);
      }
    }
  }
  return reached.size() == ring.size();
}

void add_uncharted_rocks(Layer& truth, const Perturbations& p, std::uint64_t seed) {
  if (p.uncharted_rocks == 0) return;
  core::Rng rng(core::mix_seed(seed, kRockStream));
  const auto seeds = water_indices(truth);
  const int max_draws = 200 * p.uncharted_rocks + 1000;  // <= 2,001,000: counts are bounded
  int placed = 0;
  for (int draw = 0; draw < max_draws && placed < p.uncharted_rocks; ++draw) {
    const int size =
        1 + static_cast<int>(rng.uniform_int(static_cast<std::uint64_t>(p.rock_max_cells)));
    std::vector<int> rock{seeds[rng.uniform_int(seeds.size())]};
    while (static_cast<int>(rock.size()) < size) {
      std::vector<int> frontier;
      for (const int i : rock) {
        const int x = i % truth.width, y = i / truth.width;
        for (int d = 0; d < 4; ++d) {
          if (!truth.in_bounds(x + kDx4[d], y + kDy4[d])) continue;
          const int j = truth.index(x + kDx4[d], y + kDy4[d]);
          if (std::find(rock.begin(), rock.end(), j) == rock.end() &&
              std::find(frontier.begin(), frontier.end(), j) == frontier.end()) {
            frontier.push_back(j);
          }
        }
      }
      if (frontier.empty()) break;
      rock.push_back(frontier[rng.uniform_int(frontier.size())]);
    }
    const bool all_water =
        std::all_of(rock.begin(), rock.end(), [&](int i) { return is_water(truth.cells[i]); });
    if (!all_water || !ring_keeps_water_connected(truth, rock)) continue;
    for (const int i : rock) truth.cells[i] = core::kOccupied;
    ++placed;
  }
  if (placed < p.uncharted_rocks) {
    throw KnowledgeError("uncharted_rocks",
                         std::to_string(p.uncharted_rocks) + " rocks asked for, but only " +
                             std::to_string(placed) + " fitted in open water in " +
                             std::to_string(max_draws) +
                             " draws (expected fewer rocks, or a smaller rock_max_cells)");
  }
  require_water(truth, "uncharted_rocks", p.uncharted_rocks, "true");
}

// Step 2. Land components (8-connected) of the chart that touch no edge and are small, in
// the order a row-major scan meets them (the seeded draw below picks by that order).
std::vector<std::vector<int>> small_islands(const Layer& chart, int max_cells) {
  std::vector<std::uint8_t> land(chart.cells.size());
  for (std::size_t i = 0; i < land.size(); ++i) land[i] = is_land(chart.cells[i]) ? 1 : 0;
  std::vector<int> label;
  const int pieces = core::label_8_connected(land, chart.width, label);
  std::vector<std::vector<int>> pieces_cells(static_cast<std::size_t>(pieces));
  std::vector<char> touches_edge(static_cast<std::size_t>(pieces), 0);
  for (int i = 0; i < static_cast<int>(label.size()); ++i) {
    if (label[i] < 0) continue;
    const auto piece = static_cast<std::size_t>(label[i]);
    pieces_cells[piece].push_back(i);
    const int x = i % chart.width, y = i / chart.width;
    if (x == 0 || y == 0 || x == chart.width - 1 || y == chart.height - 1) touches_edge[piece] = 1;
  }
  std::vector<std::vector<int>> islands;
  for (std::size_t piece = 0; piece < pieces_cells.size(); ++piece) {
    if (!touches_edge[piece] && static_cast<int>(pieces_cells[piece].size()) <= max_cells)
      islands.push_back(std::move(pieces_cells[piece]));
  }
  return islands;
}

void remove_islands(Layer& believed, const Layer& chart, const Perturbations& p,
                    std::uint64_t seed) {
  if (p.uncharted_islands == 0) return;
  auto islands = small_islands(chart, p.max_island_cells);
  if (static_cast<int>(islands.size()) < p.uncharted_islands) {
    throw KnowledgeError(
        "uncharted_islands",
        std::to_string(p.uncharted_islands) + " islands asked for, but the chart has only " +
            std::to_string(islands.size()) +
            " islands of at most max_island_cells = " + std::to_string(p.max_island_cells) +
            " cells off its edges (expected fewer islands, or a larger max_island_cells)");
  }
  core::Rng rng(core::mix_seed(seed, kIslandStream));
  for (int k = 0; k < p.uncharted_islands; ++k) {
    // Partial Fisher-Yates: islands[0..k) are the ones drawn.
    const auto pick = k + rng.uniform_int(islands.size() - static_cast<std::size_t>(k));
    std::swap(islands[static_cast<std::size_t>(k)], islands[pick]);
    for (const int i : islands[static_cast<std::size_t>(k)]) believed.cells[i] = core::kFree;
  }
  require_water(believed, "uncharted_islands", p.uncharted_islands, "believed");
}

// Step 3. |k| rounds of one-cell 8-neighbourhood growth of land (k > 0) or water (k < 0).
void shift_coastline(Layer& believed, int k) {
  if (k == 0) return;
  const bool dilate = k > 0;
  for (long long round = 0; round < std::llabs(static_cast<long long>(k)); ++round) {
    const Occupancy before = believed.cells;
    bool changed = false;
    for (int y = 0; y < believed.height; ++y) {
      for (int x = 0; x < believed.width; ++x) {
        const std::int8_t v = before[static_cast<std::size_t>(believed.index(x, y))];
        if (dilate ? !is_water(v) : !is_land(v)) continue;
        bool grows = false;
        for (int dy = -1; dy <= 1 && !grows; ++dy) {
          for (int dx = -1; dx <= 1 && !grows; ++dx) {
            if (!believed.in_bounds(x + dx, y + dy)) continue;
            const std::int8_t n = before[static_cast<std::size_t>(believed.index(x + dx, y + dy))];
            grows = dilate ? is_land(n) : is_water(n);
          }
        }
        if (grows) {
          believed.at(x, y) = dilate ? core::kOccupied : core::kFree;
          changed = true;
        }
      }
    }
    if (!changed) break;
  }
  require_water(believed, "coastline_shift_cells", k, "believed");
}

// Cells of the disc of radius r round cell `centre` (dx^2 + dy^2 <= r^2), on the chart.
template <class F>
void for_each_in_disc(const Layer& layer, int centre, int r, F&& f) {
  // In 64 bits: a radius near INT_MAX (a disc over the whole chart) must not wrap.
  const long long cx = centre % layer.width, cy = centre / layer.width, radius = r;
  const long long r2 = radius * radius;
  const long long y0 = std::max(0LL, cy - radius),
                  y1 = std::min<long long>(layer.height - 1, cy + radius);
  const long long x0 = std::max(0LL, cx - radius),
                  x1 = std::min<long long>(layer.width - 1, cx + radius);
  for (long long y = y0; y <= y1; ++y) {
    for (long long x = x0; x <= x1; ++x) {
      const long long dx = x - cx, dy = y - cy;
      if (dx * dx + dy * dy <= r2) f(layer.index(static_cast<int>(x), static_cast<int>(y)));
    }
  }
}

// Step 4.
void add_phantom_land(Layer& believed, const Layer& truth, const Perturbations& p,
                      std::uint64_t seed) {
  if (p.phantom_land == 0) return;
  const auto centres = water_indices(truth, &believed);
  if (centres.empty()) {
    throw KnowledgeError(
        "phantom_land",
        std::to_string(p.phantom_land) + " discs asked for, but no cell is water on both charts");
  }
  core::Rng rng(core::mix_seed(seed, kPhantomStream));
  for (int n = 0; n < p.phantom_land; ++n) {
    const int centre = centres[rng.uniform_int(centres.size())];
    for_each_in_disc(believed, centre, p.phantom_radius_cells, [&](int i) {
      if (is_water(believed.cells[i]) && is_water(truth.cells[i]))
        believed.cells[i] = core::kOccupied;
    });
  }
  require_water(believed, "phantom_land", p.phantom_land, "believed");
}

// Step 5.
void add_unknown_regions(Layer& believed, const Layer& truth, const Perturbations& p,
                         std::uint64_t seed) {
  if (p.unknown_regions == 0) return;
  const auto centres = water_indices(truth);
  core::Rng rng(core::mix_seed(seed, kUnknownStream));
  for (int n = 0; n < p.unknown_regions; ++n) {
    const int centre = centres[rng.uniform_int(centres.size())];
    for_each_in_disc(believed, centre, p.unknown_radius_cells,
                     [&](int i) { believed.cells[i] = core::kUnknown; });
  }
  require_water(believed, "unknown_regions", p.unknown_regions, "believed");
}

}  // namespace

KnowledgeError::KnowledgeError(const std::string& key, const std::string& message)
    : std::invalid_argument("knowledge." + key + ": " + message), key_(key), message_(message) {}

const char* to_string(KnowledgeMode mode) {
  switch (mode) {
    case KnowledgeMode::kKnown:
      return "known";
    case KnowledgeMode::kPartial:
      return "partial";
    case KnowledgeMode::kUnknown:
      return "unknown";
  }
  return "?";
}

KnowledgeMode parse_knowledge_mode(const std::string& name) {
  if (name == "known") return KnowledgeMode::kKnown;
  if (name == "partial") return KnowledgeMode::kPartial;
  if (name == "unknown") return KnowledgeMode::kUnknown;
  throw KnowledgeError("mode", "expected known, partial or unknown, got \"" + name + "\"");
}

std::vector<std::string> perturbation_keys() {
  return {"phantom_land",          "phantom_radius_cells", "uncharted_islands",
          "max_island_cells",      "uncharted_rocks",      "rock_max_cells",
          "coastline_shift_cells", "unknown_regions",      "unknown_radius_cells"};
}

void validate(const KnowledgeConfig& config) {
  const Perturbations& p = config.perturbations;
  const std::pair<const char*, int> non_negative[] = {
      {"phantom_land", p.phantom_land},           {"phantom_radius_cells", p.phantom_radius_cells},
      {"uncharted_islands", p.uncharted_islands}, {"uncharted_rocks", p.uncharted_rocks},
      {"unknown_regions", p.unknown_regions},     {"unknown_radius_cells", p.unknown_radius_cells}};
  for (const auto& [key, value] : non_negative) {
    if (value < 0) throw KnowledgeError(key, at_least(0, value));
  }
  const std::pair<const char*, int> counts[] = {{"phantom_land", p.phantom_land},
                                                {"uncharted_islands", p.uncharted_islands},
                                                {"uncharted_rocks", p.uncharted_rocks},
                                                {"unknown_regions", p.unknown_regions}};
  for (const auto& [key, value] : counts) {
    if (value > kMaxPerturbationCount) {
      throw KnowledgeError(key, "expected an integer in 0.." +
                                    std::to_string(kMaxPerturbationCount) + ", got " +
                                    std::to_string(value));
    }
  }
  if (p.max_island_cells < 1)
    throw KnowledgeError("max_island_cells", at_least(1, p.max_island_cells) + " (cells)");
  if (p.rock_max_cells < 1 || p.rock_max_cells > kMaxRockCells) {
    throw KnowledgeError("rock_max_cells", "expected an integer in 1.." +
                                               std::to_string(kMaxRockCells) + " (cells), got " +
                                               std::to_string(p.rock_max_cells));
  }
  if (config.mode == KnowledgeMode::kPartial) return;
  const std::pair<const char*, int> switches[] = {
      {"phantom_land", p.phantom_land},
      {"uncharted_islands", p.uncharted_islands},
      {"uncharted_rocks", p.uncharted_rocks},
      {"coastline_shift_cells", p.coastline_shift_cells},
      {"unknown_regions", p.unknown_regions}};
  for (const auto& [key, value] : switches) {
    if (value != 0) {
      throw KnowledgeError(key, std::to_string(value) +
                                    " is a perturbation, used only with mode: partial (mode is " +
                                    to_string(config.mode) + "; expected 0 or mode: partial)");
    }
  }
}

World make_world(std::shared_ptr<const core::Grid> chart, const KnowledgeConfig& config) {
  if (!chart) throw std::invalid_argument("make_world: no chart");
  if (chart->water_cell_count() == 0)
    throw std::invalid_argument("make_world: the chart has no water");
  validate(config);
  switch (config.mode) {
    case KnowledgeMode::kKnown:
      return {chart, chart};
    case KnowledgeMode::kUnknown:
      return {chart, grid_of(*chart, Occupancy(chart->occupancy().size(), core::kUnknown))};
    case KnowledgeMode::kPartial:
      break;
  }
  const Perturbations& p = config.perturbations;
  const Layer original = layer_of(*chart);
  Layer truth = original;
  add_uncharted_rocks(truth, p, config.seed);
  Layer believed = original;
  remove_islands(believed, original, p, config.seed);
  shift_coastline(believed, p.coastline_shift_cells);
  add_phantom_land(believed, truth, p, config.seed);
  add_unknown_regions(believed, truth, p, config.seed);
  return {grid_of(*chart, std::move(truth.cells)), grid_of(*chart, std::move(believed.cells))};
}

World make_world(std::shared_ptr<const core::Grid> chart, const KnowledgeConfig& config,
                 const std::string& where, const std::string& chart_file) {
  try {
    return make_world(std::move(chart), config);
  } catch (const std::invalid_argument& e) {  // KnowledgeError included: its what() names the key
    throw std::runtime_error(where + ": " + e.what() + " (chart " + chart_file + ")");
  }
}

CellKnowledge classify(const core::Grid& truth, const core::Grid& believed, core::Cell c) {
  const std::int8_t b = believed.value(c);
  if (b < 0) return CellKnowledge::kUnknown;
  const bool true_water = is_water(truth.value(c));
  if (is_water(b)) return true_water ? CellKnowledge::kWater : CellKnowledge::kUnchartedLand;
  return true_water ? CellKnowledge::kPhantomLand : CellKnowledge::kLand;
}

CellCounts count_cells(const core::Grid& truth, const core::Grid& believed) {
  if (truth.width() != believed.width() || truth.height() != believed.height()) {
    throw std::invalid_argument("count_cells: truth is " + std::to_string(truth.width()) + "x" +
                                std::to_string(truth.height()) + " cells, believed " +
                                std::to_string(believed.width()) + "x" +
                                std::to_string(believed.height()));
  }
  CellCounts n;
  for (int i = 0; i < truth.width() * truth.height(); ++i) {
    switch (classify(truth, believed, truth.cell_at(i))) {
      case CellKnowledge::kWater:
        ++n.water;
        break;
      case CellKnowledge::kLand:
        ++n.land;
        break;
      case CellKnowledge::kPhantomLand:
        ++n.phantom_land;
        break;
      case CellKnowledge::kUnchartedLand:
        ++n.uncharted_land;
        break;
      case CellKnowledge::kUnknown:
        ++n.unknown;
        break;
    }
  }
  return n;
}

}  // namespace usv::knowledge
