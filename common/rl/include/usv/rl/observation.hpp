#pragma once
// The one observation encoder: training and the `policy` planner both turn a
// core::Observation into a network input here, so the two can never disagree.
//
// A network input is one column: the radar image first (when sensing is on), then
// the scalar features (nn's layout, common/nn/README.md).
//   image: 1 x side x side, side = 2h+1, row-major with dy growing north (the radar's
//          own layout). Obstacle cells (kOccupied, including off-chart cells) -> 1.0;
//          free and unknown (the corners beyond the radius) -> 0.0, so "unknown"
//          reads as "nothing seen there".
//   scalars, mode `paper` (the paper's state s = [(x, y), M, d]):
//          x / (W - 1), y / (H - 1), d / diag      (W, H: the training chart's size,
//                                                   diag = hypot(W, H) cells)
//   scalars, mode `egocentric`: cos(theta), sin(theta), d / distance_scale_cells,
//          theta = the goal direction (0 = east, counter-clockwise). Moves are in the
//          grid frame (there is no heading), so the USV frame is the grid frame.
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "usv/core/episode.hpp"
#include "usv/core/grid.hpp"

namespace usv::rl {

enum class ObservationMode { kPaper, kEgocentric };

// "paper" / "egocentric"; parse throws std::invalid_argument listing the known modes.
const char* to_string(ObservationMode mode);
ObservationMode observation_mode_from_string(const std::string& name);

// A model and a scenario that cannot be used together (radar size, mode, chart size).
class ObservationSpecError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ObservationSpec {
  ObservationMode mode = ObservationMode::kPaper;
  bool sensing = true;      // false: no image (vanilla PPO, zero radar radius)
  int radar_half_size = 1;  // image side 2h+1; only meaningful with sensing
  int chart_width = 1;      // paper mode: position normalisation
  int chart_height = 1;
  double distance_scale_cells = 1.0;  // d is divided by this

  int image_side() const { return sensing ? 2 * radar_half_size + 1 : 0; }
  int image_size() const { return image_side() * image_side(); }
  int scalar_dim() const { return 3; }  // both modes: three scalars
  int input_dim() const { return image_size() + scalar_dim(); }

  bool operator==(const ObservationSpec& o) const;
  bool operator!=(const ObservationSpec& o) const { return !(*this == o); }
};

// The spec for episodes on `grid` under `episode` (radar half size from its range and
// the grid's resolution; distance scale = the chart's diagonal in cells).
ObservationSpec make_observation_spec(ObservationMode mode, bool sensing, const core::Grid& grid,
                                      const core::EpisodeConfig& episode);

nlohmann::json to_json(const ObservationSpec& spec);
// Throws std::invalid_argument naming the key for a missing or bad value.
ObservationSpec observation_spec_from_json(const nlohmann::json& json);

// Throws ObservationSpecError when a model trained with `spec` cannot run episodes on
// `grid` under `episode`: another radar half size, or (paper mode, whose position
// features are fractions of the training chart) another chart size.
void check_compatible(const ObservationSpec& spec, const core::Grid& grid,
                      const core::EpisodeConfig& episode);

// Writes spec.input_dim() floats to out.
void encode_observation(const ObservationSpec& spec, const core::Observation& obs, float* out);

}  // namespace usv::rl
