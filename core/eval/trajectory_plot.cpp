#include "core/eval/trajectory_plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string_view>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/base/atomic_file.hpp"
#include "core/base/error.hpp"
#include "core/map/map_drawer.hpp"

namespace e2e::eval {
namespace {

constexpr int kShift = 3;  // OpenCV's 1/8 pixel coordinates
constexpr double kSubpixel = 1 << kShift;

// BGR, distinct from each other and from the route's blue and the map's greys and greens.
const std::array<cv::Scalar, 10> kPalette{cv::Scalar(14, 127, 255),  cv::Scalar(40, 39, 214),
                                          cv::Scalar(189, 103, 148), cv::Scalar(44, 160, 44),
                                          cv::Scalar(75, 86, 140),   cv::Scalar(194, 119, 227),
                                          cv::Scalar(34, 189, 188),  cv::Scalar(207, 190, 23),
                                          cv::Scalar(30, 30, 30),    cv::Scalar(245, 245, 245)};

bool same_segments(const map::Route& a, const map::Route& b) {
  const auto& x = a.segments();
  const auto& y = b.segments();
  if (x.size() != y.size()) return false;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i].lane != y[i].lane || x[i].begin != y[i].begin || x[i].end != y[i].end) return false;
  return true;
}

}  // namespace

cv::Mat draw_trajectories(const BenchmarkResult& result, double pixels_per_m) {
  require(!result.runs.empty() && result.routes.size() == result.runs.size(),
          "trajectory plot: the result has no runs");
  require(std::isfinite(pixels_per_m) && pixels_per_m > 0 && pixels_per_m <= 20,
          "trajectory plot: pixels_per_m must be in (0, 20], got " + std::to_string(pixels_per_m));
  const map::Route& first = result.routes.front();
  const bool one_route = std::all_of(result.routes.begin(), result.routes.end(),
                                     [&](const map::Route& r) { return same_segments(r, first); });
  map::DrawOptions options;
  options.pixels_per_m = pixels_per_m;
  options.show_signs = pixels_per_m >= 3.0;
  const map::RoadNetwork& network = first.network();
  cv::Mat image = map::draw_map(network, one_route ? &first : nullptr, options);
  const map::Bounds b = network.stats().bounds;
  const auto pixel = [&](double x, double y) {
    return cv::Point(static_cast<int>(std::lround(
                         (options.margin_px + (x - b.min_x) * pixels_per_m) * kSubpixel)),
                     static_cast<int>(std::lround(
                         (options.margin_px + (b.max_y - y) * pixels_per_m) * kSubpixel)));
  };
  const int width = std::max(2, static_cast<int>(std::lround(0.6 * pixels_per_m)));
  const int mark = std::max(4, static_cast<int>(std::lround(2.0 * pixels_per_m)));
  for (std::size_t i = 0; i < result.runs.size(); ++i) {
    const RunResult& run = result.runs[i];
    const cv::Scalar color = kPalette[i % kPalette.size()];
    std::vector<cv::Point> points;
    for (std::size_t k = 0; k + 1 < run.trajectory.size(); k += 2)
      points.push_back(pixel(static_cast<double>(run.trajectory[k]),
                             static_cast<double>(run.trajectory[k + 1])));
    if (points.empty()) continue;
    cv::polylines(image, points, false, color, width, cv::LINE_AA, kShift);
    cv::circle(image, points.front(), mark * static_cast<int>(kSubpixel), color, 2, cv::LINE_AA,
               kShift);
    const cv::Point end = points.back();
    const cv::Point dx(mark * static_cast<int>(kSubpixel), mark * static_cast<int>(kSubpixel));
    const cv::Point dy(mark * static_cast<int>(kSubpixel), -mark * static_cast<int>(kSubpixel));
    cv::line(image, end - dx, end + dx, color, 2, cv::LINE_AA, kShift);
    cv::line(image, end - dy, end + dy, color, 2, cv::LINE_AA, kShift);
  }
  // The legend under the town's name.
  const int line = 16, x0 = 12, y0 = 30;
  const int rows = static_cast<int>(result.runs.size());
  cv::rectangle(image, cv::Rect(x0 - 6, y0, 270, rows * line + 8), cv::Scalar(255, 255, 255),
                cv::FILLED);
  for (int i = 0; i < rows; ++i) {
    const RunResult& run = result.runs[static_cast<std::size_t>(i)];
    char text[96];
    std::snprintf(text, sizeof text, "run %d  %3.0f%%  %s  %s", run.index + 1,
                  100.0 * run.route_completion, world::episode_status_name(run.status),
                  run.weather.c_str());
    const int y = y0 + 4 + (i + 1) * line - 4;
    cv::line(image, cv::Point(x0, y - 4), cv::Point(x0 + 16, y - 4),
             kPalette[static_cast<std::size_t>(i) % kPalette.size()], 3, cv::LINE_AA);
    cv::putText(image, text, cv::Point(x0 + 22, y), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(20, 20, 20), 1, cv::LINE_AA);
  }
  return image;
}

void write_trajectories_png(const BenchmarkResult& result, double pixels_per_m,
                            const std::string& path) {
  require(!path.empty(), "trajectory plot: the path is empty");
  const cv::Mat image = draw_trajectories(result, pixels_per_m);
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", image, png))
    fail(ErrorCode::kInternal, "trajectory plot: PNG encoding failed for '" + path + "'");
  write_file_atomic(path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

}  // namespace e2e::eval
