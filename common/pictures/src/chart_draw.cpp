#include "chart_draw.hpp"

#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace usv::pictures::draw {

namespace {

const cv::Scalar kGoalColour(0, 190, 255);   // gold
const cv::Scalar kStartColour(40, 170, 40);  // green
const cv::Scalar kOutline(40, 40, 40);

std::string metres_text(double m) {
  char buf[32];
  if (m >= 1000)
    std::snprintf(buf, sizeof buf, "%g km", m / 1000.0);
  else
    std::snprintf(buf, sizeof buf, "%g m", m);
  return buf;
}

void cross(cv::Mat& img, cv::Point at, int r, const cv::Scalar& colour) {
  const int t = std::max(2, r / 2);
  // A white halo first, so the cross stands out on a path of the same colour.
  for (const auto& [c, w] : {std::pair{cv::Scalar(255, 255, 255), t + 2}, std::pair{colour, t}}) {
    cv::line(img, at + cv::Point(-r, -r), at + cv::Point(r, r), c, w, cv::LINE_AA);
    cv::line(img, at + cv::Point(-r, r), at + cv::Point(r, -r), c, w, cv::LINE_AA);
  }
}

}  // namespace

double nice_below(double limit) {
  const double p = std::pow(10.0, std::floor(std::log10(limit)));
  for (double m : {5.0, 2.0, 1.0}) {
    if (m * p <= limit) return m * p;
  }
  return p;
}

const char* const kOutcomes[4] = {"goal", "collision", "out_of_bounds", "timeout"};

cv::Scalar outcome_colour(const std::string& outcome) {
  if (outcome == "goal") return {60, 150, 30};
  if (outcome == "collision") return {40, 40, 220};
  if (outcome == "out_of_bounds") return {160, 60, 150};
  if (outcome == "timeout") return {0, 140, 255};
  return {127, 127, 127};
}

cv::Point centre_px(core::Cell c, int grid_height, int ppc) {
  return {c.x * ppc + ppc / 2, (grid_height - 1 - c.y) * ppc + ppc / 2};
}

void draw_cells(cv::Mat& chart, const core::Grid& grid, int ppc) {
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const core::Cell c{x, y};
      cv::Scalar colour(250, 240, 225);  // water: pale blue
      if (!grid.is_water(c))
        colour = grid.value(c) < 0 ? cv::Scalar(160, 160, 160)   // unknown
                                   : cv::Scalar(120, 170, 200);  // land
      cv::rectangle(chart, cv::Rect(x * ppc, (grid.height() - 1 - y) * ppc, ppc, ppc), colour,
                    cv::FILLED);
    }
  }
}

void draw_start(cv::Mat& img, cv::Point at, int r) {
  cv::circle(img, at, r + 1, cv::Scalar(255, 255, 255), cv::FILLED, cv::LINE_AA);
  cv::circle(img, at, r, kStartColour, cv::FILLED, cv::LINE_AA);
}

void draw_goal(cv::Mat& img, cv::Point at, int r) {
  const int outer = r + 2;
  std::vector<cv::Point> star;
  for (int k = 0; k < 10; ++k) {
    const double a = -M_PI / 2 + k * M_PI / 5;
    const double rr = (k % 2 == 0) ? outer : outer * 0.45;
    star.emplace_back(at.x + static_cast<int>(std::lround(rr * std::cos(a))),
                      at.y + static_cast<int>(std::lround(rr * std::sin(a))));
  }
  cv::fillPoly(img, std::vector<std::vector<cv::Point>>{star}, kGoalColour, cv::LINE_AA);
  cv::polylines(img, std::vector<std::vector<cv::Point>>{star}, true, kOutline, 1, cv::LINE_AA);
}

void draw_end(cv::Mat& img, cv::Point at, int r, const std::string& outcome) {
  if (outcome == "goal") {
    cv::circle(img, at, r + 5, cv::Scalar(255, 255, 255), 4, cv::LINE_AA);
    cv::circle(img, at, r + 5, outcome_colour("goal"), 2, cv::LINE_AA);
  } else if (outcome == "collision" || outcome == "out_of_bounds") {
    cross(img, at, r, outcome_colour(outcome));
  } else if (outcome == "timeout") {
    const cv::Rect box(at.x - r, at.y - r, 2 * r + 1, 2 * r + 1);
    cv::rectangle(img, box, cv::Scalar(255, 255, 255), 3);
    cv::rectangle(img, box, outcome_colour("timeout"), cv::FILLED);
    cv::rectangle(img, box, kOutline, 1);
  }
}

std::string end_label(const std::string& outcome) {
  if (outcome == "goal") return "reached goal";
  if (outcome == "out_of_bounds") return "left the chart";
  return outcome;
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
  cv::rectangle(chart, cv::Rect(4, chart.rows - 36, len + 16, 30), cv::Scalar(255, 255, 255),
                cv::FILLED);
  cv::line(chart, a, b, kText, 2);
  cv::line(chart, a + cv::Point(0, -5), a + cv::Point(0, 5), kText, 2);
  cv::line(chart, b + cv::Point(0, -5), b + cv::Point(0, 5), kText, 2);
  cv::putText(chart, metres_text(metres), a + cv::Point(0, -9), kFont, 0.45, kText, 1, cv::LINE_AA);
}

}  // namespace usv::pictures::draw
