#pragma once
// No-go zones: traffic separation schemes, anchorages, restricted areas, given in a
// scenario as polygons and burnt into the chart as land before make_world, so the TRUE
// chart the simulator moves on has them (and the believed chart, which starts from the
// same grid). A cell is in a zone when its centre is (even-odd rule), as usv chart make
// and import decide land.
//
//   no_go_zones:
//     - name: TSS inbound lane                  # optional, names the zone in messages
//       polygon: [{lat: 29.85, lon: 122.15}, {lat: 29.86, lon: 122.17}, {lat: 29.84, lon: 122.18}]
//     - polygon: [[1000, 500], [2500, 500], [2500, 1800]]   # metres in the chart frame
//
// Lat/lon vertices need a chart with a geo block; metres are the map frame of the chart
// YAML (origin + cell * resolution, as core::Grid::centre_x/y).
#include <string>
#include <utility>
#include <vector>

#include "usv/config/config_node.hpp"
#include "usv/core/grid.hpp"

namespace usv::scenario {

struct NoGoZone {
  std::string key;  // "no_go_zones[1]", or with its name: "no_go_zones[1] (TSS inbound lane)"
  bool lat_lon = false;
  std::vector<std::pair<double, double>> vertices;  // (lat, lon) degrees, or (x, y) metres
};

// Reads the no_go_zones list. ConfigError naming the zone for a polygon of fewer than 3
// vertices, a vertex that is neither {lat, lon} nor [x, y], latitudes/longitudes out of
// range, or lat/lon and metres mixed in one polygon.
std::vector<NoGoZone> read_no_go_zones(const config::ConfigNode& node);

// `chart` with every cell inside a zone set to kOccupied. `chart_yaml` gives lat/lon zones
// their place (its geo block) and names the chart in errors; `where` (the scenario file)
// starts every message. Throws std::runtime_error for lat/lon zones on a chart without a
// geo block, and for a zone that holds no cell centre of the chart (off it, or thinner
// than a cell).
core::Grid burn_no_go_zones(const core::Grid& chart, const std::vector<NoGoZone>& zones,
                            const std::string& chart_yaml, const std::string& where);

}  // namespace usv::scenario
