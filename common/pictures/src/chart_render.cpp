#include "usv/pictures/chart_render.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "chart_draw.hpp"
#include "usv/geo/geo_reference.hpp"

namespace usv::pictures {

namespace {
// A palette that stays distinguishable on white water and sand-coloured land.
const cv::Scalar kPalette[] = {
    {180, 119, 31}, {14, 127, 255}, {44, 160, 44}, {189, 103, 148}, {75, 86, 140},
    {194, 119, 227}, {34, 189, 188}, {207, 190, 23}, {40, 39, 214}, {127, 127, 127}};

using draw::centre_px;
using draw::kFont;
using draw::kText;
using draw::nice_below;

void draw_legend(cv::Mat& chart, const std::vector<DrawnPath>& paths) {
  if (paths.empty()) return;
  std::map<std::string, int> counts;
  for (const auto& p : paths) {
    if (!p.outcome.empty()) ++counts[p.outcome];
  }
  // A row is a path line (outcome colour, with the count) or a marker; only what is drawn.
  struct Row {
    std::string label, marker;  // marker: "", "start", "goal" or "end:" and an outcome
    cv::Scalar line;
  };
  std::vector<Row> rows;
  for (const char* name : draw::kOutcomes) {
    if (counts.count(name)) rows.push_back({std::string(name) + " (" + std::to_string(counts[name]) + ")", "", draw::outcome_colour(name)});
  }
  rows.push_back({"start", "start", {}});
  rows.push_back({"goal", "goal", {}});
  bool any_failed_without_outcome = false;
  for (const auto& p : paths) any_failed_without_outcome |= p.outcome.empty() && !p.reached_goal;
  for (const char* name : draw::kOutcomes) {
    if (counts.count(name)) rows.push_back({"end: " + draw::end_label(name), std::string("end:") + name, {}});
  }
  if (any_failed_without_outcome) rows.push_back({"end of a failed path", "end:collision", {}});
  const int line_h = 20, width = 200;
  const int height = line_h * static_cast<int>(rows.size()) + 10;
  const cv::Rect box(chart.cols - width - 6, 6, width, height);
  cv::rectangle(chart, box, cv::Scalar(255, 255, 255), cv::FILLED);
  cv::rectangle(chart, box, cv::Scalar(180, 180, 180), 1);
  int y = box.y + line_h;
  for (const auto& row : rows) {
    const cv::Point at(box.x + 19, y - 5);
    if (row.marker.empty()) cv::line(chart, {box.x + 8, y - 5}, {box.x + 30, y - 5}, row.line, 3, cv::LINE_AA);
    else if (row.marker == "start") draw::draw_start(chart, at, 4);
    else if (row.marker == "goal") draw::draw_goal(chart, at, 4);
    else if (row.marker == "end:goal") {
      draw::draw_goal(chart, at, 3);
      draw::draw_end(chart, at, 1, "goal");
    } else {
      draw::draw_end(chart, at, 4, row.marker.substr(4));
    }
    cv::putText(chart, row.label, {box.x + 38, y}, kFont, 0.42, kText, 1, cv::LINE_AA);
    y += line_h;
  }
}

// A tick label in degrees with the hemisphere, as many decimals as the step needs. A chart
// across the antimeridian has longitudes past 180 east: 180.5 is labelled 179.5W.
std::string degree_label(double v, double step, bool is_longitude) {
  char buf[40];
  if (is_longitude && v > 180.0 + 1e-9) v -= 360.0;
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  std::snprintf(buf, sizeof buf, "%.*f%s", decimals, std::abs(v),
                is_longitude ? (v < 0 ? "W" : "E") : (v < 0 ? "S" : "N"));
  return buf;
}

// Where the meridian `lon` crosses the southern edge, and the parallel `lat` the western
// edge, in cells from the south-west corner. On a degree grid these are straight scalings;
// on a UTM grid meridians and parallels are tilted against the grid (meridian convergence),
// so the crossing is found by Newton steps on the projection: the edge's latitude (or
// longitude) is corrected until the point lies on the edge, which takes two or three steps.
double meridian_on_south_edge(const geo::GeoReference& ref, double lon, double resolution_m) {
  double lat = ref.bounds().south;
  for (int step = 0; step < 6; ++step) {
    const auto [gx, gy] = ref.grid_position({lat, lon});
    if (std::abs(gy) < 1e-6) return gx;
    lat -= gy * resolution_m / 111195.0;  // cells to degrees of latitude, near enough to converge
  }
  return ref.grid_position({lat, lon}).first;
}
double parallel_on_west_edge(const geo::GeoReference& ref, double lat, double resolution_m) {
  double lon = ref.bounds().west;
  const double metres_per_degree = 111195.0 * std::max(0.05, std::cos(lat * M_PI / 180.0));
  for (int step = 0; step < 6; ++step) {
    const auto [gx, gy] = ref.grid_position({lat, lon});
    if (std::abs(gx) < 1e-6) return gy;
    lon -= gx * resolution_m / metres_per_degree;
  }
  return ref.grid_position({lat, lon}).second;
}

// Longitude ticks along the bottom margin and latitude ticks along the left one, on degree
// and UTM grids alike: a chartplotter user reads positions in degrees whatever the grid.
void draw_edge_ticks(cv::Mat& img, cv::Rect chart, const chart_io::GeoBounds& geo, double resolution_m) {
  const geo::GeoReference ref(geo, resolution_m, "the chart");
  const double xs = nice_below((geo.east - geo.west) / 3.0), ys = nice_below((geo.north - geo.south) / 3.0);
  const double px_per_cell_x = static_cast<double>(chart.width) / geo.width;
  const double px_per_cell_y = static_cast<double>(chart.height) / geo.height;
  for (double v = std::ceil(geo.west / xs) * xs; v <= geo.east + 1e-12; v += xs) {
    const double cells = meridian_on_south_edge(ref, v, resolution_m);
    if (cells < 0 || cells > geo.width) continue;
    const int px = chart.x + static_cast<int>(std::lround(cells * px_per_cell_x));
    cv::line(img, {px, chart.y + chart.height}, {px, chart.y + chart.height + 5}, kText, 1);
    const auto t = degree_label(v, xs, true);
    cv::putText(img, t, {px - 4 * static_cast<int>(t.size()), chart.y + chart.height + 20}, kFont, 0.4, kText, 1,
                cv::LINE_AA);
  }
  for (double v = std::ceil(geo.south / ys) * ys; v <= geo.north + 1e-12; v += ys) {
    const double cells = parallel_on_west_edge(ref, v, resolution_m);
    if (cells < 0 || cells > geo.height) continue;
    const int py = chart.y + chart.height - static_cast<int>(std::lround(cells * px_per_cell_y));
    cv::line(img, {chart.x - 5, py}, {chart.x, py}, kText, 1);
    const auto t = degree_label(v, ys, false);
    // A parallel on the chart's top edge: its label below the title line, not on it.
    cv::putText(img, t, {2, std::max(py + 4, chart.y + 10)}, kFont, 0.4, kText, 1, cv::LINE_AA);
  }
}

}  // namespace

int fitting_pixels_per_cell(int width, int height, int preferred, long long max_pixels) {
  const double cells = static_cast<double>(width) * static_cast<double>(height);
  const int fits = static_cast<int>(
      std::floor(std::sqrt(static_cast<double>(max_pixels) / std::max(1.0, cells))));
  return std::max(1, std::min(preferred, fits));
}

std::string picture_size_problem(int width, int height, int pixels_per_cell, long long max_pixels) {
  const double w = static_cast<double>(width) * pixels_per_cell,
               h = static_cast<double>(height) * pixels_per_cell;
  if (w * h <= static_cast<double>(max_pixels)) return "";
  char text[240];
  std::snprintf(
      text, sizeof text,
      "%d pixels a cell draws the %d x %d cells in %.0f x %.0f pixels; a picture has at most %lld: "
      "%d a cell at most",
      pixels_per_cell, width, height, w, h, max_pixels,
      fitting_pixels_per_cell(width, height, pixels_per_cell, max_pixels));
  return text;
}

void render_chart_png(const core::Grid& grid, const std::vector<DrawnPath>& paths,
                      const std::filesystem::path& out, const RenderOptions& options) {
  const int ppc = options.pixels_per_cell > 0
                      ? options.pixels_per_cell
                      : fitting_pixels_per_cell(grid.width(), grid.height(), 6);
  if (const auto problem = picture_size_problem(grid.width(), grid.height(), ppc); !problem.empty())
    throw std::invalid_argument("pixels per cell: " + problem);
  const int title_h = options.title.empty() ? 0 : 24;
  const int left = options.geo ? 78 : 0, bottom = options.geo ? 28 : 0;
  const cv::Rect chart_rect(left, title_h, grid.width() * ppc, grid.height() * ppc);
  cv::Mat img(chart_rect.height + title_h + bottom, chart_rect.width + left + (options.geo ? 30 : 0), CV_8UC3,
              cv::Scalar(255, 255, 255));
  cv::Mat chart = img(chart_rect);
  draw::draw_cells(chart, grid, ppc);
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const auto& p = paths[i];
    if (p.cells.empty()) continue;
    const cv::Scalar colour = p.outcome.empty() ? kPalette[i % (sizeof(kPalette) / sizeof(kPalette[0]))]
                                                : draw::outcome_colour(p.outcome);
    for (std::size_t k = 1; k < p.cells.size(); ++k) {
      cv::line(chart, centre_px(p.cells[k - 1], grid.height(), ppc),
               centre_px(p.cells[k], grid.height(), ppc), colour, std::max(1, ppc / 3), cv::LINE_AA);
    }
  }
  // Markers over every path, so no path hides another's start or goal; the ends last.
  const int r = std::max(3, ppc / 2 + 1);
  for (const auto& p : paths) {
    if (p.cells.empty()) continue;
    draw::draw_start(chart, centre_px(p.cells.front(), grid.height(), ppc), r);
    draw::draw_goal(chart, centre_px(p.goal, grid.height(), ppc), r);
  }
  for (const auto& p : paths) {
    if (p.cells.empty()) continue;
    const std::string outcome = !p.outcome.empty() ? p.outcome : p.reached_goal ? "goal" : "collision";
    draw::draw_end(chart, centre_px(p.cells.back(), grid.height(), ppc), r, outcome);
  }
  draw_legend(chart, paths);
  if (grid.resolution() > 0 && chart.cols >= 60) draw::draw_scale_bar(chart, grid.resolution() / ppc);
  if (options.geo) draw_edge_ticks(img, chart_rect, *options.geo, grid.resolution());
  if (title_h > 0) {
    cv::putText(img, options.title, cv::Point(6, 17), kFont, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  std::error_code ec;
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path(), ec);
  bool ok = false;
  try {
    ok = cv::imwrite(out.string(), img);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw std::runtime_error("cannot write PNG " + out.string());
}

}  // namespace usv::pictures
