#include "core/map/town_junction_builder.hpp"

#include <algorithm>
#include <cmath>

#include "core/map/town_lanes.hpp"
#include "core/map/town_plan_view.hpp"

namespace e2e::map {
namespace {

constexpr double kStraightTolerance = 1e-9;  // radians

Eigen::Vector2d right_of(const Eigen::Vector2d& direction) {
  return {direction.y(), -direction.x()};
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// The reference line from `from` (heading `in`) to `to` (heading `out`): a line when the two are
// aligned, otherwise the arc tangent to both headings, which ends exactly at `to` because both
// points lie at the same distance from the intersection of the two lines.
std::vector<odr::Geometry> turn_plan_view(const Eigen::Vector2d& from, const Eigen::Vector2d& in,
                                          const Eigen::Vector2d& to, const Eigen::Vector2d& out) {
  const double turn = std::atan2(cross(in, out), in.dot(out));
  if (std::abs(turn) < kStraightTolerance) {
    return {line_geometry(0, from, heading_of(in), (to - from).norm())};
  }
  // from + a*in = to - b*out; the tangent length is a (= b for a symmetric junction).
  const double tangent = cross(to - from, out) / cross(in, out);
  const double radius = tangent / std::tan(0.5 * std::abs(turn));
  return {arc_geometry(0, from, heading_of(in), std::copysign(1.0 / radius, turn),
                       radius * std::abs(turn))};
}

odr::Link road_link(const odr::Road& road, odr::ContactPoint contact) {
  odr::Link link;
  link.present = true;
  link.type = odr::ElementType::kRoad;
  link.id = road.id;
  link.contact = contact;
  return link;
}

odr::Road junction_road(const std::string& id, const std::string& junction, const std::string& kind,
                        const odr::Road& from, const JunctionArm& a, const odr::Road& to,
                        const JunctionArm& b, std::vector<odr::Geometry> plan_view,
                        odr::LaneSection section) {
  odr::Road road;
  road.id = id;
  road.name = kind + " " + from.id + "-" + to.id;
  road.junction = junction;
  road.plan_view = std::move(plan_view);
  road.length = plan_view_length(road.plan_view);
  road.predecessor = road_link(from, a.contact);
  road.successor = road_link(to, b.contact);
  road.lane_offsets.push_back(odr::LaneOffset{});
  road.sections.push_back(std::move(section));
  return road;
}

void link_lane(odr::Lane& lane, int predecessor, int successor) {
  lane.has_predecessor = lane.has_successor = true;
  lane.predecessor = predecessor;
  lane.successor = successor;
}

odr::Signal traffic_light(const std::string& id, const odr::Road& road, const JunctionArm& arm,
                          const CrossSection& cross_section) {
  constexpr double kFromStopLine = 1.0;
  odr::Signal light;
  light.id = id;
  light.name = "Signal_3Light_Post01";
  light.type = "1000001";
  light.subtype = "-1";
  light.country = "OpenDRIVE";
  light.dynamic = true;
  light.value = -1;
  light.s = arm.contact == odr::ContactPoint::kEnd ? road.length - kFromStopLine : kFromStopLine;
  light.t = arm.entry_side() * cross_section.sidewalk_middle();
  light.z_offset = 2.0;
  light.height = 1.16;
  light.width = 0.52;
  light.orientation = arm.contact == odr::ContactPoint::kEnd ? '+' : '-';
  light.validity.push_back({arm.entry_side() * kDrivingLane, arm.entry_side() * kDrivingLane});
  return light;
}

}  // namespace

void build_junction(const std::string& id, const Eigen::Vector2d& centre,
                    std::vector<JunctionArm> arms, const TownSpec& spec, IdSource& ids,
                    odr::Document& document) {
  std::sort(arms.begin(), arms.end(), [](const JunctionArm& a, const JunctionArm& b) {
    return heading_of(a.outward) < heading_of(b.outward);
  });
  const CrossSection cross_section(spec);
  const double half = junction_half_size(spec);
  odr::Junction junction;
  junction.id = id;
  junction.name = "junction" + id;
  const auto connect = [&](const JunctionArm& a, const odr::Road& road,
                           std::vector<odr::LaneLink> lane_links) {
    odr::Connection c;
    c.id = std::to_string(junction.connections.size());
    c.incoming_road = document.roads[a.road].id;
    c.connecting_road = road.id;
    c.contact = odr::ContactPoint::kStart;
    c.lane_links = std::move(lane_links);
    junction.connections.push_back(std::move(c));
  };
  std::vector<odr::Road> added;
  for (std::size_t i = 0; i < arms.size(); ++i) {
    const JunctionArm& a = arms[i];
    const odr::Road& from = document.roads[a.road];
    for (std::size_t j = 0; j < arms.size(); ++j) {
      if (j == i) continue;
      const JunctionArm& b = arms[j];
      const odr::Road& to = document.roads[b.road];
      odr::Road road = junction_road(ids.take(), id, "Lane", from, a, to, b,
                                     turn_plan_view(centre + half * a.outward, -a.outward,
                                                    centre + half * b.outward, b.outward),
                                     connecting_section(cross_section));
      link_lane(road.sections[0].right[0], a.entry_side() * kDrivingLane,
                b.exit_side() * kDrivingLane);
      connect(a, road, {{a.entry_side() * kDrivingLane, -1}});
      added.push_back(std::move(road));
    }
    // The curb runs along the outer edge of the lanes that enter from `a` and leave along `b`.
    const JunctionArm& b = arms[(i + 1) % arms.size()];
    const odr::Road& to = document.roads[b.road];
    const double edge = cross_section.lane;
    odr::Road corner = junction_road(
        ids.take(), id, "Corner", from, a, to, b,
        turn_plan_view(centre + half * a.outward + edge * right_of(-a.outward), -a.outward,
                       centre + half * b.outward + edge * right_of(b.outward), b.outward),
        corner_section(cross_section));
    link_lane(corner.sections[0].right[0], a.entry_side() * kShoulderLane,
              b.exit_side() * kShoulderLane);
    link_lane(corner.sections[0].right[1], a.entry_side() * kSidewalkLane,
              b.exit_side() * kSidewalkLane);
    connect(a, corner,
            {{a.entry_side() * kShoulderLane, -1}, {a.entry_side() * kSidewalkLane, -2}});
    added.push_back(std::move(corner));
  }
  for (std::size_t i = 0; i < arms.size(); ++i) {
    odr::Road& road = document.roads[arms[i].road];
    road.signals.push_back(traffic_light(ids.take(), road, arms[i], cross_section));
    odr::Controller controller;
    controller.id = ids.take();
    controller.name = "ctrl" + controller.id;
    controller.sequence = static_cast<std::uint32_t>(i);
    controller.controls.push_back({road.signals.back().id, ""});
    junction.controllers.push_back({controller.id, "0", static_cast<std::uint32_t>(i)});
    document.controllers.push_back(std::move(controller));
  }
  for (auto& road : added) document.roads.push_back(std::move(road));
  document.junctions.push_back(std::move(junction));
}

}  // namespace e2e::map
