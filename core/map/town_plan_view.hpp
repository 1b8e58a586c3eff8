#pragma once
// Reference lines of generated roads, made only of lines and arcs whose end points are computed in
// closed form, so that roads meet exactly where they should.
#include <vector>

#include <Eigen/Core>

#include "core/map/odr_model.hpp"

namespace e2e::map {

double heading_of(const Eigen::Vector2d& direction);

odr::Geometry line_geometry(double s, const Eigen::Vector2d& from, double heading, double length);
// An arc of the given signed curvature (+ turns left) and length.
odr::Geometry arc_geometry(double s, const Eigen::Vector2d& from, double heading, double curvature,
                           double length);

// From `from` to `to` along the polyline `bends` (the points where the street changes direction),
// rounding each bend with an arc of radius `bend_radius` tangent to both pieces. The caller makes
// sure each piece is long enough for its arcs.
std::vector<odr::Geometry> rounded_polyline(const Eigen::Vector2d& from,
                                            const std::vector<Eigen::Vector2d>& bends,
                                            const Eigen::Vector2d& to, double bend_radius);

double plan_view_length(const std::vector<odr::Geometry>& plan_view);

}  // namespace e2e::map
