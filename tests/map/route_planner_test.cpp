// Shortest routes between poses: connected, lengths that add up, shortest, and clear errors.
#include <gtest/gtest.h>

#include <cmath>

#include "core/base/error.hpp"
#include "core/map/route_planner.hpp"
#include "tests/map/towns_test_support.hpp"

namespace e2e::map {
namespace {

using test::network_of;

// The middle of the lane outside junctions with the n-th lowest id, as a pose.
LanePoint middle_of_street_lane(const RoadNetwork& net, int n) {
  for (const Lane& lane : net.lanes()) {
    if (!lane.drivable || lane.junction >= 0) continue;
    if (n-- == 0) return net.lane_point(lane.id, 0.5 * lane.length);
  }
  ADD_FAILURE() << "not enough lanes";
  return {};
}

void expect_connected_and_summed(const Route& route) {
  const RoadNetwork& net = route.network();
  double sum = 0;
  for (std::size_t i = 0; i < route.segments().size(); ++i) {
    const RouteSegment& s = route.segments()[i];
    EXPECT_NEAR(route.segment_start(i), sum, 1e-9);
    sum += s.end - s.begin;
    if (i == 0) continue;
    const RouteSegment& p = route.segments()[i - 1];
    const auto& next = net.lane(p.lane).successors;
    EXPECT_NE(std::find(next.begin(), next.end(), s.lane), next.end());
    EXPECT_LT(test::distance(route.point_at(route.segment_start(i)).position,
                             net.lane_point(s.lane, s.begin).center),
              1e-3);
  }
  EXPECT_NEAR(route.length(), sum, 1e-9);
}

TEST(RoutePlanner, RoutesArePathsWhoseLengthsAddUp) {
  for (const std::string& name : test::builtin_names()) {
    const RoadNetwork& net = network_of(name);
    const LanePoint a = middle_of_street_lane(net, 0), b = middle_of_street_lane(net, 17);
    const Route route = plan_route(net, a.center.x, a.center.y, a.heading, b.center.x, b.center.y);
    expect_connected_and_summed(route);
    EXPECT_LT(test::distance(route.start().position, a.center), 0.05);
    EXPECT_LT(test::distance(route.point_at(route.length()).position, b.center), 0.05);
    // No shorter than the straight line, and shortest: no detour through a third point is
    // shorter.
    EXPECT_GE(route.length(), test::distance(a.center, b.center));
    const LanePoint c = middle_of_street_lane(net, 9);
    const double via =
        plan_route(net, a.center.x, a.center.y, a.heading, c.center.x, c.center.y).length() +
        plan_route(net, c.center.x, c.center.y, c.heading, b.center.x, b.center.y).length();
    EXPECT_LE(route.length(), via + 1e-6);
  }
}

TEST(RoutePlanner, AheadOnTheSameLaneIsOnePiece) {
  const RoadNetwork& net = network_of("town2");
  const LanePoint a = middle_of_street_lane(net, 3);
  const Lane& lane = net.lane(net.locate(a.center.x, a.center.y, a.heading).lane);
  const Route route = plan_route(net, lane.id, 1.0, lane.id, lane.length - 1.0);
  ASSERT_EQ(route.segments().size(), 1u);
  EXPECT_NEAR(route.length(), lane.length - 2.0, 1e-9);
  EXPECT_TRUE(route.maneuvers().empty());
}

TEST(RoutePlanner, BehindOnTheSameLaneGoesRound) {
  const RoadNetwork& net = network_of("town2");
  const LanePoint a = middle_of_street_lane(net, 3);
  const LaneId lane = net.locate(a.center.x, a.center.y, a.heading).lane;
  const Route route = plan_route(net, lane, 20.0, lane, 10.0);
  expect_connected_and_summed(route);
  EXPECT_GT(route.segments().size(), 2u);
  EXPECT_GE(route.maneuvers().size(), 2u);
  EXPECT_GT(route.length(), 100.0);
}

TEST(RoutePlanner, CarlaTownsToo) {
  for (const std::string name : {"Town01", "Town02"}) {
    E2E_REQUIRE_TOWN(name);
    const RoadNetwork& net = network_of(name);
    const LanePoint a = middle_of_street_lane(net, 2), b = middle_of_street_lane(net, 30);
    expect_connected_and_summed(
        plan_route(net, a.center.x, a.center.y, a.heading, b.center.x, b.center.y));
  }
}

TEST(RoutePlanner, PointsOffTheRoadsAreInvalidArguments) {
  const RoadNetwork& net = network_of("town1");
  const LanePoint a = middle_of_street_lane(net, 0);
  for (const auto& [x0, y0, x1, y1, what] :
       {std::tuple{-500.0, -500.0, a.center.x, a.center.y, "start"},
        std::tuple{a.center.x, a.center.y, 5000.0, 0.0, "goal"}}) {
    try {
      plan_route(net, x0, y0, 0.0, x1, y1);
      FAIL() << "expected an error";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kInvalidArg);
      EXPECT_NE(std::string(e.what()).find(std::string("route ") + what), std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("driving lane"), std::string::npos) << e.what();
    }
  }
}

TEST(RoutePlanner, BadLanesAndBrokenPathsAreInvalidArguments) {
  const RoadNetwork& net = network_of("town2");
  EXPECT_THROW(plan_route(net, -1, 0, 0, 0), Error);
  EXPECT_THROW(plan_route(net, 0, 0, static_cast<LaneId>(net.lanes().size()), 0), Error);
  LaneId sidewalk = kNoLane;
  for (const Lane& lane : net.lanes()) {
    if (lane.type == odr::LaneType::kSidewalk) sidewalk = lane.id;
  }
  try {
    plan_route(net, sidewalk, 0, 0, 0);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArg);
    EXPECT_NE(std::string(e.what()).find("not drivable"), std::string::npos) << e.what();
  }
  // Two lanes that do not follow each other are no route.
  const LanePoint a = middle_of_street_lane(net, 0), b = middle_of_street_lane(net, 5);
  const LaneId la = net.locate(a.center.x, a.center.y, a.heading).lane;
  const LaneId lb = net.locate(b.center.x, b.center.y, b.heading).lane;
  try {
    Route(net, {{la, 0, net.lane(la).length}, {lb, 0, 1}});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArg);
    EXPECT_NE(std::string(e.what()).find("does not follow"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace e2e::map
