#include "usv/chart_io/chart_render.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace usv::chart_io {

namespace {
// A palette that stays distinguishable on white water and sand-coloured land.
const cv::Scalar kPalette[] = {
    {180, 119, 31}, {14, 127, 255}, {44, 160, 44}, {189, 103, 148}, {75, 86, 140},
    {194, 119, 227}, {34, 189, 188}, {207, 190, 23}, {40, 39, 214}, {127, 127, 127}};

// Outcome colours (BGR), in legend order.
const std::pair<const char*, cv::Scalar> kOutcomeColours[] = {{"goal", {60, 150, 30}},
                                                               {"collision", {40, 40, 220}},
                                                               {"out_of_bounds", {160, 60, 150}},
                                                               {"timeout", {0, 140, 255}}};

const cv::Scalar kText(30, 30, 30);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

cv::Scalar outcome_colour(const std::string& outcome) {
  for (const auto& [name, colour] : kOutcomeColours) {
    if (outcome == name) return colour;
  }
  return {127, 127, 127};
}

cv::Point centre_px(core::Cell c, int height, int ppc) {
  return {c.x * ppc + ppc / 2, (height - 1 - c.y) * ppc + ppc / 2};
}

// 1, 2 or 5 times a power of ten, the largest not above `limit`.
double nice_below(double limit) {
  const double p = std::pow(10.0, std::floor(std::log10(limit)));
  for (double m : {5.0, 2.0, 1.0}) {
    if (m * p <= limit) return m * p;
  }
  return p;
}

std::string metres_text(double m) {
  char buf[32];
  if (m >= 1000) std::snprintf(buf, sizeof buf, "%g km", m / 1000.0);
  else std::snprintf(buf, sizeof buf, "%g m", m);
  return buf;
}

void text_with_halo(cv::Mat& img, const std::string& text, cv::Point at, double scale) {
  cv::putText(img, text, at, kFont, scale, cv::Scalar(255, 255, 255), 3, cv::LINE_AA);
  cv::putText(img, text, at, kFont, scale, kText, 1, cv::LINE_AA);
}

void draw_scale_bar(cv::Mat& chart, double metres_per_px) {
  const double target_px = chart.cols / 5.0;
  const double metres = nice_below(target_px * metres_per_px);
  const int len = static_cast<int>(std::lround(metres / metres_per_px));
  const cv::Point a(12, chart.rows - 14), b(12 + len, chart.rows - 14);
  cv::rectangle(chart, cv::Rect(4, chart.rows - 36, len + 16, 30), cv::Scalar(255, 255, 255), cv::FILLED);
  cv::line(chart, a, b, kText, 2);
  cv::line(chart, a + cv::Point(0, -5), a + cv::Point(0, 5), kText, 2);
  cv::line(chart, b + cv::Point(0, -5), b + cv::Point(0, 5), kText, 2);
  cv::putText(chart, metres_text(metres), a + cv::Point(0, -9), kFont, 0.45, kText, 1, cv::LINE_AA);
}

void draw_legend(cv::Mat& chart, const std::vector<DrawnPath>& paths) {
  std::vector<std::pair<std::string, cv::Scalar>> rows;
  std::map<std::string, int> counts;
  for (const auto& p : paths) {
    if (!p.outcome.empty()) ++counts[p.outcome];
  }
  for (const auto& [name, colour] : kOutcomeColours) {
    if (counts.count(name)) rows.push_back({std::string(name) + " (" + std::to_string(counts[name]) + ")", colour});
  }
  if (paths.empty()) return;
  const int line_h = 18, width = 190;
  const int height = line_h * (static_cast<int>(rows.size()) + 3) + 6;
  const cv::Rect box(chart.cols - width - 6, 6, width, height);
  cv::rectangle(chart, box, cv::Scalar(255, 255, 255), cv::FILLED);
  cv::rectangle(chart, box, cv::Scalar(180, 180, 180), 1);
  int y = box.y + line_h;
  for (const auto& [label, colour] : rows) {
    cv::line(chart, {box.x + 8, y - 4}, {box.x + 30, y - 4}, colour, 3, cv::LINE_AA);
    cv::putText(chart, label, {box.x + 38, y}, kFont, 0.42, kText, 1, cv::LINE_AA);
    y += line_h;
  }
  cv::circle(chart, {box.x + 19, y - 4}, 4, cv::Scalar(0, 160, 0), cv::FILLED, cv::LINE_AA);
  cv::putText(chart, "start", {box.x + 38, y}, kFont, 0.42, kText, 1, cv::LINE_AA);
  y += line_h;
  cv::drawMarker(chart, {box.x + 19, y - 4}, cv::Scalar(0, 0, 200), cv::MARKER_STAR, 11, 1);
  cv::putText(chart, "goal", {box.x + 38, y}, kFont, 0.42, kText, 1, cv::LINE_AA);
  y += line_h;
  cv::drawMarker(chart, {box.x + 19, y - 4}, cv::Scalar(0, 0, 255), cv::MARKER_TILTED_CROSS, 11, 2);
  cv::putText(chart, "end of a failed path", {box.x + 38, y}, kFont, 0.42, kText, 1, cv::LINE_AA);
}

// Ticks along the bottom (x) and left (y) margins; `to_value` maps a chart pixel to the
// coordinate the tick names.
void draw_edge_ticks(cv::Mat& img, cv::Rect chart, const GeoBounds& geo, double resolution_m) {
  double x0, x1, y0, y1;  // the chart's extent in tick units
  std::string x_suffix, y_suffix;
  if (geo.utm()) {
    x0 = geo.x_min_m / 1000.0, x1 = (geo.x_min_m + geo.width * resolution_m) / 1000.0;
    y0 = geo.y_min_m / 1000.0, y1 = (geo.y_min_m + geo.height * resolution_m) / 1000.0;
    x_suffix = " kmE", y_suffix = " kmN";
  } else {
    x0 = geo.west, x1 = geo.east, y0 = geo.south, y1 = geo.north;
  }
  const auto label = [&](double v, double step, bool is_x) {
    char buf[40];
    const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
    if (geo.utm()) {
      std::snprintf(buf, sizeof buf, "%.*f%s", decimals, v, is_x ? x_suffix.c_str() : y_suffix.c_str());
    } else {
      std::snprintf(buf, sizeof buf, "%.*f%s", decimals, std::abs(v), is_x ? (v < 0 ? "W" : "E") : (v < 0 ? "S" : "N"));
    }
    return std::string(buf);
  };
  const double xs = nice_below((x1 - x0) / 3.0), ys = nice_below((y1 - y0) / 3.0);
  for (double v = std::ceil(x0 / xs) * xs; v <= x1 + 1e-12; v += xs) {
    const int px = chart.x + static_cast<int>(std::lround((v - x0) / (x1 - x0) * chart.width));
    cv::line(img, {px, chart.y + chart.height}, {px, chart.y + chart.height + 5}, kText, 1);
    const auto t = label(v, xs, true);
    cv::putText(img, t, {px - 4 * static_cast<int>(t.size()), chart.y + chart.height + 20}, kFont, 0.4, kText, 1,
                cv::LINE_AA);
  }
  for (double v = std::ceil(y0 / ys) * ys; v <= y1 + 1e-12; v += ys) {
    const int py = chart.y + chart.height - static_cast<int>(std::lround((v - y0) / (y1 - y0) * chart.height));
    cv::line(img, {chart.x - 5, py}, {chart.x, py}, kText, 1);
    const auto t = label(v, ys, false);
    cv::putText(img, t, {2, py + 4}, kFont, 0.4, kText, 1, cv::LINE_AA);
  }
}

}  // namespace

