// The demo graph recorded by `usv bag record -a` through the integration harness: the
// recording shows every goal reached with lockstep steps and no gaps, and replaying it into a
// fresh logger gives the live run's episode table.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "bag_test_util.hpp"
#include "integration/recording_harness.hpp"
#include "usv/chart_io/chart_loader.hpp"
#include "usv/geo/geo_reference.hpp"
#include "usv/graph/recorded_episodes.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

constexpr int kEpisodes = 3;

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

class RecordedDemo : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new usv::bag::testing::TempDir();
    const fs::path work = fs::path(dir_->file("run"));
    fs::create_directories(work);
    const auto launch = usv::testing::write_demo_launch_file(work);
    run_ = new usv::testing::RecordedRun(usv::testing::record_launch(
        work, launch, {"episodes:=" + std::to_string(kEpisodes), "seed:=5"},
        usv::testing::unique_domain(41)));
  }
  static void TearDownTestSuite() {
    delete run_;
    delete dir_;
  }
  static usv::bag::testing::TempDir* dir_;
  static usv::testing::RecordedRun* run_;
};

usv::bag::testing::TempDir* RecordedDemo::dir_ = nullptr;
usv::testing::RecordedRun* RecordedDemo::run_ = nullptr;

// The same graph with D* Lite publishing its belief and route (--publish-belief true).
class RecordedBeliefDemo : public ::testing::Test {
 protected:
  static constexpr int kBeliefEpisodes = 2;
  static void SetUpTestSuite() {
    dir_ = new usv::bag::testing::TempDir();
    const fs::path work = fs::path(dir_->file("run"));
    fs::create_directories(work);
    const auto launch = usv::testing::write_demo_launch_file(work, 1.0, "dstar_lite", true);
    run_ = new usv::testing::RecordedRun(usv::testing::record_launch(
        work, launch, {"episodes:=" + std::to_string(kBeliefEpisodes), "seed:=7"},
        usv::testing::unique_domain(47)));
  }
  static void TearDownTestSuite() {
    delete run_;
    delete dir_;
  }
  static usv::bag::testing::TempDir* dir_;
  static usv::testing::RecordedRun* run_;
};

usv::bag::testing::TempDir* RecordedBeliefDemo::dir_ = nullptr;
usv::testing::RecordedRun* RecordedBeliefDemo::run_ = nullptr;

const std::string kZhoushan = std::string(USV_SOURCE_DIR) + "/config/charts/zhoushan.yaml";

}  // namespace

