#pragma once
// What the planner knows. The simulator always moves the USV on the TRUE chart; planners
// plan on a BELIEVED chart, which may be outdated or incomplete. make_world() builds both
// from the chart file as loaded, by a knowledge mode:
//
//   known    truth = believed = the chart (one shared grid).
//   partial  truth = the chart plus uncharted rocks; believed = the chart with the
//            perturbations below applied. All perturbations off: both equal the chart.
//   unknown  truth = the chart; believed has its geometry (size, resolution, origin) and
//            every cell kUnknown.
//
// Cells, as in core/grid.hpp: water = known and below kWaterBelow; land = known and not
// water; unknown = negative. Unknown and off-chart cells are never land nor water here.
//
// Partial mode, in this order (each count 0 = off; each step draws from its own stream
// mix_seed(seed, k), so turning one perturbation up never moves another's blobs):
//
//   1. uncharted_rocks (truth, stream 1): N rocks added to the truth, absent from the
//      believed chart. A rock has s cells, s uniform in 1..rock_max_cells: a seed cell drawn
//      uniformly from the chart's water, grown by adding uniformly drawn 4-neighbours of
//      the rock. It is kept only when all its cells and its ring (the cells 8-adjacent to
//      it, not in it) are on the chart and water on the truth so far, and the ring is
//      4-connected. Then every path through or past the rock can go round it on the ring
//      (straight moves), under either corner rule: the truth has the chart's water
//      components, and every two water cells connected on the chart stay connected.
//      At most 200 N + 1000 draws; fewer rocks fitting is an error.
//   2. uncharted_islands (believed, stream 2): islands are the 8-connected components of
//      the chart's land that touch no chart edge and have at most max_island_cells cells.
//      N of them, drawn without replacement, become water (kFree) on the believed chart:
//      they are real, the chart does not show them. Fewer islands than N is an error.
//   3. coastline_shift_cells k (believed, no randomness): k > 0 dilates the believed land:
//      every water cell within Chebyshev distance k (the 8-neighbourhood, k times) of a
//      land cell becomes kOccupied. k < 0 erodes it: every land cell within distance |k|
//      of a water cell becomes kFree. Unknown cells stay as they are.
//   4. phantom_land (believed, stream 3): N discs of charted land that is not there. A
//      centre is drawn uniformly from the cells that are water on both the truth and the
//      believed chart (after step 3); every cell with dx^2 + dy^2 <= phantom_radius_cells^2
//      from it that is water on both becomes kOccupied on the believed chart.
//   5. unknown_regions (believed, stream 4): N discs, centres drawn uniformly from the
//      truth's water, radius unknown_radius_cells (same disc rule); every cell of a disc
//      becomes kUnknown on the believed chart.
//
// A step that leaves no water on the truth or on the believed chart is an error naming
// its key. The same chart and config give byte-identical grids on every standard library
// (core::Rng, no std:: distributions).
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "usv/core/grid.hpp"

namespace usv::knowledge {

enum class KnowledgeMode { kKnown, kPartial, kUnknown };

// "known" | "partial" | "unknown".
const char* to_string(KnowledgeMode mode);
// Throws KnowledgeError (key "mode") listing the known modes.
KnowledgeMode parse_knowledge_mode(const std::string& name);

// Rocks are small by definition; the bound also keeps placement cheap.
constexpr int kMaxRockCells = 50;
// Each disc, island and rock is drawn one at a time (rocks with up to 200 tries each), so a
// count is also a running time; more than this many of one kind is a typo, not an outdated
// chart (2e9 phantom discs ran on for minutes).
constexpr int kMaxPerturbationCount = 10'000;

struct Perturbations {
  int phantom_land = 0;           // discs of believed land over true water
  int phantom_radius_cells = 2;   // >= 0 (0: one cell)
  int uncharted_islands = 0;      // small true islands left off the believed chart
  int max_island_cells = 60;      // >= 1: what counts as a small island
  int uncharted_rocks = 0;        // rocks in open water on the truth, not on the believed chart
  int rock_max_cells = 3;         // 1..kMaxRockCells
  int coastline_shift_cells = 0;  // > 0 dilates the believed land, < 0 erodes it
  int unknown_regions = 0;        // discs of kUnknown on the believed chart
  int unknown_radius_cells = 8;   // >= 0
};

// The perturbation keys, as the YAML block names them (same names as the fields).
std::vector<std::string> perturbation_keys();

struct KnowledgeConfig {
  KnowledgeMode mode = KnowledgeMode::kKnown;
  std::uint64_t seed = 1;  // partial mode: seeds every perturbation
  Perturbations perturbations;
};

// A bad knowledge setting, or one that does not fit the chart. key() is the setting's
// name ("mode", "phantom_land", ...); what() is "knowledge.KEY: MESSAGE".
class KnowledgeError : public std::invalid_argument {
 public:
  KnowledgeError(const std::string& key, const std::string& message);
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }

 private:
  std::string key_;
  std::string message_;
};

// Checks what can be checked without a chart: counts and radii >= 0, max_island_cells >= 1,
// rock_max_cells in 1..kMaxRockCells, and no perturbation outside partial mode (the
// radii and sizes may keep their defaults). Throws KnowledgeError.
void validate(const KnowledgeConfig& config);

struct World {
  std::shared_ptr<const core::Grid> truth;     // where the USV really moves
  std::shared_ptr<const core::Grid> believed;  // what the planners are given
};

// Throws KnowledgeError (validate(), too few rocks or islands, no water left) and
// std::invalid_argument for a null chart or one without water.
World make_world(std::shared_ptr<const core::Grid> chart, const KnowledgeConfig& config);
// The same, for a caller that knows where the settings came from: every error becomes a
// std::runtime_error "WHERE: knowledge.KEY: ... (chart CHART_FILE)", so that a user can find
// the file (a scenario, a suite's mode, a training config) and the chart it failed on.
World make_world(std::shared_ptr<const core::Grid> chart, const KnowledgeConfig& config,
                 const std::string& where, const std::string& chart_file);

// How a cell of the believed chart compares with the truth. A cell unknown on the believed
// chart is kUnknown whatever the truth; a cell unknown on the truth counts as land.
enum class CellKnowledge { kWater, kLand, kPhantomLand, kUnchartedLand, kUnknown };

CellKnowledge classify(const core::Grid& truth, const core::Grid& believed, core::Cell c);

struct CellCounts {
  int water = 0;           // water on both
  int land = 0;            // land on both
  int phantom_land = 0;    // believed land, true water
  int uncharted_land = 0;  // true land, believed water
  int unknown = 0;         // unknown on the believed chart
};

// Throws std::invalid_argument when the two grids differ in size.
CellCounts count_cells(const core::Grid& truth, const core::Grid& believed);

}  // namespace usv::knowledge
