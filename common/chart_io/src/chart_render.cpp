#include "usv/chart_io/chart_render.hpp"

#include <algorithm>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace usv::chart_io {

namespace {
// A palette that stays distinguishable on white water and sand-coloured land.
const cv::Scalar kPalette[] = {
    {180, 119, 31}, {14, 127, 255}, {44, 160, 44}, {189, 103, 148}, {75, 86, 140},
    {194, 119, 227}, {34, 189, 188}, {207, 190, 23}, {40, 39, 214}, {127, 127, 127}};

cv::Point centre_px(core::Cell c, int height, int ppc) {
  return {c.x * ppc + ppc / 2, (height - 1 - c.y) * ppc + ppc / 2};
}
}  // namespace

void render_chart_png(const core::Grid& grid, const std::vector<DrawnPath>& paths,
                      const std::filesystem::path& out, const RenderOptions& options) {
  const int ppc = std::max(1, options.pixels_per_cell);
  const int title_h = options.title.empty() ? 0 : 24;
  cv::Mat img(grid.height() * ppc + title_h, grid.width() * ppc, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::Mat chart = img(cv::Rect(0, title_h, grid.width() * ppc, grid.height() * ppc));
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
    const cv::Scalar colour = kPalette[i % (sizeof(kPalette) / sizeof(kPalette[0]))];
    for (std::size_t k = 1; k < p.cells.size(); ++k) {
      cv::line(chart, centre_px(p.cells[k - 1], grid.height(), ppc),
               centre_px(p.cells[k], grid.height(), ppc), colour, std::max(1, ppc / 3), cv::LINE_AA);
    }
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
  if (title_h > 0) {
    cv::putText(img, options.title, cv::Point(6, 17), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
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