TEST_F(RecordedDemo, RecordingShowsEveryGoalReachedInLockstepWithoutGapsOrLoss) {
  ASSERT_EQ(run_->launch_status, 0) << run_->launch_log;
  ASSERT_EQ(run_->record_status, 0) << run_->record_log;
  EXPECT_NE(run_->record_log.find("; lost 0\n"), std::string::npos) << run_->record_log;
  const auto rec = usv::testing::load_recording(run_->bag);

  ASSERT_EQ(rec.episodes.size(), static_cast<std::size_t>(kEpisodes)) << run_->record_log;
  std::size_t steps = 0;
  for (const auto& e : rec.episodes) {
    EXPECT_EQ(e.outcome, usv::core::Outcome::kGoal) << "episode " << e.index;
    EXPECT_NE(e.outcome, usv::core::Outcome::kCollision);
    steps += static_cast<std::size_t>(e.steps);
  }
  EXPECT_EQ(rec.event_step_gaps, 0);
  EXPECT_EQ(rec.state_step_gaps, 0);
  // One state, radar scan, command and event per step; chart once; goal and plan per episode.
  EXPECT_EQ(rec.count("/usv/episode"), steps);
  EXPECT_EQ(rec.count("/usv/state"), steps);
  EXPECT_EQ(rec.count("/usv/radar"), steps);
  EXPECT_EQ(rec.count("/usv/cmd"), steps);
  EXPECT_EQ(rec.count("/usv/chart"), 1u) << run_->record_log;
  EXPECT_EQ(rec.count("/usv/goal"), static_cast<std::size_t>(kEpisodes));
  EXPECT_EQ(rec.count("/usv/plan"), static_cast<std::size_t>(kEpisodes));
  EXPECT_GE(rec.count("/rosout"), 4u);
  // The chart has a geo block: a NavSatFix per state, at that state's cell centre. zhoushan.yaml
  // is a UTM zone 51N grid (EPSG:32651) whose western edge is at easting 413,610 m and southern
  // edge at northing 3,298,782 m, 102 m cells: the centre's lat/lon straight from PROJ.
  ASSERT_EQ(rec.fixes.size(), rec.states.size());
  std::vector<double> east, north;
  for (const auto& s : rec.states) {
    east.push_back(413610.0 + (s.cell_x() + 0.5) * 102.0);
    north.push_back(3298782.0 + (s.cell_y() + 0.5) * 102.0);
  }
  usv::geo::UtmProjection(32651).to_lon_lat(east, north);
  for (std::size_t i = 0; i < rec.fixes.size(); ++i) {
    EXPECT_NEAR(rec.fixes[i].latitude(), north[i], 1e-9) << "state " << i;
    EXPECT_NEAR(rec.fixes[i].longitude(), east[i], 1e-9) << "state " << i;
  }
  EXPECT_TRUE(rec.events.back().last_episode());
  // Every topic decodes in ROS 2 and Foxglove: a ros2msg schema from idl/, named as ROS names it.
  EXPECT_EQ(rec.types.at("/usv/state"), "usv_msgs/msg/UsvState");
  EXPECT_EQ(rec.types.at("/usv/chart"), "nav_msgs/msg/OccupancyGrid");
  EXPECT_EQ(rec.types.at("/rosout"), "rcl_interfaces/msg/Log");
  for (const auto& [topic, encoding] : rec.encodings) EXPECT_EQ(encoding, "ros2msg") << topic;

  // The recording agrees with the live logger cell for cell.
  const auto live = read_json(run_->out_dir / "episodes.json");
  ASSERT_EQ(live["episodes"].size(), rec.episodes.size());
  for (std::size_t i = 0; i < rec.episodes.size(); ++i) {
    const auto l = usv::eval::episode_from_json(live["episodes"][i]);
    EXPECT_EQ(l.path, rec.episodes[i].path) << "episode " << i;
    EXPECT_EQ(l.steps, rec.episodes[i].steps);
    EXPECT_DOUBLE_EQ(l.episode_return, rec.episodes[i].episode_return);
  }
}

TEST_F(RecordedDemo, ReplayIntoAFreshLoggerGivesTheLiveEpisodeTable) {
  ASSERT_EQ(run_->launch_status, 0) << run_->launch_log;
  ASSERT_EQ(run_->record_status, 0) << run_->record_log;
  const fs::path replay = fs::path(dir_->file("replay"));
  const int domain = usv::testing::unique_domain(42);
  usv::testing::ChildProcess logger(
      {usv::testing::bin_dir() + "/usv_logger_node", "--out", replay.string(), "--domain",
       std::to_string(domain), "--scenario",
       std::string(USV_SOURCE_DIR) + "/config/scenarios/zhoushan_random.yaml",
       "--exit-after-last-episode"},
      dir_->file("replay_logger.log"));
  std::string out;
  ASSERT_EQ(usv::testing::run_command(
                {usv::testing::bin_dir() + "/usv", "bag", "play", run_->bag.string(), "--domain",
                 std::to_string(domain), "--wait-for-match", "/usv/episode"},
                &out),
            0)
      << out;
  ASSERT_EQ(logger.wait(30s), 0);
  const auto live = read_json(run_->out_dir / "episodes.json");
  const auto replayed = read_json(replay / "episodes.json");
  EXPECT_EQ(replayed["episodes"], live["episodes"]);
  EXPECT_EQ(replayed["summary"], live["summary"]);
}

