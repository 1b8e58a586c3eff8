// The top-down map picture: its size follows the map and the scale, roads, sidewalks and the
// route show, and bad options or paths are reported.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>

#include "core/base/error.hpp"
#include "core/map/default_route.hpp"
#include "core/map/map_drawer.hpp"
#include "tests/map/towns_test_support.hpp"

namespace e2e::map {
namespace {

// Share of pixels within `tolerance` of a BGR colour.
double share_of(const cv::Mat& image, const cv::Vec3b& color, int tolerance) {
  int n = 0;
  for (int r = 0; r < image.rows; ++r) {
    for (int c = 0; c < image.cols; ++c) {
      const cv::Vec3b p = image.at<cv::Vec3b>(r, c);
      n += std::abs(p[0] - color[0]) <= tolerance && std::abs(p[1] - color[1]) <= tolerance &&
           std::abs(p[2] - color[2]) <= tolerance;
    }
  }
  return static_cast<double>(n) / (image.rows * image.cols);
}

const cv::Vec3b kAsphalt(72, 72, 72), kSidewalk(190, 192, 192), kRoute(235, 120, 30);

TEST(MapDrawer, PictureSizeFollowsTheMapAndTheScale) {
  const RoadNetwork& net = test::network_of("town2");
  DrawOptions options;
  options.pixels_per_m = 2;
  options.margin_px = 10;
  const cv::Mat image = draw_map(net, nullptr, options);
  const Bounds& b = net.stats().bounds;
  EXPECT_EQ(image.type(), CV_8UC3);
  EXPECT_EQ(image.cols, static_cast<int>(std::ceil((b.max_x - b.min_x) * 2)) + 20);
  EXPECT_EQ(image.rows, static_cast<int>(std::ceil((b.max_y - b.min_y) * 2)) + 20);
}

class MapDrawerTowns : public ::testing::TestWithParam<std::string> {};

TEST_P(MapDrawerTowns, ShowsRoadsSidewalksAndTheRoute) {
  E2E_REQUIRE_ANY_TOWN(GetParam());
  const RoadNetwork& net = test::network_of(GetParam());
  DrawOptions options;
  options.pixels_per_m = 2;
  const cv::Mat plain = draw_map(net, nullptr, options);
  EXPECT_GT(share_of(plain, kAsphalt, 2), 0.08);
  EXPECT_GT(share_of(plain, kSidewalk, 2), 0.04);
  EXPECT_LT(share_of(plain, kRoute, 40), 0.001);
  const Route route = default_route(net);
  const cv::Mat with_route = draw_map(net, &route, options);
  EXPECT_GT(share_of(with_route, kRoute, 60), 0.005);
}

INSTANTIATE_TEST_SUITE_P(Towns, MapDrawerTowns, ::testing::Values("town1", "Town01"));

TEST(MapDrawer, WritesPngAndReportsBadInput) {
  const RoadNetwork& net = test::network_of("town2");
  const std::string dir = ::testing::TempDir() + "/drawer_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  DrawOptions options;
  options.pixels_per_m = 1.5;
  write_map_png(net, nullptr, options, dir + "/town2.png");
  const cv::Mat read = cv::imread(dir + "/town2.png");
  const cv::Mat drawn = draw_map(net, nullptr, options);
  ASSERT_FALSE(read.empty());
  EXPECT_EQ(read.size(), drawn.size());
  EXPECT_EQ(cv::norm(read, drawn, cv::NORM_INF), 0);
  try {
    write_map_png(net, nullptr, options, dir + "/no/such/dir/town2.png");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kIo);
    EXPECT_NE(std::string(e.what()).find("no/such/dir/town2.png"), std::string::npos) << e.what();
  }
  for (double ppm : {0.0, -1.0, 1000.0}) {
    options.pixels_per_m = ppm;
    try {
      draw_map(net, nullptr, options);
      FAIL() << "expected an error for " << ppm;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kInvalidArg);
      EXPECT_NE(std::string(e.what()).find("pixels_per_m"), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace e2e::map
