#include "core/map/map_canvas.hpp"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/base/error.hpp"

namespace e2e::map {
namespace {

constexpr int kShift = 3;  // OpenCV draws at 1/8 pixel with this shift
constexpr double kScale = 1 << kShift;

}  // namespace

MapCanvas::MapCanvas(const Bounds& area, double pixels_per_m, int margin_px,
                     const cv::Scalar& background)
    : area_(area), ppm_(pixels_per_m), margin_(margin_px) {
  require(std::isfinite(pixels_per_m) && pixels_per_m > 0,
          "map drawing: pixels_per_m must be a positive number");
  require(margin_px >= 0, "map drawing: the margin must not be negative");
  const double w = std::ceil((area.max_x - area.min_x) * ppm_) + 2.0 * margin_;
  const double h = std::ceil((area.max_y - area.min_y) * ppm_) + 2.0 * margin_;
  require(w >= 1 && h >= 1 && w <= kMaxSidePx && h <= kMaxSidePx,
          "map drawing: a picture of " + std::to_string(w) + " x " + std::to_string(h) +
              " pixels is empty or larger than " + std::to_string(kMaxSidePx) +
              " on a side; lower pixels_per_m");
  image_ = cv::Mat(static_cast<int>(h), static_cast<int>(w), CV_8UC3, background);
}

cv::Point2d MapCanvas::to_pixel(const Point2& p) const {
  return {margin_ + (p.x - area_.min_x) * ppm_, margin_ + (area_.max_y - p.y) * ppm_};
}

cv::Point MapCanvas::fixed(const cv::Point2d& p) const {
  return {static_cast<int>(std::lround(p.x * kScale)), static_cast<int>(std::lround(p.y * kScale))};
}

void MapCanvas::fill(const std::vector<Point2>& polygon, const cv::Scalar& color) {
  if (polygon.size() < 3) return;
  std::vector<cv::Point> px;
  px.reserve(polygon.size());
  for (const Point2& p : polygon) px.push_back(fixed(to_pixel(p)));
  const cv::Point* pts = px.data();
  const int n = static_cast<int>(px.size());
  cv::fillPoly(image_, &pts, &n, 1, color, cv::LINE_AA, kShift);
}

void MapCanvas::polyline(const std::vector<Point2>& points, const cv::Scalar& color,
                         double width_m) {
  if (points.size() < 2) return;
  std::vector<cv::Point> px;
  px.reserve(points.size());
  for (const Point2& p : points) px.push_back(fixed(to_pixel(p)));
  const int thickness = std::max(1, static_cast<int>(std::lround(width_m * ppm_)));
  cv::polylines(image_, px, false, color, thickness, cv::LINE_AA, kShift);
}

void MapCanvas::dashed(const std::vector<Point2>& points, const cv::Scalar& color, double width_m,
                       double dash_m, double period_m) {
  if (points.size() < 2 || dash_m <= 0 || period_m <= 0) return;
  std::vector<double> along{0.0};  // distance from the polyline's start at each point
  for (std::size_t i = 1; i < points.size(); ++i) {
    along.push_back(along.back() +
                    std::hypot(points[i].x - points[i - 1].x, points[i].y - points[i - 1].y));
  }
  const auto at = [&](std::size_t i, double d) {
    const double span = along[i + 1] - along[i];
    const double u = span > 0 ? (d - along[i]) / span : 0.0;
    return Point2{points[i].x + u * (points[i + 1].x - points[i].x),
                  points[i].y + u * (points[i + 1].y - points[i].y)};
  };
  std::size_t i = 0;
  for (double begin = 0; begin < along.back(); begin += period_m) {
    const double end = std::min(begin + dash_m, along.back());
    while (i + 2 < points.size() && along[i + 1] <= begin) ++i;
    std::vector<Point2> dash{at(i, begin)};
    std::size_t j = i;
    while (j + 2 < points.size() && along[j + 1] < end) dash.push_back(points[++j]);
    dash.push_back(at(j, end));
    polyline(dash, color, width_m);
  }
}

void MapCanvas::line_px(const cv::Point2d& a, const cv::Point2d& b, const cv::Scalar& color,
                        int thickness_px) {
  cv::line(image_, fixed(a), fixed(b), color, thickness_px, cv::LINE_AA, kShift);
}

void MapCanvas::circle_px(const cv::Point2d& c, double radius_px, const cv::Scalar& color,
                          int thickness_px) {
  cv::circle(image_, fixed(c), static_cast<int>(std::lround(radius_px * kScale)), color,
             thickness_px, cv::LINE_AA, kShift);
}

void MapCanvas::text_px(const std::string& text, const cv::Point2d& at, double scale,
                        const cv::Scalar& color, int thickness_px, bool centred) {
  int baseline = 0;
  const cv::Size size =
      cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, thickness_px, &baseline);
  const cv::Point origin =
      centred ? cv::Point(static_cast<int>(std::lround(at.x - size.width / 2.0)),
                          static_cast<int>(std::lround(at.y + size.height / 2.0)))
              : cv::Point(static_cast<int>(std::lround(at.x)), static_cast<int>(std::lround(at.y)));
  cv::putText(image_, text, origin, cv::FONT_HERSHEY_SIMPLEX, scale, color, thickness_px,
              cv::LINE_AA);
}

std::vector<Point2> offset_polyline(const std::vector<Point2>& points, double offset) {
  std::vector<Point2> out;
  out.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point2& a = points[i > 0 ? i - 1 : i];
    const Point2& b = points[i + 1 < points.size() ? i + 1 : i];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double len = std::hypot(dx, dy);
    if (len <= 0) {
      out.push_back(points[i]);
      continue;
    }
    out.push_back({points[i].x - offset * dy / len, points[i].y + offset * dx / len});
  }
  return out;
}

}  // namespace e2e::map
