#include "core/eval/topdown_view.hpp"

#include <array>
#include <cmath>
#include <string>

#include <opencv2/imgproc.hpp>

#include "core/base/error.hpp"
#include "core/map/map_drawer.hpp"

namespace e2e::eval {
namespace {

constexpr int kShift = 3;  // OpenCV draws at 1/8 pixel with this shift
constexpr double kSubpixel = 1 << kShift;
constexpr double kMaxPixelsPerM = 20.0;

// BGR.
const cv::Scalar kEgo(200, 90, 20);
const cv::Scalar kOutline(25, 25, 25);
const cv::Scalar kNose(245, 245, 245);
const cv::Scalar kBrake(30, 30, 235);

cv::Scalar light_color(world::LightState s) {
  switch (s) {
    case world::LightState::kGreen:
      return {60, 200, 60};
    case world::LightState::kYellow:
      return {30, 210, 245};
    case world::LightState::kRed:
      return {40, 40, 230};
    case world::LightState::kNone:
      break;
  }
  return {128, 128, 128};
}

bool same_route(const std::vector<map::RouteSegment>& a, const std::vector<map::RouteSegment>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].lane != b[i].lane || a[i].begin != b[i].begin || a[i].end != b[i].end) return false;
  }
  return true;
}

}  // namespace

TopdownView::TopdownView(const world::World& world, double pixels_per_m) : ppm_(pixels_per_m) {
  require(std::isfinite(pixels_per_m) && pixels_per_m > 0 && pixels_per_m <= kMaxPixelsPerM,
          "top-down view: pixels_per_m must be in (0, 20], got " + std::to_string(pixels_per_m));
  map::DrawOptions options;
  options.pixels_per_m = pixels_per_m;
  options.show_lights = false;               // drawn per frame with their state
  options.show_signs = pixels_per_m >= 3.0;  // at smaller scales they hide the roads
  // The margin scales with the picture so that small views are not mostly border.
  options.margin_px = static_cast<int>(std::lround(std::max(4.0, 5.0 * pixels_per_m)));
  margin_ = options.margin_px;
  bounds_ = world.network().stats().bounds;
  network_ = &world.network();
  route_ = world.route().segments();
  background_ = map::draw_map(world.network(), &world.route(), options);
}

bool TopdownView::shows(const world::World& world, double pixels_per_m) const {
  return pixels_per_m == ppm_ && network_ == &world.network() &&
         same_route(route_, world.route().segments());
}

cv::Point TopdownView::to_pixel(double x, double y) const {
  const double px = margin_ + (x - bounds_.min_x) * ppm_;
  const double py = margin_ + (bounds_.max_y - y) * ppm_;
  return {static_cast<int>(std::lround(px * kSubpixel)),
          static_cast<int>(std::lround(py * kSubpixel))};
}

void TopdownView::draw(const world::World& world, cv::Mat& frame) {
  background_.copyTo(frame);
  world.snapshot(snapshot_);

  const int dot = std::max(2, static_cast<int>(std::lround(0.9 * ppm_)));
  const auto& lights = world.network().traffic_lights();
  for (std::size_t i = 0; i < lights.size() && i < snapshot_.lights.size(); ++i) {
    const cv::Scalar color = light_color(snapshot_.lights[i]);
    for (const map::StopLine& line : lights[i].stop_lines) {
      cv::circle(frame, to_pixel(line.center.x, line.center.y), dot * static_cast<int>(kSubpixel),
                 color, cv::FILLED, cv::LINE_AA, kShift);
    }
  }

  // The ego last, so that it is on top where boxes overlap in a collision.
  const std::size_t n = snapshot_.vehicles.size();
  for (std::size_t k = 1; k <= n; ++k) {
    const std::size_t i = k % n;
    const world::VehicleSnapshot& v = snapshot_.vehicles[i];
    const double c = std::cos(v.pose.yaw), s = std::sin(v.pose.yaw);
    const double hl = 0.5 * v.dimensions.length, hw = 0.5 * v.dimensions.width;
    const double x = v.pose.position.x, y = v.pose.position.y;
    auto corner = [&](double f, double l) {
      return to_pixel(x + c * f - s * l, y + s * f + c * l);
    };
    const std::array<cv::Point, 4> box{corner(hl, hw), corner(hl, -hw), corner(-hl, -hw),
                                       corner(-hl, hw)};
    const cv::Scalar body = v.ego ? kEgo : cv::Scalar(v.color[2], v.color[1], v.color[0]);
    cv::fillConvexPoly(frame, box.data(), 4, body, cv::LINE_AA, kShift);
    cv::polylines(frame, std::vector<cv::Point>(box.begin(), box.end()), true, kOutline, 1,
                  cv::LINE_AA, kShift);
    // The front quarter marked, so the heading reads at a glance.
    const std::array<cv::Point, 4> nose{corner(hl, hw * 0.7), corner(hl, -hw * 0.7),
                                        corner(hl * 0.6, -hw * 0.7), corner(hl * 0.6, hw * 0.7)};
    cv::fillConvexPoly(frame, nose.data(), 4, kNose, cv::LINE_AA, kShift);
    if (v.braking) {
      const std::array<cv::Point, 4> tail{corner(-hl, hw), corner(-hl, -hw),
                                          corner(-hl * 0.85, -hw), corner(-hl * 0.85, hw)};
      cv::fillConvexPoly(frame, tail.data(), 4, kBrake, cv::LINE_AA, kShift);
    }
  }
}

}  // namespace e2e::eval
