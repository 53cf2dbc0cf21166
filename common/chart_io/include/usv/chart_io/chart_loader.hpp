#pragma once
// Loads a chart in the ROS map_server format: a YAML file naming an image (PNG, PGM,
// ...) and how its pixels map to occupancy. Keys, as nav2_map_server reads them:
//   image            path of the image, relative to the YAML file (required)
//   resolution       metres per cell (required, > 0)
//   origin           [x, y, yaw] of the lower-left pixel in the map frame (required)
//   negate           0 or 1: 1 means white is occupied (required)
//   occupied_thresh  p above this is occupied (required, 0..1)
//   free_thresh      p below this is free (required, 0..1, below occupied_thresh)
//   mode             trinary (default), scale or raw
// where p = (255 - shade) / 255 for negate 0 and shade / 255 for negate 1, and
// shade is the pixel's grey value (the mean of its colour channels). Other keys (a
// `geo` block, say) are ignored, as map_server ignores them.
#include <filesystem>
#include <stdexcept>
#include <string>

#include "usv/core/grid.hpp"

namespace usv::chart_io {

enum class MapMode { kTrinary, kScale, kRaw };

struct ChartMetadata {
  std::string yaml_path;
  std::string image_path;
  double resolution = 0.0;
  double origin_x = 0.0;
  double origin_y = 0.0;
  double origin_yaw = 0.0;
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  MapMode mode = MapMode::kTrinary;
};

struct Chart {
  ChartMetadata metadata;
  core::Grid grid;
  std::string name;  // the YAML file's stem, e.g. "zhoushan"
};

// A chart that cannot be used: names the file and what is wrong with it.
class ChartError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws config::ConfigError for a bad key and ChartError for a bad image or a
// chart without water.
// The most cells a chart may have (8192 x 8192): load_chart refuses a larger image before
// decoding it, and the tools that write charts refuse to make one.
constexpr long long kMaxChartCells = 1LL << 26;

// The cell sizes a chart may declare (`resolution`, metres).
constexpr double kMinResolutionM = 0.001, kMaxResolutionM = 1e6;

Chart load_chart(const std::filesystem::path& yaml_path);

// Pixel values to occupancy, as map_server does (exposed for tests).
std::int8_t occupancy_from_shade(double shade, double alpha, const ChartMetadata& m);

}  // namespace usv::chart_io
