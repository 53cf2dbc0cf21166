#include "usv/rl/curve.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

namespace usv::rl {

namespace {

// "Nice" tick spacing: 1, 2 or 5 times a power of ten, about `target` ticks.
double tick_step(double range, int target) {
  if (!(range > 0)) return 1.0;
  const double raw = range / target;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10 * p;
}

}  // namespace

std::string tick_label(double v, double step) {
  if (std::abs(v) < 1e-9 * step) v = 0.0;  // no "-0" from accumulated rounding
  std::ostringstream s;
  // Env steps run to millions: 2M, 1.5M, 250k, not 2e+03k.
  if (std::abs(v) >= 1e6 && step >= 1e5) {
    s << std::setprecision(6) << v / 1e6 << "M";
  } else if (std::abs(v) >= 10000 && step >= 1000) {
    s << std::setprecision(6) << v / 1000.0 << "k";
  } else {
    s << std::setprecision(step < 1 ? 3 : 6) << v;
  }
  return s.str();
}

void draw_curve_png(const std::vector<CurveSeries>& series, const std::filesystem::path& out,
                    const std::string& y_label) {
  const int width = 900, height = 560;
  const int left = 90, right = 30, top = 40, bottom = 70;
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  double x_min = 0, x_max = 1, y_min = std::numeric_limits<double>::infinity(),
         y_max = -std::numeric_limits<double>::infinity();
  for (const auto& s : series) {
    for (double x : s.steps) x_max = std::max(x_max, x);
    for (const auto* ys : {&s.values, &s.band_low, &s.band_high}) {
      for (double y : *ys) {
        y_min = std::min(y_min, y);
        y_max = std::max(y_max, y);
      }
    }
  }
  if (!std::isfinite(y_min)) y_min = 0, y_max = 1;
  if (y_max - y_min < 1e-9) y_min -= 1, y_max += 1;
  const double pad = 0.05 * (y_max - y_min);
  y_min -= pad;
  y_max += pad;
  const int pw = width - left - right, ph = height - top - bottom;
  auto px = [&](double x) {
    return left + static_cast<int>(std::lround((x - x_min) / (x_max - x_min) * pw));
  };
  auto py = [&](double y) {
    return top + ph - static_cast<int>(std::lround((y - y_min) / (y_max - y_min) * ph));
  };
  const cv::Scalar axis(0, 0, 0), grid(225, 225, 225);
  const int font = cv::FONT_HERSHEY_SIMPLEX;

  const double xs = tick_step(x_max - x_min, 6);
  for (double x = std::ceil(x_min / xs) * xs; x <= x_max + 1e-9; x += xs) {
    cv::line(img, {px(x), top}, {px(x), top + ph}, grid, 1);
    cv::line(img, {px(x), top + ph}, {px(x), top + ph + 5}, axis, 1);
    const auto label = tick_label(x, xs);
    cv::putText(img, label, {px(x) - 4 * static_cast<int>(label.size()), top + ph + 22}, font, 0.45,
                axis, 1, cv::LINE_AA);
  }
  const double ys = tick_step(y_max - y_min, 6);
  for (double y = std::ceil(y_min / ys) * ys; y <= y_max + 1e-9; y += ys) {
    cv::line(img, {left, py(y)}, {left + pw, py(y)}, grid, 1);
    cv::line(img, {left - 5, py(y)}, {left, py(y)}, axis, 1);
    const auto label = tick_label(y, ys);
    cv::putText(img, label, {left - 10 - 8 * static_cast<int>(label.size()), py(y) + 5}, font, 0.45,
                axis, 1, cv::LINE_AA);
  }
  cv::rectangle(img, {left, top}, {left + pw, top + ph}, axis, 1);
  cv::putText(img, "time steps", {left + pw / 2 - 40, height - 20}, font, 0.55, axis, 1,
              cv::LINE_AA);
  cv::putText(img, y_label, {left, top - 14}, font, 0.55, axis, 1, cv::LINE_AA);

  const std::vector<cv::Scalar> colours{{180, 80, 20},  {30, 30, 200},  {40, 150, 40},
                                        {160, 40, 160}, {20, 140, 200}, {100, 100, 100}};
  // Bands first, blended, so every line stays on top of every band.
  for (std::size_t k = 0; k < series.size(); ++k) {
    const auto& s = series[k];
    const std::size_t n = std::min({s.steps.size(), s.band_low.size(), s.band_high.size()});
    if (n < 2) continue;
    std::vector<cv::Point> polygon;
    for (std::size_t i = 0; i < n; ++i) polygon.emplace_back(px(s.steps[i]), py(s.band_high[i]));
    for (std::size_t i = n; i-- > 0;) polygon.emplace_back(px(s.steps[i]), py(s.band_low[i]));
    cv::Mat layer = img.clone();
    cv::fillPoly(layer, std::vector<std::vector<cv::Point>>{polygon}, colours[k % colours.size()], cv::LINE_AA);
    cv::addWeighted(layer, 0.18, img, 0.82, 0.0, img);
  }
  for (std::size_t k = 0; k < series.size(); ++k) {
    const auto& s = series[k];
    const auto c = colours[k % colours.size()];
    std::vector<cv::Point> pts;
    for (std::size_t i = 0; i < s.steps.size() && i < s.values.size(); ++i)
      pts.emplace_back(px(s.steps[i]), py(s.values[i]));
    if (pts.size() >= 2) cv::polylines(img, pts, false, c, 2, cv::LINE_AA);
  }
  // The legend bottom right (learning curves rise, so that corner is usually emptiest), on
  // white so that no line runs through its labels.
  if (!series.empty()) {
    const int rows = static_cast<int>(series.size());
    cv::rectangle(img, {left + pw - 238, top + ph - 12 - 20 * (rows - 1) - 16}, {left + pw - 4, top + ph - 4},
                  cv::Scalar(255, 255, 255), cv::FILLED);
  }
  for (std::size_t k = 0; k < series.size(); ++k) {
    const auto& s = series[k];
    const auto c = colours[k % colours.size()];
    const int ly = top + ph - 12 - 20 * static_cast<int>(series.size() - 1 - k);
    cv::line(img, {left + pw - 230, ly - 4}, {left + pw - 200, ly - 4}, c, 2);
    cv::putText(img, s.label, {left + pw - 192, ly}, font, 0.45, axis, 1, cv::LINE_AA);
  }
  bool ok = false;
  try {
    ok = cv::imwrite(out.string(), img);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw std::runtime_error("cannot write curve '" + out.string() + "'");
}

}  // namespace usv::rl
