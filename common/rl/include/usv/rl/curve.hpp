#pragma once
// Learning curves as PNG (OpenCV): axes with ticks and labels, one line per series,
// like the paper's Figures 9 and 23.
#include <filesystem>
#include <string>
#include <vector>

namespace usv::rl {

struct CurveSeries {
  std::string label;
  std::vector<double> steps;   // x: env steps
  std::vector<double> values;  // y
  // Optional spread at each step (e.g. the lowest and highest seed), drawn as a pale band
  // behind the line; empty, or as long as `values`.
  std::vector<double> band_low, band_high;
};

// Throws std::runtime_error naming the path if it cannot be written.
void draw_curve_png(const std::vector<CurveSeries>& series, const std::filesystem::path& out,
                    const std::string& y_label);

// An axis tick's text for value `v` on an axis ticked every `step`: "250k", "1.5M", "0.25".
std::string tick_label(double v, double step);

}  // namespace usv::rl
