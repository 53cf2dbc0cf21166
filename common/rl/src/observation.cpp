#include "usv/rl/observation.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "usv/core/radar.hpp"
#include "usv/nn/model_file.hpp"
#include "usv/nn/safetensors.hpp"
#include "usv/planning/dstar_lite.hpp"

namespace usv::rl {

namespace {
constexpr double kBeliefDistanceScaleCells = 100.0;

// The route's costs, said as the spec's keys: each in planning::RouteCosts' range, none but
// the defaults without guided, a learned or deferred price only with one to learn. `where`
// begins each error ("observation" in a config, "observation spec" in a model file).
void check_route(const planning::RouteCosts& route, bool guided, const std::string& where) {
  using planning::RouteCosts;
  const auto in_range = [&](const char* key, const config::Range& range, double v) {
    if (!range.contains(v))
      throw std::invalid_argument(where + " " + key + " must be " + range.text(false) + ", got " +
                                  std::to_string(v));
  };
  in_range("route_unseen_land_cost", RouteCosts::unseen_land_range(), route.unseen_land);
  in_range("route_unseen_land_prior_cells", RouteCosts::prior_cells_range(),
           route.unseen_land_prior_cells);
  in_range("route_unseen_land_landmass_prior_cells", RouteCosts::landmass_prior_cells_range(),
           route.landmass_prior_cells);
  in_range("route_unknown_cost", RouteCosts::unknown_range(), route.unknown);
  const RouteCosts defaults;
  const std::pair<const char*, bool> set[] = {
      {"route_unseen_land_cost", route.unseen_land != defaults.unseen_land},
      {"route_unseen_land_prior_cells",
       route.unseen_land_prior_cells != defaults.unseen_land_prior_cells},
      {"route_unseen_land_landmass_prior_cells",
       route.landmass_prior_cells != defaults.landmass_prior_cells},
      {"route_unknown_cost", route.unknown != defaults.unknown},
      {"route_defer_repricing", route.defer_repricing != defaults.defer_repricing}};
  for (const auto& [key, is_set] : set)
    if (is_set && !guided)
      throw std::invalid_argument(where + " " + key + " needs guided: true (it is the route's)");
  if (route.unseen_land_prior_cells != 0.0 && route.trusts_chart())
    throw std::invalid_argument(where +
                                " route_unseen_land_prior_cells needs a route_unseen_land_cost to "
                                "learn");
  if (route.landmass_prior_cells != 0.0 && !route.learns_unseen_land())
    throw std::invalid_argument(where +
                                " route_unseen_land_landmass_prior_cells needs a learned route "
                                "cost (route_unseen_land_prior_cells)");
  if (route.defer_repricing && !route.learns_unseen_land())
    throw std::invalid_argument(where +
                                " route_defer_repricing needs a learned route cost "
                                "(route_unseen_land_prior_cells)");
}
}  // namespace

const char* to_string(ObservationMode mode) {
  switch (mode) {
    case ObservationMode::kPaper: return "paper";
    case ObservationMode::kEgocentric: return "egocentric";
    case ObservationMode::kBelief: return "belief";
  }
  return "?";
}

ObservationMode observation_mode_from_string(const std::string& name) {
  if (name == "paper") return ObservationMode::kPaper;
  if (name == "egocentric") return ObservationMode::kEgocentric;
  if (name == "belief") return ObservationMode::kBelief;
  throw std::invalid_argument("unknown observation mode \"" + name +
                              "\" (known: paper, egocentric, belief)");
}

bool ObservationSpec::operator==(const ObservationSpec& o) const {
  return mode == o.mode && sensing == o.sensing && radar_half_size == o.radar_half_size &&
         chart_width == o.chart_width && chart_height == o.chart_height &&
         distance_scale_cells == o.distance_scale_cells && crop_radius == o.crop_radius &&
         guided == o.guided && route_lookahead == o.route_lookahead &&
         coarse_scale == o.coarse_scale && chart_prior == o.chart_prior && route == o.route &&
         route_tie_break == o.route_tie_break;
}

ObservationSpec make_observation_spec(ObservationMode mode, bool sensing, const core::Grid& grid,
                                      const core::EpisodeConfig& episode) {
  ObservationSpec spec;
  spec.mode = mode;
  spec.sensing = sensing;
  spec.radar_half_size = sensing ? core::radar_half_size(episode.radar, grid.resolution()) : 0;
  spec.chart_width = grid.width();
  spec.chart_height = grid.height();
  spec.distance_scale_cells =
      std::hypot(static_cast<double>(grid.width()), static_cast<double>(grid.height()));
  return spec;
}

ObservationSpec make_observation_spec(ObservationMode mode, bool sensing, const core::Grid& grid,
                                      const core::EpisodeConfig& episode,
                                      const MemoryConfig& memory) {
  ObservationSpec spec = make_observation_spec(mode, sensing, grid, episode);
  if (mode != ObservationMode::kBelief) return spec;
  if (!sensing)
    throw std::invalid_argument(
        "observation mode belief needs sensing: true (the belief map is built from radar scans)");
  if (memory.crop_radius < 1 || memory.crop_radius > 32) {
    throw std::invalid_argument("observation crop_radius must be 1..32 cells, got " +
                                std::to_string(memory.crop_radius));
  }
  if (memory.route_lookahead < 1) {
    throw std::invalid_argument("observation route_lookahead must be positive, got " +
                                std::to_string(memory.route_lookahead));
  }
  spec.crop_radius = memory.crop_radius;
  spec.guided = memory.guided;
  spec.route_lookahead = memory.route_lookahead;
  if (memory.coarse_scale != 0 && (memory.coarse_scale < 2 || memory.coarse_scale > 16)) {
    throw std::invalid_argument("observation coarse_scale must be 0 (off) or 2..16, got " +
                                std::to_string(memory.coarse_scale));
  }
  spec.coarse_scale = memory.coarse_scale;
  spec.chart_prior = memory.chart_prior;
  check_route(memory.route, memory.guided, "observation");
  spec.route = memory.route;
  // One scale for every chart: the goal distance means the same cells everywhere.
  spec.distance_scale_cells = kBeliefDistanceScaleCells;
  return spec;
}

ObservationSpec with_input_free_settings_of(ObservationSpec spec, const ObservationSpec& from) {
  spec.chart_prior = from.chart_prior;
  spec.route = from.route;
  spec.route_tie_break = from.route_tie_break;
  return spec;
}

nlohmann::json to_json(const ObservationSpec& spec) {
  nlohmann::json j = {
      {"mode", to_string(spec.mode)},
      {"sensing", spec.sensing},
      {"radar_half_size", spec.radar_half_size},
      {"image", spec.sensing ? nlohmann::json::array(
                                   {spec.image_channels(), spec.image_side(), spec.image_side()})
                             : nlohmann::json(nullptr)},
      {"scalar_dim", spec.scalar_dim()},
      {"chart_width", spec.chart_width},
      {"chart_height", spec.chart_height},
      {"distance_scale_cells", spec.distance_scale_cells}};
  // Only memory models carry these, so the older models' bytes stay as they were.
  if (spec.memory()) {
    j["crop_radius"] = spec.crop_radius;
    j["guided"] = spec.guided;
    j["route_lookahead"] = spec.route_lookahead;
    j["coarse_scale"] = spec.coarse_scale;
    // Written only when off, so the models made before the setting keep their bytes.
    if (!spec.chart_prior) j["chart_prior"] = false;
    const planning::RouteCosts defaults;
    if (spec.route.unseen_land != defaults.unseen_land)
      j["route_unseen_land_cost"] = spec.route.unseen_land;
    if (spec.route.unseen_land_prior_cells != defaults.unseen_land_prior_cells)
      j["route_unseen_land_prior_cells"] = spec.route.unseen_land_prior_cells;
    if (spec.route.landmass_prior_cells != defaults.landmass_prior_cells)
      j["route_unseen_land_landmass_prior_cells"] = spec.route.landmass_prior_cells;
    if (spec.route.unknown != defaults.unknown) j["route_unknown_cost"] = spec.route.unknown;
    if (spec.route.defer_repricing) j["route_defer_repricing"] = true;
    if (spec.route_tie_break == planning::TieBreak::kGoalBearing)
      j["route_tie_break"] = "goal_bearing";
  }
  return j;
}

namespace {
template <class T>
T get(const nlohmann::json& j, const char* key) {
  if (!j.is_object() || !j.contains(key)) {
    throw std::invalid_argument(std::string("observation spec: missing key \"") + key + "\"");
  }
  try {
    return j.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw std::invalid_argument(std::string("observation spec: bad value for \"") + key +
                                "\": " + j.at(key).dump());
  }
}
}  // namespace

ObservationSpec observation_spec_from_json(const nlohmann::json& json) {
  ObservationSpec spec;
  spec.mode = observation_mode_from_string(get<std::string>(json, "mode"));
  spec.sensing = get<bool>(json, "sensing");
  spec.radar_half_size = get<int>(json, "radar_half_size");
  spec.chart_width = get<int>(json, "chart_width");
  spec.chart_height = get<int>(json, "chart_height");
  spec.distance_scale_cells = get<double>(json, "distance_scale_cells");
  if (spec.memory()) {
    spec.crop_radius = get<int>(json, "crop_radius");
    spec.guided = get<bool>(json, "guided");
    spec.route_lookahead = get<int>(json, "route_lookahead");
    spec.coarse_scale = get<int>(json, "coarse_scale");
    spec.chart_prior = json.contains("chart_prior") ? get<bool>(json, "chart_prior") : true;
    // Each key absent in the models made before it: its default.
    const auto number_or = [&](const char* key, double fallback) {
      return json.contains(key) ? get<double>(json, key) : fallback;
    };
    planning::RouteCosts& route = spec.route;
    route.unseen_land = number_or("route_unseen_land_cost", route.unseen_land);
    route.unseen_land_prior_cells =
        number_or("route_unseen_land_prior_cells", route.unseen_land_prior_cells);
    route.landmass_prior_cells =
        number_or("route_unseen_land_landmass_prior_cells", route.landmass_prior_cells);
    route.unknown = number_or("route_unknown_cost", route.unknown);
    if (json.contains("route_defer_repricing"))
      route.defer_repricing = get<bool>(json, "route_defer_repricing");
    check_route(route, spec.guided, "observation spec:");
    if (json.contains("route_tie_break")) {
      const auto tie_break = get<std::string>(json, "route_tie_break");
      if (tie_break == "goal_bearing")
        spec.route_tie_break = planning::TieBreak::kGoalBearing;
      else if (tie_break != "action_order")
        throw std::invalid_argument(
            "observation spec: route_tie_break must be action_order or "
            "goal_bearing, got \"" +
            tie_break + "\"");
      if (!spec.guided)
        throw std::invalid_argument("observation spec: route_tie_break needs guided: true");
    }
    if (spec.coarse_scale != 0 && (spec.coarse_scale < 2 || spec.coarse_scale > 16))
      throw std::invalid_argument("observation spec: coarse_scale must be 0 or 2..16 in " +
                                  json.dump());
    if (spec.crop_radius < 1 || spec.crop_radius > 32 || spec.route_lookahead < 1 ||
        !spec.sensing) {
      throw std::invalid_argument("observation spec: out-of-range belief settings in " +
                                  json.dump());
    }
  }
  if (spec.radar_half_size < 0 || spec.radar_half_size > core::kMaxRadarHalfCells ||
      spec.chart_width < 1 || spec.chart_height < 1 || !(spec.distance_scale_cells > 0)) {
    throw std::invalid_argument("observation spec: out-of-range values in " + json.dump());
  }
  return spec;
}

ObservationSpec observation_spec_of(const nn::SafetensorsFile& model, const std::string& path) {
  const auto it = model.metadata.find("observation_spec");
  if (it == model.metadata.end())
    throw nn::ModelFileError(path, "no observation_spec in the metadata");
  try {
    return observation_spec_from_json(nlohmann::json::parse(it->second));
  } catch (const std::exception& e) {
    throw nn::ModelFileError(path, std::string("bad observation_spec: ") + e.what());
  }
}

void check_compatible(const ObservationSpec& spec, const core::Grid& grid,
                      const core::EpisodeConfig& episode) {
  if (spec.sensing && !spec.memory()) {  // a belief crop takes any radar
    const int h = core::radar_half_size(episode.radar, grid.resolution());
    if (h != spec.radar_half_size) {
      throw ObservationSpecError(
          "the model was trained with a radar image of half size " +
          std::to_string(spec.radar_half_size) + " cells (" + std::to_string(spec.image_side()) +
          "x" + std::to_string(spec.image_side()) + "), but radar range " +
          std::to_string(episode.radar.range_m) + " m at " + std::to_string(grid.resolution()) +
          " m/cell gives half size " + std::to_string(h));
    }
  }
  if (spec.mode == ObservationMode::kPaper &&
      (spec.chart_width != grid.width() || spec.chart_height != grid.height())) {
    throw ObservationSpecError(
        "the model uses the paper observation (position as a fraction of a " +
        std::to_string(spec.chart_width) + "x" + std::to_string(spec.chart_height) +
        " chart) but this chart is " + std::to_string(grid.width()) + "x" +
        std::to_string(grid.height()) + "; use an egocentric model on other charts");
  }
}

void encode_observation(const ObservationSpec& spec, const core::Observation& obs, float* out) {
  if (spec.memory()) {
    throw std::logic_error("encode_observation: mode belief needs an ObservationEncoder");
  }
  if (spec.sensing) {
    if (obs.radar.half_size != spec.radar_half_size) {
      throw ObservationSpecError("radar image half size " + std::to_string(obs.radar.half_size) +
                                 " differs from the model's " +
                                 std::to_string(spec.radar_half_size));
    }
    // Image row 0 is dy = -h (south), as in the radar's own layout; the network only
    // needs a fixed order, and this one needs no copy logic.
    const auto& cells = obs.radar.cells;
    for (std::size_t i = 0; i < cells.size(); ++i)
      out[i] = cells[i] == core::kOccupied ? 1.0f : 0.0f;
    out += cells.size();
  }
  const double d = obs.goal_distance_cells / spec.distance_scale_cells;
  if (spec.mode == ObservationMode::kPaper) {
    out[0] = static_cast<float>(obs.position.x / std::max(1.0, spec.chart_width - 1.0));
    out[1] = static_cast<float>(obs.position.y / std::max(1.0, spec.chart_height - 1.0));
    out[2] = static_cast<float>(d);
  } else {
    out[0] = static_cast<float>(std::cos(obs.goal_direction_rad));
    out[1] = static_cast<float>(std::sin(obs.goal_direction_rad));
    out[2] = static_cast<float>(d);
  }
}

// --- memory ------------------------------------------------------------------------

// Unguided, the memory is a bare belief map; guided, the BeliefRoute's own map, so the
// crop shows exactly what the route was planned on (after a distrust, too).
struct ObservationEncoder::Memory {
  core::Grid blank;             // chart_prior off: the chart's geometry, every cell unknown
  core::BeliefMap belief;       // unguided
  planning::BeliefRoute route;  // guided
  bool guided = false;
  bool started = false;
  const core::BeliefMap& map() const { return guided ? route.belief() : belief; }
};

ObservationEncoder::ObservationEncoder(const ObservationSpec& spec) : spec_(spec) {
  if (!spec_.memory()) return;
  memory_ = std::make_unique<Memory>();
  memory_->route.set_tie_break(spec_.route_tie_break);
}
ObservationEncoder::ObservationEncoder(const ObservationEncoder& o)
    : ObservationEncoder(o.spec_) {}  // a copy starts without an episode: its own belief map
ObservationEncoder::ObservationEncoder(ObservationEncoder&&) noexcept = default;
ObservationEncoder::~ObservationEncoder() = default;

const core::BeliefMap* ObservationEncoder::belief() const {
  return memory_ && memory_->started ? &memory_->map() : nullptr;
}

std::vector<core::Cell> ObservationEncoder::route(int max_cells) const {
  if (!memory_ || !memory_->started || !memory_->guided) return {};
  return memory_->route.route(max_cells);
}

std::optional<core::Action> ObservationEncoder::route_move(core::Cell from) const {
  // The route from the USV's cell: that cell, then the next one.
  const std::vector<core::Cell> r = route(1);
  if (r.size() < 2) return std::nullopt;  // no way to the goal on the belief map
  return core::action_between(from, r[1]);
}

std::optional<std::array<double, core::kActionCount>> ObservationEncoder::route_move_costs(
    core::Cell from) const {
  if (!memory_ || !memory_->started || !memory_->guided) return std::nullopt;
  return memory_->route.search().successor_costs(from);
}

void ObservationEncoder::begin_episode(const core::Grid& believed, const core::MotionRules& rules,
                                       core::Cell start, core::Cell goal) {
  if (!memory_) return;
  Memory& m = *memory_;
  const core::Grid* prior = &believed;
  if (!spec_.chart_prior) {
    m.blank = core::Grid(believed.width(), believed.height(), believed.resolution(),
                         std::vector<std::int8_t>(believed.occupancy().size(), core::kUnknown),
                         believed.origin_x(), believed.origin_y());
    prior = &m.blank;
  }
  if (spec_.guided) {
    m.route.begin(*prior, rules, start, goal, spec_.route);
  } else {
    m.belief.reset(*prior);
  }
  m.guided = spec_.guided;
  m.started = true;
}

namespace {
// One crop plane set: obstacle, unknown, visited at `scale` cells per crop cell (the
// crop cell's value is the share of its cells that are obstacle / unknown, and the
// most-visited cell's count), centred on the USV's cell.
void write_crop(const core::BeliefMap& belief, core::Cell centre, int r, int scale, float* obstacle,
                float* unknown, float* visited) {
  const int side = 2 * r + 1;
  const float per_cell = 1.0f / static_cast<float>(scale * scale);
  const int lo = -(scale / 2);
  for (int cy = -r; cy <= r; ++cy) {
    for (int cx = -r; cx <= r; ++cx) {
      const std::size_t k = static_cast<std::size_t>((cy + r) * side + (cx + r));
      float obs = 0.0f, unk = 0.0f;
      int visits = 0;
      for (int fy = 0; fy < scale; ++fy) {
        for (int fx = 0; fx < scale; ++fx) {
          const core::Cell c{centre.x + cx * scale + lo + fx, centre.y + cy * scale + lo + fy};
          if (!belief.in_bounds(c)) {  // off the chart reads as land, as the radar has it
            obs += per_cell;
            continue;
          }
          const std::int8_t v = belief.value(c);
          if (v >= core::kWaterBelow) obs += per_cell;
          else if (v < 0) unk += per_cell;
          visits = std::max<int>(visits, belief.visits(c));
        }
      }
      obstacle[k] = obs;
      unknown[k] = unk;
      visited[k] = static_cast<float>(std::min(visits, 4)) / 4.0f;
    }
  }
}
}  // namespace

void ObservationEncoder::after_action() {
  if (memory_ && memory_->started && memory_->guided) memory_->route.learn();
}

void ObservationEncoder::encode(const core::Observation& obs, float* out) {
  if (!memory_) {
    encode_observation(spec_, obs, out);
    return;
  }
  Memory& m = *memory_;
  if (!m.started) throw std::logic_error("ObservationEncoder: encode before begin_episode");
  if (spec_.guided) {
    m.route.observe(obs);
  } else {
    m.belief.observe(obs.radar, obs.position);
    m.belief.visit(obs.position);
  }
  const core::BeliefMap& belief = m.map();

  const int r = spec_.crop_radius;
  const int side = 2 * r + 1;
  const std::size_t plane = static_cast<std::size_t>(side) * static_cast<std::size_t>(side);
  write_crop(belief, obs.position, r, 1, out, out + plane, out + 2 * plane);
  float* next = out + 3 * plane;
  core::Cell waypoint = obs.goal;
  if (spec_.guided) {
    float* route = next;
    std::fill(route, route + plane, 0.0f);
    // Past 3r cells a route rarely comes back into the crop.
    const auto cells = m.route.route(std::max(3 * r, spec_.route_lookahead));
    for (const core::Cell& c : cells) {
      const int dx = c.x - obs.position.x, dy = c.y - obs.position.y;
      if (std::abs(dx) <= r && std::abs(dy) <= r)
        route[static_cast<std::size_t>((dy + r) * side + (dx + r))] = 1.0f;
    }
    if (cells.size() > static_cast<std::size_t>(spec_.route_lookahead))
      waypoint = cells[static_cast<std::size_t>(spec_.route_lookahead)];
    next += plane;
  }
  if (spec_.coarse_scale > 1) {
    write_crop(belief, obs.position, r, spec_.coarse_scale, next, next + plane, next + 2 * plane);
    next += 3 * plane;
  }
  float* scalars = next;
  const double d = obs.goal_distance_cells / spec_.distance_scale_cells;
  scalars[0] = static_cast<float>(std::cos(obs.goal_direction_rad));
  scalars[1] = static_cast<float>(std::sin(obs.goal_direction_rad));
  scalars[2] = static_cast<float>(std::min(d, 4.0));
  if (spec_.guided) {
    const double bearing = std::atan2(static_cast<double>(waypoint.y - obs.position.y),
                                      static_cast<double>(waypoint.x - obs.position.x));
    scalars[3] = static_cast<float>(std::cos(bearing));
    scalars[4] = static_cast<float>(std::sin(bearing));
  }
}

}  // namespace usv::rl
