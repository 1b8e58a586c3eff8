// Per-run trajectories in the benchmark result and their plot on the town map.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>

#include "core/base/error.hpp"
#include "core/eval/autopilot_agent.hpp"
#include "core/eval/route_benchmark.hpp"
#include "core/eval/trajectory_plot.hpp"
#include "core/map/map_drawer.hpp"

namespace e2e::eval {
namespace {

BenchmarkResult autopilot_runs(int runs, double seconds) {
  BenchmarkConfig c;
  c.town = "town2";
  c.runs = runs;
  c.vehicles = 0;
  c.time_limit_s = seconds;
  AutopilotAgent agent;
  return run_route_benchmark(c, agent);
}

TEST(Trajectory, APointEveryHalfSecondFromTheStartToTheEnd) {
  const BenchmarkResult r = autopilot_runs(2, 3.05);
  ASSERT_EQ(r.runs.size(), 2u);
  ASSERT_EQ(r.routes.size(), 2u);
  for (const RunResult& run : r.runs) {
    // 61 steps: the start, steps 10, 20, ..., 60 and the end at 61.
    EXPECT_EQ(run.steps, 61u);
    ASSERT_EQ(run.trajectory.size(), 2u * 8u);
    // The autopilot leaves the start and moves less than 0.5 s at 20 m/s between points.
    double travelled = 0;
    for (std::size_t k = 2; k < run.trajectory.size(); k += 2) {
      const double d =
          std::hypot(static_cast<double>(run.trajectory[k] - run.trajectory[k - 2]),
                     static_cast<double>(run.trajectory[k + 1] - run.trajectory[k - 1]));
      EXPECT_LT(d, 10.0);
      travelled += d;
    }
    EXPECT_GT(travelled, 1.0);
  }
}

TEST(Trajectory, PlotDrawsEveryRunOverTheMap) {
  const BenchmarkResult r = autopilot_runs(1, 4.0);
  const cv::Mat plot = draw_trajectories(r, 2.0);
  map::DrawOptions options;
  options.pixels_per_m = 2.0;
  options.show_signs = false;
  const cv::Mat map = map::draw_map(r.routes[0].network(), &r.routes[0], options);
  ASSERT_EQ(plot.size(), map.size());
  // The trajectory's last point is drawn over (a cross marks the end).
  const map::Bounds b = r.routes[0].network().stats().bounds;
  const auto& t = r.runs[0].trajectory;
  const int x =
      static_cast<int>(options.margin_px + (static_cast<double>(t[t.size() - 2]) - b.min_x) * 2.0);
  const int y =
      static_cast<int>(options.margin_px + (b.max_y - static_cast<double>(t.back())) * 2.0);
  EXPECT_NE(plot.at<cv::Vec3b>(y, x), map.at<cv::Vec3b>(y, x));

  const std::string path =
      (std::filesystem::temp_directory_path() / "e2e_trajectory_test.png").string();
  write_trajectories_png(r, 2.0, path);
  EXPECT_EQ(cv::imread(path).size(), plot.size());
  std::filesystem::remove(path);

  EXPECT_THROW(draw_trajectories(BenchmarkResult{}, 2.0), Error);
  EXPECT_THROW(draw_trajectories(r, 0.0), Error);
  EXPECT_THROW(write_trajectories_png(r, 2.0, "/nonexistent/dir/plot.png"), Error);
}

}  // namespace
}  // namespace e2e::eval
