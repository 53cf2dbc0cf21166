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
//
// Mode `belief` (memory) replaces the radar image by an egocentric crop of the
// episode's belief map (core::BeliefMap: the believed chart corrected by every radar
// scan so far), (2r+1) x (2r+1) CELLS centred on the USV, r = crop_radius. In cells, not
// metres: the moves and the corner rule are per cell, so one model serves charts of
// any cell size (a 250 m chart simply shows it more sea). Channels, each 0 or 1 unless
// said otherwise:
//   0 obstacle: believed land, and cells off the chart;
//   1 unknown: not yet seen and not on the believed chart;
//   2 visited: min(visits, 4) / 4;
//   3 route (guided only): the D* Lite route on the belief map (unknown = free) from
//     the USV onwards, as far as it stays in the crop (planning::BeliefRoute, the same
//     route the dstar_lite planner follows);
//   then, with coarse_scale s > 1, the same three memory planes again over a crop of
//     (2r+1) x (2r+1) blocks of s x s cells (obstacle and unknown as the block's share,
//     visited as its most-visited cell): a wider, blurred view of where the bays are.
// Scalars: cos(theta), sin(theta), min(d / distance_scale_cells, 4) with a fixed
// distance_scale_cells (100 cells), then, guided, cos and sin of the bearing to the
// route's cell route_lookahead cells ahead (the goal's when the route is shorter or
// none is known). The radar image's size does not enter, so any radar range fits.
// With chart_prior false the belief map starts all unknown: the chart the planner is
// given is never read (its geometry only), so the route, guided, is planned on what
// the radar has shown in this episode, unknown cells assumed free.
// The route's costs (guided; ObservationSpec::route, planning::RouteCosts) are written to
// the spec as route_unseen_land_cost (RouteCosts::unseen_land: 0 plans the route round every
// charted land cell, c >= 1 lets it cross charted land no scan has shown at c per cell),
// route_unseen_land_prior_cells (N: the route learns c from the episode's scans),
// route_defer_repricing (what a scan teaches of c applies from the next scan on) and
// route_unknown_cost (u >= 1, the cost of a cell neither the chart nor a scan has shown),
// each only when not its default. Like chart_prior they are no network inputs, only what
// the route says.

#include <array>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>

#include "usv/core/actions.hpp"
#include "usv/core/belief_map.hpp"
#include "usv/core/episode.hpp"
#include "usv/core/grid.hpp"
#include "usv/planning/dstar_lite.hpp"
#include "usv/planning/route_costs.hpp"

namespace usv::nn {
struct SafetensorsFile;
}

namespace usv::rl {

enum class ObservationMode { kPaper, kEgocentric, kBelief };

// "paper" / "egocentric" / "belief"; parse throws std::invalid_argument listing the known modes.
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
  // Mode belief only:
  int crop_radius = 7;      // crop side 2r+1 cells
  bool guided = false;      // route channel and waypoint bearing
  int route_lookahead = 6;  // cells ahead on the route for the waypoint bearing
  int coarse_scale = 0;     // 0: no coarse planes; s: blocks of s x s cells
  // false: the memory starts all unknown whatever chart the planner is given, so the
  // model plans on radar and memory only (the pure generalist); true: on the chart.
  bool chart_prior = true;
  // Guided: what the route may cross and at what cost (the defaults: the chart's land a
  // wall, unknown free, the paper's assumptions).
  planning::RouteCosts route;
  // Guided: how the route chooses among its equally short moves (no network input, like the
  // costs: the route it shows and the moves handed to it).
  planning::TieBreak route_tie_break = planning::TieBreak::kActionOrder;

  bool memory() const { return mode == ObservationMode::kBelief; }
  int image_channels() const {
    if (!memory()) return 1;
    return 3 + (guided ? 1 : 0) + (coarse_scale > 1 ? 3 : 0);
  }
  int image_side() const {
    if (memory()) return 2 * crop_radius + 1;
    return sensing ? 2 * radar_half_size + 1 : 0;
  }
  int image_size() const { return image_channels() * image_side() * image_side(); }
  int scalar_dim() const { return memory() && guided ? 5 : 3; }
  int input_dim() const { return image_size() + scalar_dim(); }

