#include "usv/pictures/knowledge_png.hpp"

#include <algorithm>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

#include "usv/knowledge/knowledge.hpp"

namespace usv::pictures {

namespace {

using knowledge::CellKnowledge;

// Water and land as render_chart_png() draws them; the two kinds of error in colours
// that stand out from both; unknown in greys, lighter where the truth is water.
const cv::Scalar kWater(250, 240, 225);
const cv::Scalar kLand(120, 170, 200);
const cv::Scalar kPhantom(200, 80, 150);
const cv::Scalar kUncharted(30, 30, 220);
const cv::Scalar kUnknownWater(205, 205, 205);
const cv::Scalar kUnknownLand(140, 140, 140);

cv::Scalar colour_of(CellKnowledge k, bool true_water) {
  switch (k) {
    case CellKnowledge::kWater:
      return kWater;
    case CellKnowledge::kLand:
      return kLand;
    case CellKnowledge::kPhantomLand:
      return kPhantom;
    case CellKnowledge::kUnchartedLand:
      return kUncharted;
    case CellKnowledge::kUnknown:
      return true_water ? kUnknownWater : kUnknownLand;
  }
  return kWater;
}

struct LegendEntry {
  cv::Scalar colour;
  std::string label;
};

constexpr int kSwatch = 14;
constexpr int kLegendRow = 22;
constexpr double kFontScale = 0.45;

int text_width(const std::string& s) {
  int baseline = 0;
  return cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, kFontScale, 1, &baseline).width;
}

// Lays the entries out left to right, wrapping at `width`; returns the rows needed.
int layout_legend(const std::vector<LegendEntry>& entries, int width, std::vector<cv::Point>* at) {
  int x = 6, row = 0;
  for (const auto& e : entries) {
    const int w = kSwatch + 6 + text_width(e.label) + 18;
    if (x > 6 && x + w > width) {
      x = 6;
      ++row;
    }
    if (at) at->push_back({x, row * kLegendRow});
    x += w;
  }
  return row + 1;
}

}  // namespace

void write_knowledge_png(const core::Grid& truth, const core::Grid& believed,
                         const std::filesystem::path& path, const KnowledgePngOptions& options) {
  const auto counts = knowledge::count_cells(truth, believed);  // also checks the sizes
  const int ppc = options.pixels_per_cell > 0 ? options.pixels_per_cell
                                              : std::clamp(900 / truth.width(), 1, 12);
  const int chart_w = truth.width() * ppc, chart_h = truth.height() * ppc;

  const std::vector<LegendEntry> entries = {
      {kWater, "water: " + std::to_string(counts.water)},
      {kLand, "land: " + std::to_string(counts.land)},
      {kPhantom, "phantom land (charted, not there): " + std::to_string(counts.phantom_land)},
      {kUncharted, "uncharted land (there, not charted): " + std::to_string(counts.uncharted_land)},
      {kUnknownWater, "unknown (water / land below): " + std::to_string(counts.unknown)},
  };
  const int width = std::max(chart_w, 480);
  const int title_h = options.title.empty() ? 0 : 24;
  const int legend_h = layout_legend(entries, width, nullptr) * kLegendRow + 8;
  cv::Mat img(title_h + chart_h + legend_h, width, CV_8UC3, cv::Scalar(255, 255, 255));

  cv::Mat chart = img(cv::Rect(0, title_h, chart_w, chart_h));
  for (int y = 0; y < truth.height(); ++y) {
    for (int x = 0; x < truth.width(); ++x) {
      const core::Cell c{x, y};
      const auto colour = colour_of(knowledge::classify(truth, believed, c), truth.is_water(c));
      cv::rectangle(chart, cv::Rect(x * ppc, (truth.height() - 1 - y) * ppc, ppc, ppc), colour,
                    cv::FILLED);
    }
  }

  if (title_h > 0) {
    cv::putText(img, options.title, cv::Point(6, 17), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  std::vector<cv::Point> at;
  layout_legend(entries, width, &at);
  const int legend_top = title_h + chart_h + 6;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const cv::Point p(at[i].x, legend_top + at[i].y);
    const cv::Rect swatch(p.x, p.y + 2, kSwatch, kSwatch);
    if (i + 1 == entries.size()) {
      // Unknown: the two greys side by side.
      cv::rectangle(img, cv::Rect(p.x, p.y + 2, kSwatch / 2, kSwatch), kUnknownWater, cv::FILLED);
      cv::rectangle(img, cv::Rect(p.x + kSwatch / 2, p.y + 2, kSwatch - kSwatch / 2, kSwatch),
                    kUnknownLand, cv::FILLED);
    } else {
      cv::rectangle(img, swatch, entries[i].colour, cv::FILLED);
    }
    cv::rectangle(img, swatch, cv::Scalar(60, 60, 60), 1);
    cv::putText(img, entries[i].label, cv::Point(p.x + kSwatch + 6, p.y + kSwatch),
                cv::FONT_HERSHEY_SIMPLEX, kFontScale, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }

  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  bool ok = false;
  try {
    ok = cv::imwrite(path.string(), img);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw std::runtime_error("cannot write PNG " + path.string());
}

}  // namespace usv::pictures
