#pragma once
// A top-down picture of a map area: metres (x east, y north) to pixels (north up), and the few
// drawing primitives the map drawer needs, with sub-pixel precision and anti-aliasing.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/map/road_network.hpp"

namespace e2e::map {

class MapCanvas {
 public:
  // Error(kInvalidArg) when the picture would be empty or larger than kMaxSidePx on a side.
  static constexpr int kMaxSidePx = 16384;
  MapCanvas(const Bounds& area, double pixels_per_m, int margin_px, const cv::Scalar& background);

  cv::Mat& image() { return image_; }
  double pixels_per_m() const { return ppm_; }
  cv::Point2d to_pixel(const Point2& p) const;

  void fill(const std::vector<Point2>& polygon, const cv::Scalar& color);
  // A line `width_m` metres wide, never thinner than one pixel.
  void polyline(const std::vector<Point2>& points, const cv::Scalar& color, double width_m);
  // Dashes of `dash_m` metres every `period_m` metres along the polyline.
  void dashed(const std::vector<Point2>& points, const cv::Scalar& color, double width_m,
              double dash_m, double period_m);
  void line_px(const cv::Point2d& a, const cv::Point2d& b, const cv::Scalar& color,
               int thickness_px);
  void circle_px(const cv::Point2d& c, double radius_px, const cv::Scalar& color,
                 int thickness_px);  // thickness < 0: filled
  // Text centred on `at`, or starting there on its baseline.
  void text_px(const std::string& text, const cv::Point2d& at, double scale,
               const cv::Scalar& color, int thickness_px, bool centred = true);

 private:
  cv::Point fixed(const cv::Point2d& p) const;  // for OpenCV's shifted coordinates

  Bounds area_;
  double ppm_;
  int margin_;
  cv::Mat image_;
};

// The polyline shifted sideways by `offset` metres (+ to the left of its direction).
std::vector<Point2> offset_polyline(const std::vector<Point2>& points, double offset);

}  // namespace e2e::map