void render_chart_png(const core::Grid& grid, const std::vector<DrawnPath>& paths,
                      const std::filesystem::path& out, const RenderOptions& options) {
  const int ppc = std::max(1, options.pixels_per_cell);
  const int title_h = options.title.empty() ? 0 : 24;
  const int left = options.geo ? 78 : 0, bottom = options.geo ? 28 : 0;
  const cv::Rect chart_rect(left, title_h, grid.width() * ppc, grid.height() * ppc);
  cv::Mat img(chart_rect.height + title_h + bottom, chart_rect.width + left + (options.geo ? 30 : 0), CV_8UC3,
              cv::Scalar(255, 255, 255));
  cv::Mat chart = img(chart_rect);
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const core::Cell c{x, y};
      cv::Scalar colour(250, 240, 225);  // water: pale blue
      if (!grid.is_water(c)) colour = grid.value(c) < 0 ? cv::Scalar(160, 160, 160)   // unknown
                                                        : cv::Scalar(120, 170, 200);  // land
      cv::rectangle(chart, cv::Rect(x * ppc, (grid.height() - 1 - y) * ppc, ppc, ppc), colour,
                    cv::FILLED);
    }
  }
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const auto& p = paths[i];
    if (p.cells.empty()) continue;
    const cv::Scalar colour = p.outcome.empty() ? kPalette[i % (sizeof(kPalette) / sizeof(kPalette[0]))]
                                                : outcome_colour(p.outcome);
    for (std::size_t k = 1; k < p.cells.size(); ++k) {
      cv::line(chart, centre_px(p.cells[k - 1], grid.height(), ppc),
               centre_px(p.cells[k], grid.height(), ppc), colour, std::max(1, ppc / 3), cv::LINE_AA);
    }
  }
  // Markers over every path, so no path hides another's start or goal.
  for (const auto& p : paths) {
    if (p.cells.empty()) continue;
    const int r = std::max(2, ppc / 2 + 1);
    cv::circle(chart, centre_px(p.cells.front(), grid.height(), ppc), r, cv::Scalar(0, 160, 0),
               cv::FILLED, cv::LINE_AA);
    cv::drawMarker(chart, centre_px(p.goal, grid.height(), ppc), cv::Scalar(0, 0, 200),
                   cv::MARKER_STAR, 3 * r, std::max(1, ppc / 3));
    if (!p.reached_goal) {
      cv::drawMarker(chart, centre_px(p.cells.back(), grid.height(), ppc), cv::Scalar(0, 0, 255),
                     cv::MARKER_TILTED_CROSS, 3 * r, 2);
    }
  }
  draw_legend(chart, paths);
  if (grid.resolution() > 0 && chart.cols >= 60) draw_scale_bar(chart, grid.resolution() / ppc);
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

}  // namespace usv::chart_io
