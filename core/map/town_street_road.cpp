#include "core/map/town_street_road.hpp"

#include <cmath>

#include "core/map/town_build_parts.hpp"
#include "core/map/town_lanes.hpp"
#include "core/map/town_plan_view.hpp"

namespace e2e::map {
namespace {

odr::Link junction_link(const std::string& junction) {
  odr::Link link;
  link.present = true;
  link.type = odr::ElementType::kJunction;
  link.id = junction;
  link.contact = odr::ContactPoint::kNone;
  return link;
}

bool bends_at(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d u = b - a, v = c - b;
  return std::abs(u.x() * v.y() - u.y() * v.x()) >= 1e-9 * u.norm() * v.norm();
}

}  // namespace

odr::Road make_street_road(const std::string& id, const std::vector<Eigen::Vector2d>& points,
                           const std::string& start_junction, const std::string& end_junction,
                           const TownSpec& spec) {
  const double half = junction_half_size(spec);
  const Eigen::Vector2d from = points[0] + half * (points[1] - points[0]).normalized();
  const std::size_t n = points.size();
  const Eigen::Vector2d to = points[n - 1] - half * (points[n - 1] - points[n - 2]).normalized();
  std::vector<Eigen::Vector2d> bends;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (bends_at(points[i - 1], points[i], points[i + 1])) bends.push_back(points[i]);
  }
  odr::Road road;
  road.id = id;
  road.name = "Street " + id;
  road.junction = "-1";
  road.plan_view = rounded_polyline(from, bends, to, spec.corner_radius_m);
  road.length = plan_view_length(road.plan_view);
  road.predecessor = junction_link(start_junction);
  road.successor = junction_link(end_junction);
  road.lane_offsets.push_back(odr::LaneOffset{});
  road.sections.push_back(street_section(CrossSection(spec), road.length, spec.approach_marking_m));
  return road;
}

}  // namespace e2e::map
