#include "core/map/map_drawer.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/base/atomic_file.hpp"
#include "core/base/error.hpp"
#include "core/map/map_canvas.hpp"

namespace e2e::map {
namespace {

// BGR.
const cv::Scalar kGround(128, 150, 134);
const cv::Scalar kAsphalt(72, 72, 72);
const cv::Scalar kShoulder(86, 86, 86);
const cv::Scalar kParking(98, 98, 98);
const cv::Scalar kOtherLane(110, 124, 116);
const cv::Scalar kSidewalk(190, 192, 192);
const cv::Scalar kCurb(232, 232, 232);
const cv::Scalar kWhite(245, 245, 245);
const cv::Scalar kYellow(40, 200, 250);
const cv::Scalar kBlack(20, 20, 20);
const cv::Scalar kRoute(235, 120, 30);
const cv::Scalar kSignRing(40, 40, 210);

// Broken lines: 3 m dashes every 9 m, as on CARLA's town roads.
constexpr double kDashM = 3.0, kDashPeriodM = 9.0;

cv::Scalar lane_color(odr::LaneType type) {
  switch (type) {
    case odr::LaneType::kDriving:
    case odr::LaneType::kEntry:
    case odr::LaneType::kExit:
    case odr::LaneType::kOnRamp:
    case odr::LaneType::kOffRamp:
    case odr::LaneType::kConnectingRamp:
    case odr::LaneType::kBidirectional:
    case odr::LaneType::kBiking:
    case odr::LaneType::kStop:
      return kAsphalt;
    case odr::LaneType::kShoulder:
      return kShoulder;
    case odr::LaneType::kParking:
      return kParking;
    default:
      return kOtherLane;
  }
}

cv::Scalar mark_color(odr::MarkColor color) {
  switch (color) {
    case odr::MarkColor::kYellow:
      return kYellow;
    case odr::MarkColor::kBlue:
      return {200, 90, 30};
    case odr::MarkColor::kGreen:
      return {60, 170, 60};
    case odr::MarkColor::kRed:
      return {40, 40, 210};
    case odr::MarkColor::kOrange:
      return {30, 140, 250};
    default:
      return kWhite;
  }
}

// The convex hull of a junction's drivable lanes: its road surface, gaps between lanes included.
std::vector<Point2> junction_surface(const RoadNetwork& network, const JunctionInfo& junction) {
  std::vector<cv::Point2f> points;
  for (LaneId lane : junction.lanes) {
    for (const Point2& p : network.lane_outline(lane)) {
      points.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
    }
  }
  std::vector<Point2> hull;
  if (points.size() < 3) return hull;
  std::vector<cv::Point2f> out;
  cv::convexHull(points, out);
  for (const cv::Point2f& p : out)
    hull.push_back({static_cast<double>(p.x), static_cast<double>(p.y)});
  return hull;
}

void draw_ground(MapCanvas& canvas, const RoadNetwork& network) {
  // Not JunctionInfo::outline: that hull takes in the sidewalk corners of junctions too.
  for (const JunctionInfo& j : network.junctions()) {
    canvas.fill(junction_surface(network, j), kAsphalt);
  }
  // Road surface first, then sidewalks over it, so that a junction's corners show their kerbs.
  for (const Lane& lane : network.lanes()) {
    if (lane.type == odr::LaneType::kSidewalk || lane.type == odr::LaneType::kNone) continue;
    canvas.fill(network.lane_outline(lane.id), lane_color(lane.type));
  }
  for (const Lane& lane : network.lanes()) {
    if (lane.type == odr::LaneType::kSidewalk)
      canvas.fill(network.lane_outline(lane.id), kSidewalk);
  }
  for (const CurbLine& curb : network.curbs()) canvas.polyline(curb.points, kCurb, 0.25);
}

void draw_marks(MapCanvas& canvas, const RoadNetwork& network) {
  for (const MarkLine& mark : network.marks()) {
    const cv::Scalar color = mark_color(mark.color);
    const double w = std::max(mark.width, 0.12);
    // Double lines: the first named line is on the left of the lane's direction.
    const auto double_line = [&](bool left_broken, bool right_broken) {
      const auto left = offset_polyline(mark.points, 1.5 * w);
      const auto right = offset_polyline(mark.points, -1.5 * w);
      if (left_broken)
        canvas.dashed(left, color, w, kDashM, kDashPeriodM);
      else
        canvas.polyline(left, color, w);
      if (right_broken)
        canvas.dashed(right, color, w, kDashM, kDashPeriodM);
      else
        canvas.polyline(right, color, w);
    };
    switch (mark.type) {
      case odr::MarkType::kNone:
      case odr::MarkType::kGrass:
        break;
      case odr::MarkType::kCurb:
        canvas.polyline(mark.points, kCurb, 0.25);
        break;
      case odr::MarkType::kBroken:
      case odr::MarkType::kBottsDots:
        canvas.dashed(mark.points, color, w, kDashM, kDashPeriodM);
        break;
      case odr::MarkType::kSolidSolid:
        double_line(false, false);
        break;
      case odr::MarkType::kSolidBroken:
        double_line(false, true);
        break;
      case odr::MarkType::kBrokenSolid:
        double_line(true, false);
        break;
      case odr::MarkType::kBrokenBroken:
        double_line(true, true);
        break;
      default:
        canvas.polyline(mark.points, color, w);
        break;
    }
  }
}

void draw_lights(MapCanvas& canvas, const RoadNetwork& network) {
  const double unit = std::clamp(canvas.pixels_per_m(), 2.5, 6.0);  // icons stay readable
  for (const TrafficLight& light : network.traffic_lights()) {
    for (const StopLine& stop : light.stop_lines) {
      canvas.polyline({stop.left, stop.right}, kWhite, 0.4);
    }
    const cv::Point2d c = canvas.to_pixel(light.position);
    const cv::Point2d half(1.2 * unit, 2.6 * unit);
    cv::rectangle(canvas.image(), c - half, c + half, kBlack, cv::FILLED, cv::LINE_AA);
    const cv::Scalar lamps[] = {{40, 40, 230}, {40, 200, 240}, {60, 200, 60}};
    for (int k = 0; k < 3; ++k) {
      canvas.circle_px({c.x, c.y + (k - 1) * 1.7 * unit}, 0.75 * unit, lamps[k], cv::FILLED);
    }
  }
}

void draw_signs(MapCanvas& canvas, const RoadNetwork& network) {
  const double unit = std::clamp(canvas.pixels_per_m(), 2.5, 6.0);
  for (const SpeedSign& sign : network.speed_signs()) {
    const cv::Point2d c = canvas.to_pixel(sign.position);
    canvas.circle_px(c, 3.2 * unit, kWhite, cv::FILLED);
    canvas.circle_px(c, 3.2 * unit, kSignRing, std::max(1, static_cast<int>(0.6 * unit)));
    canvas.text_px(std::to_string(static_cast<int>(std::lround(sign.kmh))), c, 0.09 * unit, kBlack,
                   1);
  }
}

void draw_route(MapCanvas& canvas, const Route& route) {
  std::vector<Point2> line;
  for (const RoutePoint& p : route.polyline(1.0)) line.push_back(p.position);
  // Drawn at 70 % opacity so that the marks under it still show.
  const cv::Mat under = canvas.image().clone();
  canvas.polyline(line, kRoute, 1.6);
  cv::addWeighted(canvas.image(), 0.7, under, 0.3, 0, canvas.image());
  const double unit = std::clamp(canvas.pixels_per_m(), 2.5, 6.0);
  canvas.circle_px(canvas.to_pixel(line.front()), 2.5 * unit, {60, 190, 60}, cv::FILLED);
  canvas.circle_px(canvas.to_pixel(line.back()), 1.5 * unit, {40, 40, 220}, cv::FILLED);
  const auto& maneuvers = route.maneuvers();
  for (std::size_t i = 0; i < maneuvers.size(); ++i) {
    const Maneuver& m = maneuvers[i];
    const char letter = m.command == Hlc::kLeft ? 'L' : m.command == Hlc::kRight ? 'R' : 'S';
    const std::string label = std::to_string(i + 1) + letter;
    // Beside the entry, to the right of the route, so that labels of passes through the same
    // junction in other directions do not cover each other.
    const RoutePoint at = route.point_at(m.entry_m);
    const Point2 spot{at.position.x + 4.0 * std::sin(at.heading),
                      at.position.y - 4.0 * std::cos(at.heading)};
    const cv::Point2d p = canvas.to_pixel(spot);
    const cv::Point2d half(3.6 * unit, 1.8 * unit);
    cv::rectangle(canvas.image(), p - half, p + half, kRoute, cv::FILLED, cv::LINE_AA);
    canvas.text_px(label, p, 0.1 * unit, kWhite, 1);
  }
}

void draw_scale(MapCanvas& canvas, const std::string& title) {
  const cv::Mat& image = canvas.image();
  const double ppm = canvas.pixels_per_m();
  // The longest round length that fits in a fifth of the picture.
  double metres = 10;
  for (double candidate : {20.0, 50.0, 100.0, 200.0, 500.0, 1000.0}) {
    if (candidate * ppm <= image.cols / 5.0) metres = candidate;
  }
  const double x0 = 12, y0 = image.rows - 10;
  const double x1 = x0 + metres * ppm;
  cv::rectangle(canvas.image(), cv::Point2d(x0 - 6, y0 - 10), cv::Point2d(x1 + 60, y0 + 6),
                {255, 255, 255}, cv::FILLED);
  canvas.line_px({x0, y0}, {x1, y0}, kBlack, 2);
  for (double x : {x0, (x0 + x1) / 2, x1}) canvas.line_px({x, y0 - 6}, {x, y0}, kBlack, 2);
  canvas.text_px(std::to_string(static_cast<int>(metres)) + " m", {x1 + 8, y0 + 2}, 0.45, kBlack, 1,
                 false);
  canvas.text_px(title, {12, 20}, 0.5, kBlack, 1, false);
}

}  // namespace

cv::Mat draw_map(const RoadNetwork& network, const Route* route, const DrawOptions& options) {
  MapCanvas canvas(network.stats().bounds, options.pixels_per_m, options.margin_px, kGround);
  draw_ground(canvas, network);
  draw_marks(canvas, network);
  if (options.show_lights) draw_lights(canvas, network);
  if (options.show_signs) draw_signs(canvas, network);
  if (route) draw_route(canvas, *route);
  draw_scale(canvas, network.source_name());
  return canvas.image();
}

void write_map_png(const RoadNetwork& network, const Route* route, const DrawOptions& options,
                   const std::string& path) {
  const cv::Mat image = draw_map(network, route, options);
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", image, png)) {
    fail(ErrorCode::kInternal, "map drawing: PNG encoding failed for '" + path + "'");
  }
  write_file_atomic(path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

}  // namespace e2e::map
