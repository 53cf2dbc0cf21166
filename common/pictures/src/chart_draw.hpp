#pragma once
// Drawing pieces shared by the chart picture (chart_render.cpp) and the episode video
// (episode_video.cpp), so both show a chart, a path and its markers the same way.
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "usv/core/grid.hpp"

namespace usv::pictures::draw {

inline const cv::Scalar kText(30, 30, 30);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

// Outcome colours (BGR): "goal", "collision", "out_of_bounds", "timeout"; grey otherwise.
cv::Scalar outcome_colour(const std::string& outcome);
// The outcomes in legend order.
extern const char* const kOutcomes[4];

cv::Point centre_px(core::Cell c, int grid_height, int ppc);

// Water, land and unknown cells of `grid` into `chart` (grid.width()·ppc wide).
void draw_cells(cv::Mat& chart, const core::Grid& grid, int ppc);

// The markers, each a shape and a colour of its own so they read apart even where they
// overlap: start a green disc, goal a gold star, a reached goal a green ring around it,
// a collision a red cross, leaving the chart a purple cross, a timeout an orange square.
// `r` is the marker's radius in pixels.
void draw_start(cv::Mat& img, cv::Point at, int r);
void draw_goal(cv::Mat& img, cv::Point at, int r);
// The end of a path by its outcome ("goal", "collision", ...); nothing for an unknown one.
void draw_end(cv::Mat& img, cv::Point at, int r, const std::string& outcome);
// The legend's words for an end marker: "reached goal", "collision", ...
std::string end_label(const std::string& outcome);

// 1, 2 or 5 times a power of ten, the largest not above `limit`.
double nice_below(double limit);

void text_with_halo(cv::Mat& img, const std::string& text, cv::Point at, double scale);
void draw_scale_bar(cv::Mat& chart, double metres_per_px);

}  // namespace usv::pictures::draw
