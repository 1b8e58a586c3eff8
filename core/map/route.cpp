#include "core/map/route.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/base/error.hpp"

namespace e2e::map {
namespace {

constexpr double kLinkTolerance = 1e-6;  // m: a segment must leave its lane at the lane's exit

std::string describe(std::size_t i, const RouteSegment& s) {
  return "route segment " + std::to_string(i) + " (lane " + std::to_string(s.lane) + ", " +
         std::to_string(s.begin) + " to " + std::to_string(s.end) + " m)";
}

}  // namespace

Route::Route(RoadNetwork network, std::vector<RouteSegment> segments)
    : network_(std::move(network)), segments_(std::move(segments)) {
  require(!segments_.empty(), "a route needs at least one segment");
  const auto& lanes = network_.lanes();
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const RouteSegment& s = segments_[i];
    require(s.lane >= 0 && static_cast<std::size_t>(s.lane) < lanes.size(),
            describe(i, s) + ": no such lane");
    const Lane& lane = lanes[static_cast<std::size_t>(s.lane)];
    require(lane.drivable, describe(i, s) + ": the lane is not drivable");
    require(s.begin >= 0 && s.begin <= s.end && s.end <= lane.length + kLinkTolerance,
            describe(i, s) + ": the range must lie within the lane's length " +
                std::to_string(lane.length));
    if (i == 0) continue;
    const RouteSegment& p = segments_[i - 1];
    const Lane& previous = lanes[static_cast<std::size_t>(p.lane)];
    require(std::find(previous.successors.begin(), previous.successors.end(), s.lane) !=
                previous.successors.end(),
            describe(i, s) + ": its lane does not follow lane " + std::to_string(p.lane));
    require(p.end >= previous.length - kLinkTolerance && s.begin <= kLinkTolerance,
            describe(i, s) +
                ": the route must leave a lane at its exit and enter the next at its "
                "entry");
  }
  for (const RouteSegment& s : segments_) {
    starts_.push_back(length_);
    length_ += s.end - s.begin;
  }
  require(length_ > 0, "a route must have a positive length");

  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const RouteSegment& s = segments_[i];
    const Lane& lane = lanes[static_cast<std::size_t>(s.lane)];
    const auto add = [&](double dist) {
      const LanePoint p = network_.lane_point(s.lane, dist);
      const double at = starts_[i] + (dist - s.begin);
      if (!track_.empty() && at <= track_.back().distance) return;
      track_.push_back({p.center, p.heading, at});
    };
    if (i == 0) add(s.begin);
    for (const LanePoint& sample : lane.samples) {
      if (sample.dist > s.begin && sample.dist < s.end) add(sample.dist);
    }
    add(s.end);
  }

  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const int junction = lanes[static_cast<std::size_t>(segments_[i].lane)].junction;
    if (junction < 0) continue;
    std::size_t j = i;
    while (j + 1 < segments_.size() &&
           lanes[static_cast<std::size_t>(segments_[j + 1].lane)].junction == junction) {
      ++j;
    }
    const Lane& last = lanes[static_cast<std::size_t>(segments_[j].lane)];
    const bool complete =
        segments_[i].begin <= kLinkTolerance && segments_[j].end >= last.length - kLinkTolerance;
    if (complete) {
      const LanePoint in = network_.lane_point(segments_[i].lane, 0);
      const LanePoint out = network_.lane_point(segments_[j].lane, last.length);
      Maneuver m;
      m.turn_rad = wrap_angle(out.heading - in.heading);
      m.command = classify_turn(m.turn_rad);
      m.junction = junction;
      m.entry_m = starts_[i];
      m.exit_m = starts_[j] + (segments_[j].end - segments_[j].begin);
      m.entry = in.center;
      m.first_segment = i;
      m.last_segment = j;
      m.exit_lane = j + 1 < segments_.size() ? segments_[j + 1].lane : kNoLane;
      maneuvers_.push_back(m);
    }
    i = j;
  }
}

std::vector<Hlc> Route::commands() const {
  std::vector<Hlc> out;
  for (const Maneuver& m : maneuvers_) out.push_back(m.command);
  return out;
}

bool Route::is_loop() const {
  return segments_.size() > 1 && segments_.front().lane == segments_.back().lane &&
         std::abs(segments_.front().begin - segments_.back().end) < kLinkTolerance;
}

RoutePoint Route::point_at(double distance) const {
  distance = std::clamp(distance, 0.0, length_);
  const auto it = std::upper_bound(starts_.begin(), starts_.end(), distance);
  const std::size_t i =
      static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - starts_.begin() - 1, 0));
  const RouteSegment& s = segments_[i];
  const double dist = std::min(s.begin + (distance - starts_[i]), s.end);
  const LanePoint p = network_.lane_point(s.lane, dist);
  return {p.center, p.heading, distance};
}

std::vector<RoutePoint> Route::polyline(double step) const {
  require(step > 0, "route polyline step must be positive");
  std::vector<RoutePoint> out;
  const auto count = static_cast<std::size_t>(std::floor(length_ / step));
  for (std::size_t k = 0; k <= count; ++k) {
    const double d = static_cast<double>(k) * step;
    if (d < length_) out.push_back(point_at(d));
  }
  out.push_back(point_at(length_));
  return out;
}

RouteProjection Route::project(double x, double y, double from, double to) const {
  from = std::clamp(from, 0.0, length_);
  to = std::clamp(to, from, length_);
  RouteProjection best;
  best.gap = std::numeric_limits<double>::infinity();
  const auto first = std::upper_bound(track_.begin(), track_.end(), from,
                                      [](double d, const RoutePoint& p) { return d < p.distance; });
  std::size_t k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(first - track_.begin() - 1, 0));
  for (; k + 1 < track_.size() && track_[k].distance <= to; ++k) {
    const RoutePoint& a = track_[k];
    const RoutePoint& b = track_[k + 1];
    const double dx = b.position.x - a.position.x, dy = b.position.y - a.position.y;
    const double span = b.distance - a.distance;
    const double len2 = dx * dx + dy * dy;
    double u = len2 > 0 ? ((x - a.position.x) * dx + (y - a.position.y) * dy) / len2 : 0.0;
    // Stay inside the window even on the pieces that straddle its ends.
    const double u_min = span > 0 ? std::max(0.0, (from - a.distance) / span) : 0.0;
    const double u_max = span > 0 ? std::min(1.0, (to - a.distance) / span) : 0.0;
    u = std::clamp(u, u_min, std::max(u_min, u_max));
    const double px = a.position.x + u * dx, py = a.position.y + u * dy;
    const double gap = std::hypot(x - px, y - py);
    if (gap < best.gap) {
      best.gap = gap;
      best.distance = a.distance + u * span;
      const double side = dx * (y - py) - dy * (x - px);
      best.lateral = side >= 0 ? gap : -gap;
    }
  }
  if (track_.size() == 1 || !std::isfinite(best.gap)) {
    const RoutePoint p = point_at(from);
    best.distance = from;
    best.gap = std::hypot(x - p.position.x, y - p.position.y);
    best.lateral = best.gap;
  }
  return best;
}

}  // namespace e2e::map