// `usv chart render --bag` reads the recording's episodes as the logger wrote them, draws
// their paths, and writes a video with a frame per step plus a held end frame per episode.
TEST_F(RecordedDemo, ChartRenderFromTheRecordingDrawsItsEpisodesAndAVideoWithAFramePerStep) {
  ASSERT_EQ(run_->launch_status, 0) << run_->launch_log;
  ASSERT_EQ(run_->record_status, 0) << run_->record_log;
  const auto recorded = usv::graph::read_recorded_episodes(run_->bag.string());
  const auto live = read_json(run_->out_dir / "episodes.json");
  ASSERT_EQ(recorded.episodes.size(), live["episodes"].size());
  int frames = 0;
  for (std::size_t i = 0; i < recorded.episodes.size(); ++i) {
    const auto expected = usv::eval::episode_from_json(live["episodes"][i]);
    EXPECT_EQ(recorded.episodes[i].path, expected.path) << "episode " << i;
    EXPECT_EQ(recorded.episodes[i].outcome, expected.outcome) << "episode " << i;
    frames += recorded.episodes[i].steps + 1 + 10;  // a frame per step, the end, 10 held (1 s)
  }
  EXPECT_DOUBLE_EQ(recorded.radar_range_m, 153.0);  // zhoushan_random.yaml

  const fs::path png = dir_->file("from_bag.png"), mp4 = dir_->file("from_bag.mp4");
  std::string out;
  ASSERT_EQ(usv::testing::run_command(
                {usv::testing::bin_dir() + "/usv", "chart", "render",
                 std::string(USV_SOURCE_DIR) + "/config/charts/zhoushan.yaml", "--bag", run_->bag.string(), "-o",
                 png.string(), "--video", mp4.string(), "--video-episodes", std::to_string(kEpisodes)},
                &out),
            0)
      << out;
  const cv::Mat img = cv::imread(png.string());
  ASSERT_FALSE(img.empty()) << out;
  // Each path ends in the green ring round its goal (6 px a cell, a 24 px title, 78 px of tick
  // margin on the left); the ring passes 9 px right of the centre.
  const auto chart = usv::chart_io::load_chart(kZhoushan);
  const int w = chart.grid.width(), h = chart.grid.height();
  for (const auto& e : recorded.episodes) {
    const cv::Vec3b px = img.at<cv::Vec3b>(24 + (h - 1 - e.goal.y) * 6 + 3, 78 + e.goal.x * 6 + 3 + 9);
    EXPECT_LT(px[2], 120) << "episode " << e.index << " ring " << px;
    EXPECT_GT(px[1], 120) << "episode " << e.index << " ring " << px;
  }
  cv::VideoCapture cap(mp4.string(), cv::CAP_FFMPEG);
  ASSERT_TRUE(cap.isOpened()) << out;
  int read = 0;
  for (cv::Mat m; cap.read(m);) ++read;
  EXPECT_EQ(read, frames) << out;
  EXPECT_EQ(cap.get(cv::CAP_PROP_FRAME_WIDTH), w * 6);
  EXPECT_EQ(cap.get(cv::CAP_PROP_FRAME_HEIGHT), 30 + h * 6);
  EXPECT_NE(out.find(std::to_string(frames) + " frames"), std::string::npos) << out;
}

#ifdef USV_NODE_EXECUTABLE
// The reference readers decode `file` from the schemas stored in it (tests/bag/js); their
// per-topic counts and /usv/state fields must equal ours.
nlohmann::json decode_with_foxglove_readers(const fs::path& bag) {
  std::string out;
  const int rc = usv::testing::run_command(
      {USV_NODE_EXECUTABLE, std::string(USV_BAG_JS_DIR) + "/decode_recording.js",
       (bag / "bag_0.mcap").string()},
      &out);
  EXPECT_EQ(rc, 0) << out;
  if (rc != 0) return nlohmann::json::object();
  const auto decoded = nlohmann::json::parse(out.substr(out.find('{')));
  const auto rec = usv::testing::load_recording(bag);
  const auto& counts = decoded.at("counts");
  EXPECT_EQ(counts.size(), rec.messages.size()) << out;
  for (const auto& [topic, messages] : rec.messages) {
    EXPECT_EQ(counts.value(topic, 0u), messages.size()) << topic;
  }
  const auto& states = decoded.at("states");
  EXPECT_EQ(states.size(), rec.states.size());
  for (std::size_t i = 0; i < std::min<std::size_t>(states.size(), rec.states.size()); ++i) {
    const auto& s = rec.states[i];
    EXPECT_EQ(states[i], nlohmann::json::array({s.episode(), s.step(), s.cell_x(), s.cell_y()}))
        << "state " << i;
  }
  return decoded;
}

