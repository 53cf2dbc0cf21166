#include "usv/route_export/path_export.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

namespace usv::route_export {

namespace {

nlohmann::json position(const LatLon& p) {
  // 7 decimals of a degree are ~1 cm: enough, and RFC 7946 advises against more.
  const auto round7 = [](double v) { return std::round(v * 1e7) / 1e7; };
  return nlohmann::json::array({round7(p.lon), round7(p.lat)});
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// A path's geometry. RFC 7946 (3.1.9) asks that a line across the antimeridian be cut
// there, so that no segment runs the long way round the Earth in a GIS tool: such a path
// becomes a MultiLineString whose parts meet at +-180, the latitude interpolated there.
nlohmann::json line_geometry(const std::vector<LatLon>& points) {
  std::vector<std::vector<LatLon>> parts(1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0 && std::abs(points[i].lon - points[i - 1].lon) > 180.0) {
      const LatLon a = points[i - 1], b = points[i];
      const double edge = a.lon > 0 ? 180.0 : -180.0;                       // the side a is on
      const double b_lon = b.lon + (a.lon > 0 ? 360.0 : -360.0);             // b beyond it
      const double t = (edge - a.lon) / (b_lon - a.lon);
      const double lat = a.lat + t * (b.lat - a.lat);
      parts.back().push_back({lat, edge});
      parts.push_back({{lat, -edge}});
    }
    parts.back().push_back(points[i]);
  }
  const auto line = [](const std::vector<LatLon>& part) {
    nlohmann::json coords = nlohmann::json::array();
    for (const auto& p : part) coords.push_back(position(p));
    return coords;
  };
  if (parts.size() == 1) return {{"type", "LineString"}, {"coordinates", line(parts.front())}};
  nlohmann::json lines = nlohmann::json::array();
  for (const auto& part : parts) lines.push_back(line(part));
  return {{"type", "MultiLineString"}, {"coordinates", lines}};
}

}  // namespace

std::vector<core::Cell> turning_points(const std::vector<core::Cell>& path) {
  std::vector<core::Cell> out;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (i == 0 || i + 1 == path.size()) {
      if (out.empty() || out.back() != path[i]) out.push_back(path[i]);
      continue;
    }
    const int dx0 = path[i].x - path[i - 1].x, dy0 = path[i].y - path[i - 1].y;
    const int dx1 = path[i + 1].x - path[i].x, dy1 = path[i + 1].y - path[i].y;
    if (dx0 != dx1 || dy0 != dy1) out.push_back(path[i]);
  }
  return out;
}

std::string geojson_text(const eval::EvalReport& report, const GeoReference& geo) {
  nlohmann::json features = nlohmann::json::array();
  for (const auto& e : report.episodes) {
    const auto points = geo.cell_centres(e.path.empty() ? std::vector<core::Cell>{e.start} : e.path);
    nlohmann::json geometry;
    if (points.size() >= 2) {
      geometry = line_geometry(points);
    } else {
      geometry = {{"type", "Point"}, {"coordinates", position(points.front())}};  // a path that never moved
    }
    nlohmann::json properties = {{"episode", e.index},
                                 {"outcome", core::outcome_name(e.outcome)},
                                 {"steps", e.steps},
                                 {"path_length_m", e.path_length_m},
                                 {"optimal_length_m", e.optimal_length_m},
                                 {"start", position(geo.cell_centre(e.start))},
                                 {"goal", position(geo.cell_centre(e.goal))}};
    if (!e.vessel.empty()) properties["vessel"] = e.vessel;  // a fleet's logger
    features.push_back({{"type", "Feature"}, {"properties", properties}, {"geometry", geometry}});
  }
  const nlohmann::json doc = {{"type", "FeatureCollection"},
                              {"name", report.chart + " " + report.planner},
                              {"properties", {{"chart", report.chart}, {"planner", report.planner},
                                              {"knowledge", report.knowledge}, {"seed", report.seed}}},
                              {"features", features}};
  return doc.dump(1) + "\n";
}

std::string gpx_text(const eval::EvalReport& report, const GeoReference& geo) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<gpx version=\"1.1\" creator=\"usv-planning\" xmlns=\"http://www.topografix.com/GPX/1/1\" "
         "xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:schemaLocation=\"http://www.topografix.com/GPX/1/1 http://www.topografix.com/GPX/1/1/gpx.xsd\">\n"
      << "  <metadata><name>" << xml_escape(report.chart + " " + report.planner) << "</name>"
      << "<desc>" << xml_escape("usv-planning: planner " + report.planner + ", chart " + report.chart + ", knowledge " +
                                report.knowledge + ", seed " + std::to_string(report.seed))
      << "</desc></metadata>\n";
  char buf[96];
  for (const auto& e : report.episodes) {
    // A fleet's logger has one episode 3 per vessel: the vessel names it apart.
    const std::string label = (e.vessel.empty() ? "" : xml_escape(e.vessel) + " ") + "episode " + std::to_string(e.index);
    const std::string point = (e.vessel.empty() ? "" : xml_escape(e.vessel.substr(e.vessel.rfind('/') + 1)) + "-") + "E" +
                              std::to_string(e.index);
    out << "  <rte>\n    <name>" << label << "</name>\n"
        << "    <desc>" << core::outcome_name(e.outcome) << " after " << e.steps << " steps, ";
    std::snprintf(buf, sizeof buf, "%.0f m", e.path_length_m);
    out << buf << "</desc>\n    <number>" << e.index << "</number>\n";
    const auto cells = turning_points(e.path.empty() ? std::vector<core::Cell>{e.start} : e.path);
    const auto points = geo.cell_centres(cells);
    for (std::size_t i = 0; i < points.size(); ++i) {
      std::snprintf(buf, sizeof buf, "    <rtept lat=\"%.7f\" lon=\"%.7f\"><name>", points[i].lat, points[i].lon);
      out << buf << point << "-" << i << "</name></rtept>\n";
    }
    out << "  </rte>\n";
  }
  out << "</gpx>\n";
  return out.str();
}

void write_geojson(const eval::EvalReport& report, const GeoReference& geo, const std::filesystem::path& out) {
  eval::write_text_file(out, geojson_text(report, geo));
}

void write_gpx(const eval::EvalReport& report, const GeoReference& geo, const std::filesystem::path& out) {
  eval::write_text_file(out, gpx_text(report, geo));
}

}  // namespace usv::route_export
