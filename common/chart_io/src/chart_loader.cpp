#include "usv/chart_io/chart_loader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <sstream>
#include <utility>

#include "usv/config/config_node.hpp"

namespace usv::chart_io {

std::int8_t occupancy_from_shade(double shade, double alpha, const ChartMetadata& m) {
  if (m.mode == MapMode::kRaw) {
    const int v = static_cast<int>(std::lround(shade));
    return v >= 0 && v <= 100 ? static_cast<std::int8_t>(v) : core::kUnknown;
  }
  const double p = m.negate ? shade / 255.0 : (255.0 - shade) / 255.0;
  if (p > m.occupied_thresh) return core::kOccupied;
  if (p < m.free_thresh) return core::kFree;
  if (m.mode == MapMode::kScale && alpha >= 1.0) {
    const double scaled = 99.0 * (p - m.free_thresh) / (m.occupied_thresh - m.free_thresh);
    return static_cast<std::int8_t>(std::lround(scaled));
  }
  return core::kUnknown;
}

namespace {

// What a chart may ask for; beyond it load_chart throws ChartError before decoding (the image
// file's size, and for PNG and PNM the size in the header; other formats are checked after
// decoding, within OpenCV's own limit of 2^30 pixels). The shipped charts are below 1 MB and
// 1 M cells.
constexpr std::uintmax_t kMaxChartImageBytes = std::uintmax_t{256} << 20;

// Width and height from a PNG or PNM header, read without decoding, so that a small file that
// claims a huge image is refused before OpenCV allocates it. nullopt for other formats.
std::optional<std::pair<long long, long long>> header_dimensions(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[64] = {};
  in.read(head, sizeof(head));
  const std::streamsize n = in.gcount();
  const auto* u = reinterpret_cast<const unsigned char*>(head);
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (n >= 24 && std::equal(kPng, kPng + 8, u)) {
    auto be32 = [u](int at) {
      return (static_cast<long long>(u[at]) << 24) | (u[at + 1] << 16) | (u[at + 2] << 8) | u[at + 3];
    };
    return std::make_pair(be32(16), be32(20));  // IHDR width, height
  }
  if (n >= 2 && head[0] == 'P' && head[1] >= '1' && head[1] <= '6') {
    long long values[2] = {0, 0};
    std::streamsize i = 2;
    for (long long& v : values) {
      for (;;) {  // whitespace and # comments
        while (i < n && std::isspace(u[i])) ++i;
        if (i < n && head[i] == '#') {
          while (i < n && head[i] != '\n') ++i;
          continue;
        }
        break;
      }
      if (i >= n || !std::isdigit(u[i])) return std::nullopt;  // let OpenCV judge it
      while (i < n && std::isdigit(u[i]) && v <= kMaxChartCells) v = v * 10 + (head[i++] - '0');
    }
    return std::make_pair(values[0], values[1]);
  }
  return std::nullopt;
}

void check_cells(const ChartMetadata& m, long long width, long long height) {
  if (width > kMaxChartCells || height > kMaxChartCells || width * height > kMaxChartCells) {
    throw ChartError(m.yaml_path + ": image: " + m.image_path + " is " + std::to_string(width) +
                     "x" + std::to_string(height) + " pixels, more than the limit of " +
                     std::to_string(kMaxChartCells) + " cells");
  }
}

ChartMetadata read_metadata(const std::filesystem::path& yaml_path) {
  const auto doc = config::ConfigNode::load_file(yaml_path);
  if (!doc.is_map()) doc.fail("", "a chart YAML must be a mapping with image, resolution, origin, ...");
  ChartMetadata m;
  m.yaml_path = yaml_path.string();
  const auto image = doc.required<std::string>("image");
  if (image.empty()) doc.fail("image", "must name an image file");
  m.image_path = doc.resolve_path(image).string();
  m.resolution = doc.required<double>("resolution");
  // A millimetre to a thousand kilometres a cell: outside that no radar, move or scale bar is
  // meaningful (1e-300 was read, printed as 0.000000, and every radar window overflowed).
  if (!(m.resolution >= kMinResolutionM && m.resolution <= kMaxResolutionM)) {
    std::ostringstream got;
    got << m.resolution;
    doc.fail("resolution", "expected metres per cell from 0.001 to 1e+06, got " + got.str());
  }
  const auto origin = doc.required<std::vector<double>>("origin");
  if (origin.size() != 3) {
    doc.fail("origin", "expected [x, y, yaw] (3 numbers), got " + std::to_string(origin.size()));
  }
  m.origin_x = origin[0];
  m.origin_y = origin[1];
  m.origin_yaw = origin[2];
  const int negate = doc.required<int>("negate");
  if (negate != 0 && negate != 1) doc.fail("negate", "expected 0 or 1, got " + std::to_string(negate));
  m.negate = negate == 1;
  m.occupied_thresh = doc.required<double>("occupied_thresh");
  m.free_thresh = doc.required<double>("free_thresh");
  if (m.occupied_thresh < 0.0 || m.occupied_thresh > 1.0) {
    doc.fail("occupied_thresh", "expected a number in [0, 1], got " + std::to_string(m.occupied_thresh));
  }
  if (m.free_thresh < 0.0 || m.free_thresh > 1.0) {
    doc.fail("free_thresh", "expected a number in [0, 1], got " + std::to_string(m.free_thresh));
  }
  if (m.free_thresh >= m.occupied_thresh) {
    doc.fail("free_thresh", "must be below occupied_thresh (" + std::to_string(m.occupied_thresh) +
                                "), got " + std::to_string(m.free_thresh));
  }
  const auto mode = doc.optional<std::string>("mode", "trinary");
  if (mode == "trinary") m.mode = MapMode::kTrinary;
  else if (mode == "scale") m.mode = MapMode::kScale;
  else if (mode == "raw") m.mode = MapMode::kRaw;
  else doc.fail("mode", "expected trinary, scale or raw, got \"" + mode + "\"");
  return m;
}

}  // namespace

Chart load_chart(const std::filesystem::path& yaml_path) {
  Chart chart;
  chart.metadata = read_metadata(yaml_path);
  chart.name = yaml_path.stem().string();
  const ChartMetadata& m = chart.metadata;

  // The error_code overloads: a path the file system refuses (a name over NAME_MAX, a folder
  // without search permission) would otherwise escape as filesystem_error, naming no chart.
  std::error_code ec;
  const bool image_exists = std::filesystem::exists(m.image_path, ec);
  if (ec) {
    throw ChartError(m.yaml_path + ": image: " + m.image_path +
                     " cannot be looked up: " + ec.message());
  }
  if (!image_exists) {
    throw ChartError(m.yaml_path + ": image: file " + m.image_path + " does not exist");
  }
  // A FIFO or a device (/dev/zero) would block or never end: only regular files are read.
  if (!std::filesystem::is_regular_file(m.image_path, ec)) {
    throw ChartError(m.yaml_path + ": image: " + m.image_path + " is not a regular file");
  }
  const std::uintmax_t bytes = std::filesystem::file_size(m.image_path, ec);
  if (ec || bytes > kMaxChartImageBytes) {
    throw ChartError(m.yaml_path + ": image: " + m.image_path + " has " +
                     (ec ? std::string("an unknown size") : std::to_string(bytes) + " bytes") +
                     ", more than the limit of " + std::to_string(kMaxChartImageBytes));
  }
  if (const auto dims = header_dimensions(m.image_path)) check_cells(m, dims->first, dims->second);
  cv::Mat image;
  try {
    image = cv::imread(m.image_path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw ChartError(m.yaml_path + ": image: " + m.image_path + " cannot be decoded: " + e.what());
  }
  if (image.empty()) {
    throw ChartError(m.yaml_path + ": image: " + m.image_path +
                     " is not an image OpenCV can read (PNG, PGM, BMP, TIFF, ...)");
  }
  if (image.dims != 2 || image.rows <= 0 || image.cols <= 0) {
    throw ChartError(m.yaml_path + ": image: " + m.image_path + " has no pixels");
  }
  check_cells(m, image.cols, image.rows);
  // Work in 8-bit: 16-bit images scale down, as map_server's loader sees them.
  cv::Mat img8;
  if (image.depth() == CV_8U) img8 = image;
  else if (image.depth() == CV_16U) image.convertTo(img8, CV_8U, 1.0 / 257.0);
  else {
    throw ChartError(m.yaml_path + ": image: " + m.image_path +
                     " has an unsupported pixel depth (expected 8- or 16-bit)");
  }

  const int width = img8.cols;
  const int height = img8.rows;
  const int channels = img8.channels();
  std::vector<std::int8_t> occupancy(static_cast<std::size_t>(width) * height);
  for (int row = 0; row < height; ++row) {
    const std::uint8_t* px = img8.ptr<std::uint8_t>(row);
    const int y = height - 1 - row;  // image row 0 is the northern edge
    for (int x = 0; x < width; ++x) {
      const std::uint8_t* p = px + static_cast<std::ptrdiff_t>(x) * channels;
      double shade;
      double alpha = 1.0;
      if (channels == 1) shade = p[0];
      else if (channels == 2) { shade = p[0]; alpha = p[1] / 255.0; }
      else {
        shade = (p[0] + p[1] + p[2]) / 3.0;
        if (channels == 4) alpha = p[3] / 255.0;
      }
      occupancy[static_cast<std::size_t>(y) * width + x] = occupancy_from_shade(shade, alpha, m);
    }
  }
  chart.grid = core::Grid(width, height, m.resolution, std::move(occupancy), m.origin_x, m.origin_y);
  if (chart.grid.water_cell_count() == 0) {
    throw ChartError(m.yaml_path + ": the chart has no water cells (" + std::to_string(width) + "x" +
                     std::to_string(height) +
                     " cells, all land or unknown): check the image and negate");
  }
  return chart;
}

}  // namespace usv::chart_io