// ros2msg (the default): @foxglove/rosmsg parses each schema, rosmsg2-serialization decodes.
TEST_F(RecordedDemo, Ros2ReadersDecodeEveryRecordedMessageFromItsRos2msgSchema) {
  ASSERT_EQ(run_->record_status, 0) << run_->record_log;
  const auto decoded = decode_with_foxglove_readers(run_->bag);
  ASSERT_FALSE(decoded.empty());
  EXPECT_EQ(decoded.at("profile"), "ros2");
  const auto& metadata = decoded.at("metadata");
  EXPECT_NE(std::find(metadata.begin(), metadata.end(), "rosbag2"), metadata.end()) << metadata;
  for (const auto& [topic, encoding] : decoded.at("encodings").items())
    EXPECT_EQ(encoding, "ros2msg") << topic;
  ASSERT_TRUE(decoded.at("counts").contains("/usv/chart"));
  // The Map panel's topic decodes too, to the last state's position.
  const auto rec = usv::testing::load_recording(run_->bag);
  ASSERT_FALSE(rec.fixes.empty());
  EXPECT_DOUBLE_EQ(decoded.at("fix").at("latitude").get<double>(), rec.fixes.back().latitude());
  EXPECT_DOUBLE_EQ(decoded.at("fix").at("longitude").get<double>(), rec.fixes.back().longitude());
}

// --schema-encoding omgidl: the same recording decodes through Foxglove's OMG IDL path.
class RecordedDemoOmgIdl : public RecordedDemo {
 protected:
  static void SetUpTestSuite() {
    dir_ = new usv::bag::testing::TempDir();
    const fs::path work = fs::path(dir_->file("run"));
    fs::create_directories(work);
    const auto launch = usv::testing::write_demo_launch_file(work);
    run_ = new usv::testing::RecordedRun(usv::testing::record_launch(
        work, launch, {"episodes:=2", "seed:=6"}, usv::testing::unique_domain(43), 120s,
        {"--schema-encoding", "omgidl"}));
  }
};

TEST_F(RecordedDemoOmgIdl, OmgIdlReadersDecodeEveryRecordedMessageFromItsIdlSchema) {
  ASSERT_EQ(run_->record_status, 0) << run_->record_log;
  const auto rec = usv::testing::load_recording(run_->bag);
  EXPECT_EQ(rec.types.at("/usv/chart"), "nav_msgs::msg::OccupancyGrid");
  const auto decoded = decode_with_foxglove_readers(run_->bag);
  ASSERT_FALSE(decoded.empty());
  EXPECT_EQ(decoded.at("profile"), "");
  for (const auto& [topic, encoding] : decoded.at("encodings").items())
    EXPECT_EQ(encoding, "omgidl") << topic;
}
#endif

// Each step's route, read back from the recording by its stamp, starts where the USV stood at
// that step and ends at the episode's goal: the views sit on the steps they were planned at.
// On the known Zhoushan chart the belief is the chart itself.
TEST_F(RecordedBeliefDemo, RecordingPutsTheBeliefAndARouteFromTheUsvOnEveryStep) {
  ASSERT_EQ(run_->launch_status, 0) << run_->launch_log;
  ASSERT_EQ(run_->record_status, 0) << run_->record_log;
  const auto chart = usv::chart_io::load_chart(kZhoushan);
  const auto recorded = usv::graph::read_recorded_episodes(run_->bag.string());
  ASSERT_EQ(recorded.episodes.size(), static_cast<std::size_t>(kBeliefEpisodes));
  const auto views =
      usv::graph::read_recorded_planner_views(run_->bag.string(), chart.grid, kBeliefEpisodes - 1);
  ASSERT_FALSE(views.beliefs.empty());
  EXPECT_EQ(views.beliefs.begin()->first, std::make_pair(0, 0));
  for (const auto& [at, belief] : views.beliefs)
    EXPECT_EQ(belief.occupancy(), chart.grid.occupancy()) << at.first << "/" << at.second;
  for (const auto& e : recorded.episodes) {
    for (int k = 0; k < e.steps; ++k) {
      const auto* route = views.route_at(e.index, k);
      ASSERT_NE(route, nullptr) << "episode " << e.index << " step " << k;
      ASSERT_FALSE(route->empty());
      EXPECT_EQ(route->front(), e.path[static_cast<std::size_t>(k)])
          << "episode " << e.index << " step " << k;
      EXPECT_EQ(route->back(), e.goal) << "episode " << e.index << " step " << k;
    }
  }
}

