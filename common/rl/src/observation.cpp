#include "usv/rl/observation.hpp"

#include <algorithm>
#include <cmath>

#include "usv/core/radar.hpp"

namespace usv::rl {

const char* to_string(ObservationMode mode) {
  return mode == ObservationMode::kPaper ? "paper" : "egocentric";
}

ObservationMode observation_mode_from_string(const std::string& name) {
  if (name == "paper") return ObservationMode::kPaper;
  if (name == "egocentric") return ObservationMode::kEgocentric;
  throw std::invalid_argument("unknown observation mode \"" + name +
                              "\" (known: paper, egocentric)");
}

bool ObservationSpec::operator==(const ObservationSpec& o) const {
  return mode == o.mode && sensing == o.sensing && radar_half_size == o.radar_half_size &&
         chart_width == o.chart_width && chart_height == o.chart_height &&
         distance_scale_cells == o.distance_scale_cells;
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

nlohmann::json to_json(const ObservationSpec& spec) {
  return {{"mode", to_string(spec.mode)},
          {"sensing", spec.sensing},
          {"radar_half_size", spec.radar_half_size},
          {"image", spec.sensing ? nlohmann::json::array({1, spec.image_side(), spec.image_side()})
                                 : nlohmann::json(nullptr)},
          {"scalar_dim", spec.scalar_dim()},
          {"chart_width", spec.chart_width},
          {"chart_height", spec.chart_height},
          {"distance_scale_cells", spec.distance_scale_cells}};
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
  if (spec.radar_half_size < 0 || spec.chart_width < 1 || spec.chart_height < 1 ||
      !(spec.distance_scale_cells > 0)) {
    throw std::invalid_argument("observation spec: out-of-range values in " + json.dump());
  }
  return spec;
}

void check_compatible(const ObservationSpec& spec, const core::Grid& grid,
                      const core::EpisodeConfig& episode) {
  if (spec.sensing) {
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

}  // namespace usv::rl