  bool operator==(const ObservationSpec& o) const;
  bool operator!=(const ObservationSpec& o) const { return !(*this == o); }
};

// The spec for episodes on `grid` under `episode` (radar half size from its range and
// the grid's resolution; distance scale = the chart's diagonal in cells).
ObservationSpec make_observation_spec(ObservationMode mode, bool sensing, const core::Grid& grid,
                                      const core::EpisodeConfig& episode);

// The belief-map settings of mode `belief` (ignored by the other modes).
struct MemoryConfig {
  int crop_radius = 7;
  bool guided = false;
  int route_lookahead = 6;
  int coarse_scale = 0;
  bool chart_prior = true;
  planning::RouteCosts route;
};
ObservationSpec make_observation_spec(ObservationMode mode, bool sensing, const core::Grid& grid,
                                      const core::EpisodeConfig& episode,
                                      const MemoryConfig& memory);

// `spec` with the settings that are no network input taken from `from`: chart_prior, the
// route's costs and its tie-break. A model may continue training, or run, with other ones.
ObservationSpec with_input_free_settings_of(ObservationSpec spec, const ObservationSpec& from);

nlohmann::json to_json(const ObservationSpec& spec);
// Throws std::invalid_argument naming the key for a missing or bad value.
ObservationSpec observation_spec_from_json(const nlohmann::json& json);
// The spec a model file was trained with (its "observation_spec" metadata); throws
// nn::ModelFileError naming `path` when it is missing or bad. The one reader of it: the
// policy planner, continued training and the checks of both use this.
ObservationSpec observation_spec_of(const nn::SafetensorsFile& model, const std::string& path);

// Throws ObservationSpecError when a model trained with `spec` cannot run episodes on
// `grid` under `episode`: another radar half size, or (paper mode, whose position
// features are fractions of the training chart) another chart size.
void check_compatible(const ObservationSpec& spec, const core::Grid& grid,
                      const core::EpisodeConfig& episode);

// Writes spec.input_dim() floats to out. Stateless modes only (paper, egocentric):
// mode belief needs an ObservationEncoder.
void encode_observation(const ObservationSpec& spec, const core::Observation& obs, float* out);

// The encoder of one running episode: stateless modes pass through to
// encode_observation(); mode belief keeps the episode's belief map (and, guided, its
// D* Lite route) and updates it from every observation it encodes, so training and
// the planner build memory the same way.
class ObservationEncoder {
 public:
  explicit ObservationEncoder(const ObservationSpec& spec);
  ObservationEncoder(const ObservationEncoder&);
  ObservationEncoder& operator=(const ObservationEncoder&) = delete;
  ObservationEncoder(ObservationEncoder&&) noexcept;
  ~ObservationEncoder();

  // A new episode: `believed` is what is known before the first scan (it must outlive
  // the episode).
  void begin_episode(const core::Grid& believed, const core::MotionRules& rules, core::Cell start,
                     core::Cell goal);
  // Writes spec.input_dim() floats; in mode belief, first adds obs to the memory.
  void encode(const core::Observation& obs, float* out);
  // Guided, with route_defer_repricing: the route's repricing for the last observation
  // encoded (planning::BeliefRoute::learn()); the next encode() does it when this is not called.
  void after_action();

  const ObservationSpec& spec() const { return spec_; }
  // Mode belief: the memory (for pictures and tests); null otherwise.
  const core::BeliefMap* belief() const;
  // Mode belief, guided: the D* Lite route from the USV's cell, at most `max_cells` cells
  // after it (for pictures); empty otherwise.
  std::vector<core::Cell> route(int max_cells) const;
  // The route's first move from `from` (the USV's cell), nullopt without a route.
  std::optional<core::Action> route_move(core::Cell from) const;
  // Mode belief, guided: each move's cost to the goal by the route's search (the move's
  // cost plus the search's cost from where it leads; infinity where it cannot be made);
  // nullopt otherwise.
  std::optional<std::array<double, core::kActionCount>> route_move_costs(core::Cell from) const;

 private:
  struct Memory;
  ObservationSpec spec_;
  std::unique_ptr<Memory> memory_;
};

}  // namespace usv::rl