// The video from such a recording has the belief panel beside the chart (twice as wide, less
// the 8 px gap) with the belief's land and water in it, and the route's magenta dots.
TEST_F(RecordedBeliefDemo, VideoFromTheRecordingHasTheBeliefPanelAndTheRoute) {
  ASSERT_EQ(run_->launch_status, 0) << run_->launch_log;
  ASSERT_EQ(run_->record_status, 0) << run_->record_log;
  const fs::path mp4 = dir_->file("belief.mp4");
  std::string out;
  ASSERT_EQ(usv::testing::run_command({usv::testing::bin_dir() + "/usv", "chart", "render", kZhoushan,
                                       "--bag", run_->bag.string(), "--video", mp4.string(),
                                       "--video-episodes", "1"},
                                      &out),
            0)
      << out;
  cv::VideoCapture cap(mp4.string(), cv::CAP_FFMPEG);
  ASSERT_TRUE(cap.isOpened()) << out;
  const auto chart = usv::chart_io::load_chart(kZhoushan);
  const int w = chart.grid.width(), h = chart.grid.height();
  EXPECT_EQ(cap.get(cv::CAP_PROP_FRAME_WIDTH), 2 * w * 6 + 8);
  EXPECT_EQ(cap.get(cv::CAP_PROP_FRAME_HEIGHT), 30 + h * 6);
  cv::Mat first;
  ASSERT_TRUE(cap.read(first));
  const cv::Mat panel = first(cv::Rect(w * 6 + 8, 30, w * 6, h * 6));
  // "no belief map" would be one flat grey; the belief has water and land.
  cv::Scalar mean, stddev;
  cv::meanStdDev(panel, mean, stddev);
  EXPECT_GT(stddev[0], 20.0) << "the belief panel looks empty";
  int magenta = 0;
  for (int y = 0; y < panel.rows; ++y) {
    for (int x = 0; x < panel.cols; ++x) {
      const cv::Vec3b p = panel.at<cv::Vec3b>(y, x);
      magenta += p[0] > 150 && p[1] < 120 && p[2] > 150;
    }
  }
  EXPECT_GT(magenta, 50) << "no route drawn in the belief panel";
  std::string probe;
  ASSERT_EQ(usv::testing::run_command({"/usr/bin/ffprobe", "-v", "error", "-select_streams", "v:0",
                                       "-show_entries", "stream=width,height", "-of", "csv=p=0",
                                       mp4.string()},
                                      &probe),
            0)
      << probe;
  EXPECT_EQ(probe, std::to_string(2 * w * 6 + 8) + "," + std::to_string(30 + h * 6) + "\n");
}

#ifdef USV_NODE_EXECUTABLE
// Foxglove's readers decode /usv/belief from its ros2msg schema, with the chart's geometry.
TEST_F(RecordedBeliefDemo, Ros2ReadersDecodeTheBeliefWithTheChartsGeometry) {
  ASSERT_EQ(run_->record_status, 0) << run_->record_log;
  const auto decoded = decode_with_foxglove_readers(run_->bag);
  ASSERT_FALSE(decoded.empty());
  EXPECT_EQ(decoded.at("encodings").value("/usv/belief", ""), "ros2msg");
  EXPECT_EQ(decoded.at("types").value("/usv/belief", ""), "nav_msgs/msg/OccupancyGrid");
  EXPECT_EQ(decoded.at("types").value("/usv/plan", ""), "nav_msgs/msg/Path");
  const auto chart = usv::chart_io::load_chart(kZhoushan);
  const auto& belief = decoded.at("belief");
  ASSERT_TRUE(belief.is_object()) << decoded.dump();
  EXPECT_EQ(belief.at("width"), chart.grid.width());
  EXPECT_EQ(belief.at("height"), chart.grid.height());
  EXPECT_EQ(belief.at("cells"), chart.grid.width() * chart.grid.height());
  EXPECT_EQ(belief.at("frame_id"), "map");
  EXPECT_NEAR(belief.at("resolution").get<double>(), chart.grid.resolution(), 1e-3);
  EXPECT_DOUBLE_EQ(belief.at("origin_x").get<double>(), chart.grid.origin_x());
  EXPECT_DOUBLE_EQ(belief.at("origin_y").get<double>(), chart.grid.origin_y());
}
#endif
