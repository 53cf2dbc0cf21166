#pragma once
// The USV's position as a GNSS receiver would report it, for charts with a geo block:
// sensor_msgs/NavSatFix at the cell centre, which Foxglove's Map panel draws on a world map.
#include "sensor_msgs/msg/NavSatFix.h"
#include "usv/core/grid.hpp"
#include "usv/geo/geo_reference.hpp"

namespace usv::graph {

// The fix at `cell`'s centre: status STATUS_FIX (service GPS), altitude 0 (sea level), and a
// known diagonal covariance of resolution²/12 east and north (a position known only to the cell
// is uniform over it), 0 up. The header is left for the caller to stamp.
sensor_msgs::msg::NavSatFix nav_sat_fix(const geo::GeoReference& geo, core::Cell cell,
                                        double resolution_m);

}  // namespace usv::graph
