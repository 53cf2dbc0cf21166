#include "usv/graph/nav_sat_fix.hpp"

namespace usv::graph {

sensor_msgs::msg::NavSatFix nav_sat_fix(const geo::GeoReference& geo, core::Cell cell,
                                        double resolution_m) {
  const geo::LatLon at = geo.cell_centre(cell);
  sensor_msgs::msg::NavSatFix fix;
  fix.status().status(sensor_msgs::msg::NavSatStatus_Constants::STATUS_FIX);
  fix.status().service(sensor_msgs::msg::NavSatStatus_Constants::SERVICE_GPS);
  fix.latitude(at.lat);
  fix.longitude(at.lon);
  fix.altitude(0.0);
  const double variance = resolution_m * resolution_m / 12.0;
  fix.position_covariance({variance, 0, 0, 0, variance, 0, 0, 0, 0});
  fix.position_covariance_type(
      sensor_msgs::msg::NavSatFix_Constants::COVARIANCE_TYPE_DIAGONAL_KNOWN);
  return fix;
}

}  // namespace usv::graph
