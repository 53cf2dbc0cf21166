#pragma once
// Procedural archipelagos: training charts with unlimited variety. Seeded value noise
// thresholded into islands, then narrow channels carved through land, U-shaped bays
// (dead ends whose back wall hides what lies behind it), single-cell rocks, and a clean-up
// that leaves one navigable body of water. Only integer arithmetic and IEEE + - * / on
// doubles (no libm, no <random> distributions), so the same config and seed give the same
// grid, byte for byte, on every standard library.
#include <cstdint>

#include "usv/config/config_node.hpp"
#include "usv/core/grid.hpp"

namespace usv::archipelago {

struct ArchipelagoConfig {
  int width = 140, height = 110;  // cells
  double resolution_m = 250.0;    // metres per cell
  double land_share = 0.30;       // target share of land cells, in [0, 0.8] (met within ~0.02)
  double feature_cells = 12.0;    // typical island size (noise wavelength), cells, 2..longest side
  int channels = 3;               // narrow channels (1-2 cells wide) carved through land
  int bays = 4;                   // U-shaped bays / dead ends: a land horseshoe opening towards open water
  int rocks = 20;                 // single-cell obstacles in open water
  bool land_border = false;       // a mainland coast along one edge, the edge chosen by the seed
};

// What the generator placed: fewer channels, bays or rocks than asked for when the
// chart has no room for them (a channel needs land to cut through, a bay open water).
struct ArchipelagoStats {
  int channels = 0;
  int bays = 0;
  int rocks = 0;
  double land_share = 0.0;     // land cells / all cells
  int filled_pockets = 0;      // isolated water bodies turned into land
  int joined_pockets = 0;      // larger water bodies joined to the main one by a cut
};

// Throws std::invalid_argument naming the field, its value and what was expected for a
// non-positive size or resolution, a grid over 4 million cells, land_share outside
// [0, 0.8], feature_cells below 2 or above the chart's longest side, or a count of
// channels, bays or rocks outside 0..10000.
void validate(const ArchipelagoConfig& config);

// An archipelago chart (kFree water, kOccupied land, origin 0, 0). Every water cell lies in
// one component under the no-corner-cutting rule, so any two water cells are connected.
// Same config and seed: the same grid; other seeds: other charts. Throws as validate().
core::Grid make_archipelago(const ArchipelagoConfig& config, std::uint64_t seed,
                            ArchipelagoStats* stats = nullptr);

// Reads the keys of ArchipelagoConfig (width, height, resolution_m, land_share,
// feature_cells, channels, bays, rocks, land_border) from a mapping; every key is optional
// (default as above), an unknown key or a bad value is a config::ConfigError naming the
// file, the key and the value.
ArchipelagoConfig read_archipelago_config(const config::ConfigNode& node);

}  // namespace usv::archipelago
