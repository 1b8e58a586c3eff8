#include "core/map/town_plan_view.hpp"

#include <cmath>

namespace e2e::map {

double heading_of(const Eigen::Vector2d& direction) {
  return std::atan2(direction.y(), direction.x());
}

odr::Geometry line_geometry(double s, const Eigen::Vector2d& from, double heading, double length) {
  odr::Geometry g;
  g.s = s;
  g.x = from.x();
  g.y = from.y();
  g.hdg = heading;
  g.length = length;
  g.kind = odr::GeometryKind::kLine;
  return g;
}

odr::Geometry arc_geometry(double s, const Eigen::Vector2d& from, double heading, double curvature,
                           double length) {
  odr::Geometry g = line_geometry(s, from, heading, length);
  g.kind = odr::GeometryKind::kArc;
  g.curvature = curvature;
  return g;
}

std::vector<odr::Geometry> rounded_polyline(const Eigen::Vector2d& from,
                                            const std::vector<Eigen::Vector2d>& bends,
                                            const Eigen::Vector2d& to, double bend_radius) {
  std::vector<odr::Geometry> plan_view;
  double s = 0;
  Eigen::Vector2d at = from;
  const auto add_line_to = [&](const Eigen::Vector2d& target) {
    const double length = (target - at).norm();
    if (length <= 0) return;
    plan_view.push_back(line_geometry(s, at, heading_of(target - at), length));
    s += length;
    at = target;
  };
  Eigen::Vector2d previous = from;
  for (std::size_t i = 0; i < bends.size(); ++i) {
    const Eigen::Vector2d& corner = bends[i];
    const Eigen::Vector2d& next = i + 1 < bends.size() ? bends[i + 1] : to;
    const Eigen::Vector2d in = (corner - previous).normalized();
    const Eigen::Vector2d out = (next - corner).normalized();
    const double turn = std::atan2(in.x() * out.y() - in.y() * out.x(), in.dot(out));
    const double tangent = bend_radius * std::tan(0.5 * std::abs(turn));
    add_line_to(corner - tangent * in);
    const double length = bend_radius * std::abs(turn);
    plan_view.push_back(
        arc_geometry(s, at, heading_of(in), std::copysign(1.0 / bend_radius, turn), length));
    s += length;
    at = corner + tangent * out;
    previous = corner;
  }
  add_line_to(to);
  return plan_view;
}

double plan_view_length(const std::vector<odr::Geometry>& plan_view) {
  return plan_view.empty() ? 0.0 : plan_view.back().s + plan_view.back().length;
}

}  // namespace e2e::map
