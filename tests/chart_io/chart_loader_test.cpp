#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "support/temp_dir.hpp"
#include "usv/chart_io/chart_loader.hpp"
#include "usv/config/config_node.hpp"

using namespace usv;

namespace {
const std::string kGoodYaml =
    "image: c.png\nresolution: 50\norigin: [10.0, 20.0, 0.0]\nnegate: 0\n"
    "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n";

// 4 x 3 image, white water, black land at image row 0 (north), column 0.
void write_png(const std::filesystem::path& p) {
  cv::Mat img(3, 4, CV_8UC1, cv::Scalar(255));
  img.at<std::uint8_t>(0, 0) = 0;
  img.at<std::uint8_t>(2, 3) = 128;  // grey: unknown in trinary mode
  cv::imwrite(p.string(), img);
}

std::string error_of(const std::filesystem::path& yaml) {
  try {
    chart_io::load_chart(yaml);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ChartLoader, LoadsThePapersZhoushanChart) {
  // The shipped chart: the paper's region on the UTM grid of zone 51N, 102 m square cells.
  const auto chart = chart_io::load_chart(std::string(USV_SOURCE_DIR) + "/config/charts/zhoushan.yaml");
  EXPECT_EQ(chart.grid.width(), 172);
  EXPECT_EQ(chart.grid.height(), 84);
  EXPECT_DOUBLE_EQ(chart.grid.resolution(), 102.0);
  EXPECT_GT(chart.grid.water_cell_count(), 5000);
  EXPECT_LT(chart.grid.water_cell_count(), 172 * 84);
  EXPECT_EQ(chart.name, "zhoushan");
}

TEST(ChartLoader, LoadsTheDegreeGridTheZhoushanChartWasRemadeFrom) {
  const auto chart = chart_io::load_chart(std::string(USV_SOURCE_DIR) + "/config/charts/degree/zhoushan.yaml");
  EXPECT_EQ(chart.grid.width(), 170);
  EXPECT_EQ(chart.grid.height(), 82);
  EXPECT_EQ(chart.name, "zhoushan");
}

TEST(ChartLoader, PutsImageRowZeroAtTheNorthEdge) {
  usv::testing::TempDir dir;
  write_png(dir.path() / "c.png");
  const auto chart = chart_io::load_chart(dir.write("c.yaml", kGoodYaml));
  EXPECT_FALSE(chart.grid.is_water({0, 2}));  // image (row 0, col 0) = cell (0, height-1)
  EXPECT_TRUE(chart.grid.is_water({0, 0}));
  EXPECT_EQ(chart.grid.value({3, 0}), core::kUnknown);
  EXPECT_DOUBLE_EQ(chart.grid.origin_x(), 10.0);
}

TEST(ChartLoader, InvertsShadesWithNegate) {
  usv::testing::TempDir dir;
  cv::Mat img(2, 2, CV_8UC1, cv::Scalar(0));
  img.at<std::uint8_t>(0, 0) = 255;
  cv::imwrite((dir.path() / "c.png").string(), img);
  std::string y = kGoodYaml;
  y.replace(y.find("negate: 0"), 9, "negate: 1");
  const auto chart = chart_io::load_chart(dir.write("c.yaml", y));
  EXPECT_FALSE(chart.grid.is_water({0, 1}));
  EXPECT_TRUE(chart.grid.is_water({1, 1}));
}

TEST(ChartLoader, ScalesInBetweenShadesInScaleMode) {
  chart_io::ChartMetadata m;
  m.mode = chart_io::MapMode::kScale;
  EXPECT_EQ(chart_io::occupancy_from_shade(255, 1.0, m), 0);
  EXPECT_EQ(chart_io::occupancy_from_shade(0, 1.0, m), 100);
  const auto mid = chart_io::occupancy_from_shade(128, 1.0, m);
  EXPECT_GT(mid, 0);
  EXPECT_LT(mid, 100);
}

struct BadChart {
  std::string name;
  std::string yaml;
  std::string expected;  // a piece of the error message
};

class ChartLoaderBadInput : public ::testing::TestWithParam<BadChart> {};

TEST_P(ChartLoaderBadInput, NamesTheFileAndTheProblem) {
  usv::testing::TempDir dir;
  write_png(dir.path() / "c.png");
  const auto yaml = dir.write("bad.yaml", GetParam().yaml);
  const std::string err = error_of(yaml);
  EXPECT_NE(err.find("bad.yaml"), std::string::npos) << err;
  EXPECT_NE(err.find(GetParam().expected), std::string::npos) << err;
}

std::string without(const std::string& key) {
  std::string y = kGoodYaml;
  const auto p = y.find(key + ":");
  y.erase(p, y.find('\n', p) - p + 1);
  return y;
}
std::string with(const std::string& key, const std::string& value) {
  std::string y = without(key);
  return y + key + ": " + value + "\n";
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ChartLoaderBadInput,
    ::testing::Values(
        BadChart{"no_image", without("image"), "image: missing required key"},
        BadChart{"no_resolution", without("resolution"), "resolution: missing"},
        BadChart{"no_origin", without("origin"), "origin: missing"},
        BadChart{"no_negate", without("negate"), "negate: missing"},
        BadChart{"no_occupied", without("occupied_thresh"), "occupied_thresh: missing"},
        BadChart{"text_resolution", with("resolution", "fine"), "resolution: expected a number"},
        BadChart{"zero_resolution", with("resolution", "0"),
                 "resolution: expected metres per cell from 0.001 to 1e+06, got 0"},
        // Read, printed as 0.000000, and every radar window overflowed.
        BadChart{"vanishing_resolution", with("resolution", "1e-300"),
                 "resolution: expected metres per cell from 0.001 to 1e+06, got 1e-300"},
        BadChart{"huge_resolution", with("resolution", "1e300"),
                 "resolution: expected metres per cell from 0.001 to 1e+06, got 1e+300"},
        BadChart{"short_origin", with("origin", "[1, 2]"), "origin: expected [x, y, yaw]"},
        BadChart{"negate_two", with("negate", "2"), "negate: expected 0 or 1"},
        BadChart{"thresholds_crossed", with("free_thresh", "0.9"), "free_thresh: must be below"},
        BadChart{"bad_mode", with("mode", "fuzzy"), "mode: expected trinary, scale or raw"},
        BadChart{"missing_image", with("image", "nothere.png"), "does not exist"},
        BadChart{"not_yaml", "image: [unclosed\n", "not valid YAML"},
        BadChart{"not_a_mapping", "- 1\n- 2\n", "must be a mapping"}),
    [](const auto& info) { return info.param.name; });

TEST(ChartLoader, RejectsAFileThatIsNotAnImage) {
  usv::testing::TempDir dir;
  dir.write("c.png", "this is not a png");
  const std::string err = error_of(dir.write("c.yaml", kGoodYaml));
  EXPECT_NE(err.find("not an image OpenCV can read"), std::string::npos) << err;
}

TEST(ChartLoader, RejectsAnAllLandChart) {
  usv::testing::TempDir dir;
  cv::imwrite((dir.path() / "c.png").string(), cv::Mat(3, 3, CV_8UC1, cv::Scalar(0)));
  const std::string err = error_of(dir.write("c.yaml", kGoodYaml));
  EXPECT_NE(err.find("no water cells"), std::string::npos) << err;
}

TEST(ChartLoader, ReportsAMissingYamlFile) {
  const std::string err = error_of("/nonexistent/chart.yaml");
  EXPECT_NE(err.find("/nonexistent/chart.yaml: cannot open"), std::string::npos) << err;
}

// A 70-byte PNG whose header claims 30000 x 30000 pixels (within OpenCV's own limit of 2^30):
// refused from the header, before OpenCV allocates 900 MB to decode it.
TEST(ChartLoader, RefusesAnImageHeaderBeyondTheCellLimitBeforeDecoding) {
  usv::testing::TempDir dir;
  std::vector<std::uint8_t> png;
  cv::imencode(".png", cv::Mat(1, 1, CV_8UC1, cv::Scalar(255)), png);
  for (int at : {16, 20}) {  // IHDR width and height, big-endian
    png[at] = 0x00, png[at + 1] = 0x00, png[at + 2] = 0x75, png[at + 3] = 0x30;
  }
  std::ofstream(dir.path() / "c.png", std::ios::binary)
      .write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  const std::string err = error_of(dir.write("c.yaml", kGoodYaml));
  EXPECT_NE(err.find("30000x30000 pixels, more than the limit of 67108864 cells"),
            std::string::npos)
      << err;
}

TEST(ChartLoader, RefusesAPgmHeaderBeyondTheCellLimit) {
  usv::testing::TempDir dir;
  dir.write("c.png", "P5\n# a comment\n9000 9000\n255\n");
  const std::string err = error_of(dir.write("c.yaml", kGoodYaml));
  EXPECT_NE(err.find("9000x9000 pixels, more than the limit"), std::string::npos) << err;
}

// A device would never end (/dev/zero) or block (a FIFO): only regular files are read.
TEST(ChartLoader, RefusesAnImageThatIsNotARegularFile) {
  usv::testing::TempDir dir;
  std::string y = kGoodYaml;
  y.replace(y.find("c.png"), 5, "/dev/zero");
  const std::string err = error_of(dir.write("c.yaml", y));
  EXPECT_NE(err.find("/dev/zero is not a regular file"), std::string::npos) << err;
}

// Found by fuzz_chart: an image name longer than the file system allows (NAME_MAX, 255 bytes)
// made std::filesystem::exists throw filesystem_error, which named neither the chart nor its key.
TEST(ChartLoader, AnImageNameTooLongForTheFileSystemIsAChartErrorNamingTheFileAndKey) {
  usv::testing::TempDir dir;
  std::string y = kGoodYaml;
  y.replace(y.find("c.png"), 5, std::string(300, 'i') + ".png");
  const auto yaml = dir.write("c.yaml", y);
  try {
    chart_io::load_chart(yaml);
    FAIL() << "a chart loaded with an image name of 304 bytes";
  } catch (const chart_io::ChartError& e) {
    const std::string err = e.what();
    EXPECT_NE(err.find(yaml.string() + ": image: "), std::string::npos) << err;
    EXPECT_NE(err.find("cannot be looked up: File name too long"), std::string::npos) << err;
  }
}
