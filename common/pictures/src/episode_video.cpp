#include "usv/pictures/episode_video.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

#include "chart_draw.hpp"
#include "usv/pictures/chart_render.hpp"

namespace usv::pictures {

namespace {

using draw::centre_px;
using draw::kFont;
using draw::kText;

constexpr int kHeader = 30;                    // the caption line above the panels
constexpr int kGap = 8;                        // between the two panels
const cv::Scalar kUsv(120, 40, 10);            // dark blue
const cv::Scalar kRoute(200, 60, 200);         // magenta
const cv::Scalar kTrailRunning(180, 119, 31);  // blue

struct Layout {
  int ppc, panel_w, panel_h, width, height;
};

Layout layout(const core::Grid& chart, const VideoOptions& o) {
  Layout l;
  // With the belief panel a frame is two charts wide.
  const int panels = o.belief_panel ? 2 : 1;
  l.ppc = o.pixels_per_cell > 0 ? o.pixels_per_cell
                                : fitting_pixels_per_cell(panels * chart.width(), chart.height(), 5,
                                                          kMaxVideoFramePixels);
  if (const auto problem =
          picture_size_problem(panels * chart.width(), chart.height(), l.ppc, kMaxVideoFramePixels);
      !problem.empty())
    throw std::invalid_argument("video frame: " + problem);
  l.panel_w = chart.width() * l.ppc;
  l.panel_h = chart.height() * l.ppc;
  l.width = o.belief_panel ? 2 * l.panel_w + kGap : l.panel_w;
  l.height = kHeader + l.panel_h;
  // H.264 (yuv420p) needs even sides.
  l.width += l.width % 2;
  l.height += l.height % 2;
  return l;
}

void draw_route(cv::Mat& panel, const std::vector<core::Cell>& route, int h, int ppc) {
  // Dots every cell: reads as "intended", apart from the solid path already taken.
  for (std::size_t k = 1; k < route.size(); ++k) {
    cv::circle(panel, centre_px(route[k], h, ppc), std::max(1, ppc / 3), kRoute, cv::FILLED,
               cv::LINE_AA);
  }
}

void draw_usv(cv::Mat& panel, cv::Point at, int ppc) {
  const int r = std::max(3, ppc);
  cv::circle(panel, at, r + 2, cv::Scalar(255, 255, 255), cv::FILLED, cv::LINE_AA);
  cv::circle(panel, at, r, kUsv, cv::FILLED, cv::LINE_AA);
}

void draw_belief(cv::Mat& panel, const core::BeliefMap& belief, int ppc) {
  for (int y = 0; y < belief.height(); ++y) {
    for (int x = 0; x < belief.width(); ++x) {
      const core::Cell c{x, y};
      const int v = belief.value(c);
      cv::Scalar colour = v < 0                   ? cv::Scalar(160, 160, 160)
                          : v < core::kWaterBelow ? cv::Scalar(250, 240, 225)
                                                  : cv::Scalar(120, 170, 200);
      if (!belief.seen(c))
        colour = colour * 0.55 + cv::Scalar(200, 200, 200) * 0.45;  // not yet scanned
      else if (v >= core::kWaterBelow)
        colour = cv::Scalar(60, 110, 160);  // land the radar saw
      cv::rectangle(panel, cv::Rect(x * ppc, (belief.height() - 1 - y) * ppc, ppc, ppc), colour,
                    cv::FILLED);
    }
  }
}

std::string caption(const EpisodeFrame& f, const VideoOptions& o) {
  std::string s = o.title + (o.title.empty() ? "" : "   ") + "episode " +
                  std::to_string(f.episode) + "   step " + std::to_string(f.step);
  if (f.step_limit > 0) s += "/" + std::to_string(f.step_limit);
  return s;
}

cv::Mat draw_frame(const core::Grid& chart, const EpisodeFrame& f, const VideoOptions& o) {
  const Layout l = layout(chart, o);
  cv::Mat img(l.height, l.width, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::Mat panel = img(cv::Rect(0, kHeader, l.panel_w, l.panel_h));
  draw::draw_cells(panel, chart, l.ppc);
  const int h = chart.height();
  const cv::Point usv = centre_px(f.usv, h, l.ppc);
  if (o.radar_range_m > 0 && chart.resolution() > 0) {
    // The radar's footprint: every cell whose centre is within range_m (README, Radar).
    cv::Mat overlay = panel.clone();
    const int radius =
        static_cast<int>(std::lround(o.radar_range_m / chart.resolution() * l.ppc + l.ppc / 2.0));
    cv::circle(overlay, usv, radius, cv::Scalar(60, 220, 255), cv::FILLED, cv::LINE_AA);
    cv::addWeighted(overlay, 0.45, panel, 0.55, 0.0, panel);
    cv::circle(panel, usv, radius, cv::Scalar(0, 150, 220), 1, cv::LINE_AA);
  }
  draw_route(panel, f.route, h, l.ppc);
  const cv::Scalar trail_colour =
      f.outcome.empty() ? kTrailRunning : draw::outcome_colour(f.outcome);
  for (std::size_t k = 1; k < f.trail.size(); ++k) {
    cv::line(panel, centre_px(f.trail[k - 1], h, l.ppc), centre_px(f.trail[k], h, l.ppc),
             trail_colour, std::max(1, l.ppc / 2), cv::LINE_AA);
  }
  const int r = std::max(3, l.ppc / 2 + 1);
  draw::draw_start(panel, centre_px(f.start, h, l.ppc), r);
  draw::draw_goal(panel, centre_px(f.goal, h, l.ppc), r);
  draw_usv(panel, usv, l.ppc);
  if (!f.outcome.empty()) draw::draw_end(panel, usv, r, f.outcome);
  if (chart.resolution() > 0 && panel.cols >= 60)
    draw::draw_scale_bar(panel, chart.resolution() / l.ppc);
  draw::text_with_halo(panel, "true chart", {6, 16}, 0.45);
  if (o.belief_panel) {
    cv::Mat right = img(cv::Rect(l.panel_w + kGap, kHeader, l.panel_w, l.panel_h));
    if (f.belief && f.belief->width() == chart.width() && f.belief->height() == chart.height()) {
      draw_belief(right, *f.belief, l.ppc);
      draw_route(right, f.route, h, l.ppc);
      draw::draw_goal(right, centre_px(f.goal, h, l.ppc), r);
      draw_usv(right, centre_px(f.usv, h, l.ppc), l.ppc);
      draw::text_with_halo(right, "planner's belief (faded: not yet scanned)", {6, 16}, 0.45);
    } else {
      right.setTo(cv::Scalar(235, 235, 235));
      draw::text_with_halo(right, "no belief map", {6, 16}, 0.45);
    }
  }
  cv::putText(img, caption(f, o), {6, 20}, kFont, 0.55, kText, 1, cv::LINE_AA);
  if (!f.outcome.empty()) {
    // The outcome once more, large and in its colour, where the eye already is.
    const std::string word = draw::end_label(f.outcome);
    int base = 0;
    const cv::Size size = cv::getTextSize(word, kFont, 0.6, 2, &base);
    cv::putText(img, word, {l.width - size.width - 8, 21}, kFont, 0.6,
                draw::outcome_colour(f.outcome), 2, cv::LINE_AA);
  }
  return img;
}

}  // namespace

struct EpisodeVideo::Impl {
  const core::Grid& chart;
  VideoOptions options;
  std::filesystem::path out;
  Layout l;
  cv::VideoWriter writer;
  std::string codec;
  int frames = 0;
};

EpisodeVideo::EpisodeVideo(const core::Grid& chart, const std::filesystem::path& out,
                           const VideoOptions& options)
    : impl_(std::make_unique<Impl>(Impl{chart, options, out, layout(chart, options), {}, {}, 0})) {
  if (!(options.fps > 0))
    throw std::runtime_error(out.string() + ": the frame rate must be above 0");
  std::error_code ec;
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path(), ec);
  const cv::Size size(impl_->l.width, impl_->l.height);
  for (const char* codec : {"avc1", "mp4v"}) {
    if (impl_->writer.open(out.string(), cv::CAP_FFMPEG,
                           cv::VideoWriter::fourcc(codec[0], codec[1], codec[2], codec[3]),
                           options.fps, size)) {
      impl_->codec = codec;
      break;
    }
  }
  if (!impl_->writer.isOpened()) {
    throw std::runtime_error(
        "cannot write video " + out.string() +
        ": OpenCV's FFmpeg backend opened neither an H.264 nor an MPEG-4 encoder for it");
  }
}

EpisodeVideo::~EpisodeVideo() { close(); }

void EpisodeVideo::add(const EpisodeFrame& frame) {
  if (!impl_->writer.isOpened()) throw std::logic_error("EpisodeVideo::add after close");
  const cv::Mat img = draw_frame(impl_->chart, frame, impl_->options);
  const int copies = frame.outcome.empty() ? 1 : 1 + std::max(0, impl_->options.hold_frames);
  for (int k = 0; k < copies; ++k) impl_->writer.write(img);
  impl_->frames += copies;
}

void EpisodeVideo::close() {
  if (impl_ && impl_->writer.isOpened()) impl_->writer.release();
}

int EpisodeVideo::frames() const { return impl_->frames; }
int EpisodeVideo::width() const { return impl_->l.width; }
int EpisodeVideo::height() const { return impl_->l.height; }
const std::string& EpisodeVideo::codec() const { return impl_->codec; }

void write_episode_frame_png(const core::Grid& chart, const EpisodeFrame& frame,
                             const VideoOptions& options, const std::filesystem::path& out) {
  bool ok = false;
  try {
    ok = cv::imwrite(out.string(), draw_frame(chart, frame, options));
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw std::runtime_error("cannot write PNG " + out.string());
}

}  // namespace usv::pictures
