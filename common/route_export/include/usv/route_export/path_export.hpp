#pragma once
// Paths of a `usv eval` run in the files mariners' and GIS tools open:
//   GeoJSON (RFC 7946): a FeatureCollection, one LineString per episode ([lon, lat]
//     positions, every cell centre of the path), its outcome and lengths as properties;
//     a path across the antimeridian is a MultiLineString cut at +-180 (RFC 7946, 3.1.9);
//   GPX 1.1: one route (<rte>) per episode, as OpenCPN and chartplotters import routes,
//     with a route point at the start, the end and every turn (straight runs of cells
//     need no points between).
#include <filesystem>
#include <string>
#include <vector>

#include "usv/eval/episode_record.hpp"
#include "usv/geo/geo_reference.hpp"

namespace usv::route_export {

using geo::GeoReference;
using geo::LatLon;

// The path's start, end and every cell where its direction changes.
std::vector<core::Cell> turning_points(const std::vector<core::Cell>& path);

std::string geojson_text(const eval::EvalReport& report, const GeoReference& geo);
std::string gpx_text(const eval::EvalReport& report, const GeoReference& geo);

// Write atomically (eval::write_text_file); throw std::runtime_error naming the path.
void write_geojson(const eval::EvalReport& report, const GeoReference& geo, const std::filesystem::path& out);
void write_gpx(const eval::EvalReport& report, const GeoReference& geo, const std::filesystem::path& out);

}  // namespace usv::route_export
