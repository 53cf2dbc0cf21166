#include "usv/pictures/knowledge_png.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "support/temp_dir.hpp"

using namespace usv;

namespace {
// Truth and belief on a 4x1 strip: water both, land both, phantom land, uncharted land;
// and a fifth cell unknown on the believed chart.
const core::Grid kTruth(5, 1, 10.0,
                        {core::kFree, core::kOccupied, core::kFree, core::kOccupied, core::kFree});
const core::Grid kBelieved(5, 1, 10.0,
                           {core::kFree, core::kOccupied, core::kOccupied, core::kFree,
                            core::kUnknown});

cv::Vec3b pixel_of_cell(const cv::Mat& img, int x, int ppc, int title_h) {
  return img.at<cv::Vec3b>(title_h + ppc / 2, x * ppc + ppc / 2);
}
}  // namespace

TEST(KnowledgePng, ColoursEachCategoryApartAndAddsALegend) {
  usv::testing::TempDir dir;
  const auto out = dir.path() / "sub" / "k.png";
  pictures::write_knowledge_png(kTruth, kBelieved, out, {10, ""});
  const cv::Mat img = cv::imread(out.string());
  ASSERT_FALSE(img.empty());
  EXPECT_GE(img.cols, 480);     // room for the legend
  EXPECT_GT(img.rows, 1 * 10);  // chart row plus legend
  std::vector<cv::Vec3b> colours;
  for (int x = 0; x < 5; ++x) colours.push_back(pixel_of_cell(img, x, 10, 0));
  for (int a = 0; a < 5; ++a)
    for (int b = a + 1; b < 5; ++b) EXPECT_NE(colours[a], colours[b]) << a << " vs " << b;
  EXPECT_EQ(colours[3], cv::Vec3b(30, 30, 220));  // uncharted land: red
}

TEST(KnowledgePng, RejectsGridsOfDifferentSizesAndUnwritablePaths) {
  const core::Grid other(3, 1, 10.0, {0, 0, 0});
  EXPECT_THROW(pictures::write_knowledge_png(kTruth, other, "/tmp/x.png"), std::invalid_argument);
  EXPECT_THROW(pictures::write_knowledge_png(kTruth, kBelieved, "/proc/no/such/dir/k.png"),
               std::runtime_error);
}
