// The derived network of the hand-made mini town (tests/data/map/mini_town.xodr), where every
// answer can be worked out by hand: lane directions, links through the junction and across a
// contactPoint="end" road link, neighbours, speed limits, the traffic light, marks and kerbs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "map_test_support.hpp"

namespace e2e::map {
namespace {

class MiniTown : public ::testing::Test {
 protected:
  MiniTown() : net_(test::mini_town()) {}

  LaneId lane(const char* road, int odr_id, double s) const {
    return net_.find_lane(net_.road_index(road), odr_id, s);
  }
  bool has_successor(LaneId from, LaneId to) const {
    const auto& succ = net_.lane(from).successors;
    return std::find(succ.begin(), succ.end(), to) != succ.end();
  }

  RoadNetwork net_;
};

TEST_F(MiniTown, LanesRunInTheirDrivingDirection) {
  const Lane& a_right = net_.lane(lane("a", -1, 10));
  EXPECT_TRUE(a_right.forward);
  EXPECT_NEAR(a_right.samples.front().center.x, 0, 1e-9);
  EXPECT_NEAR(a_right.samples.back().center.x, 50, 1e-9);
  EXPECT_NEAR(a_right.samples.front().center.y, -1.75, 1e-9);
  EXPECT_NEAR(a_right.length, 50, 1e-9);
  EXPECT_NEAR(a_right.samples.front().heading, 0, 1e-12);
  const Lane& a_left = net_.lane(lane("a", 1, 10));
  EXPECT_FALSE(a_left.forward);
  EXPECT_NEAR(a_left.samples.front().center.x, 50, 1e-9);
  EXPECT_NEAR(std::abs(a_left.samples.front().heading), std::numbers::pi, 1e-12);
  // Left of the driving direction: toward the centre line for both.
  EXPECT_NEAR(a_right.samples.front().left.y, 0, 1e-9);
  EXPECT_NEAR(a_left.samples.front().left.y, 0, 1e-9);
  EXPECT_LE(a_right.samples[1].dist - a_right.samples[0].dist, 0.5 + 1e-9);
}

TEST_F(MiniTown, SuccessorsFollowTrafficThroughJunctionAndReversedRoad) {
  const LaneId a_r = lane("a", -1, 0), c_r = lane("c", -1, 0), b0_r = lane("b", -1, 0);
  const LaneId b1_r = lane("b", -1, 40), e_l = lane("e", 1, 0);
  EXPECT_TRUE(has_successor(a_r, c_r));
  EXPECT_TRUE(has_successor(c_r, b0_r));
  EXPECT_TRUE(has_successor(b0_r, b1_r));
  // b ends where e ends: e's left lane (against e's s) carries b's right lane on.
  EXPECT_TRUE(has_successor(b1_r, e_l));
  EXPECT_TRUE(net_.lane(e_l).successors.empty());
  const LaneId e_r = lane("e", -1, 0), b1_l = lane("b", 1, 40), b0_l = lane("b", 1, 0);
  const LaneId c_l = lane("c", 1, 0), a_l = lane("a", 1, 0);
  EXPECT_TRUE(has_successor(e_r, b1_l));
  EXPECT_TRUE(has_successor(b1_l, b0_l));
  EXPECT_TRUE(has_successor(b0_l, c_l));
  EXPECT_TRUE(has_successor(c_l, a_l));
  EXPECT_EQ(net_.lane(c_l).predecessors, std::vector<LaneId>{b0_l});
  // No edge against traffic.
  EXPECT_FALSE(has_successor(c_r, a_r));
  EXPECT_FALSE(has_successor(b1_r, e_r));
}

TEST_F(MiniTown, NeighboursAcrossTheCentreAndOutward) {
  const Lane& a_r = net_.lane(lane("a", -1, 0));
  EXPECT_EQ(a_r.left, lane("a", 1, 0));
  EXPECT_FALSE(a_r.left_same_direction);
  EXPECT_EQ(a_r.right, lane("a", -2, 0));
  EXPECT_EQ(net_.lane(a_r.right).type, odr::LaneType::kSidewalk);
  const Lane& a_l = net_.lane(lane("a", 1, 0));
  EXPECT_EQ(a_l.left, lane("a", -1, 0));
  EXPECT_EQ(a_l.right, lane("a", 2, 0));
}

TEST_F(MiniTown, JunctionMembersAndEntries) {
  ASSERT_EQ(net_.junctions().size(), 1u);
  const JunctionInfo& j = net_.junctions()[0];
  EXPECT_EQ(j.id, "j");
  EXPECT_EQ(j.lanes.size(), 2u);
  EXPECT_EQ(j.incoming, (std::vector<LaneId>{lane("a", -1, 0), lane("b", 1, 0)}));
  EXPECT_EQ(net_.junction_at(55, 1), 0);
  EXPECT_EQ(net_.junction_at(20, 1), -1);
  EXPECT_TRUE(net_.lane(lane("c", -1, 0)).junction == 0);
}

TEST_F(MiniTown, SpeedLimitsFollowSignsRoadTypesAndDefault) {
  const LaneId a_r = lane("a", -1, 0);
  EXPECT_DOUBLE_EQ(net_.speed_limit_kmh(a_r, 5), kDefaultSpeedLimitKmh);  // before the sign
  EXPECT_DOUBLE_EQ(net_.speed_limit_kmh(a_r, 10.5), 50);                  // after it
  // Carried on through the junction and across the reversed road link.
  EXPECT_DOUBLE_EQ(net_.speed_limit_kmh(lane("c", -1, 0), 1), 50);
  EXPECT_DOUBLE_EQ(net_.speed_limit_kmh(lane("e", 1, 0), 49), 50);
  // No sign upstream of e's right lane: its road type says 25 mph.
  EXPECT_NEAR(net_.speed_limit_kmh(lane("e", -1, 0), 10), 25 * 1.609344, 1e-9);
  // The Speed_20 object stands on b's left side at s = 30, so it rules b's left lane (driving
  // toward s = 0) from s = 30 on, i.e. 20 m after that lane's entry at s = 50.
  const LaneId b1_l = lane("b", 1, 40);
  EXPECT_DOUBLE_EQ(net_.speed_limit_kmh(b1_l, 19), kDefaultSpeedLimitKmh);
  EXPECT_DOUBLE_EQ(net_.speed_limit_kmh(b1_l, 21), 20);
  EXPECT_DOUBLE_EQ(net_.speed_limit_kmh(lane("a", 1, 0), 30), 20);
  ASSERT_EQ(net_.speed_signs().size(), 2u);
  EXPECT_EQ(net_.stats().speed_signs, 2);
  Location loc = net_.locate(30, -1.75, 0.0);
  EXPECT_DOUBLE_EQ(loc.speed_limit_kmh, 50);
}

TEST_F(MiniTown, TrafficLightGovernsTheJunctionEntry) {
  ASSERT_EQ(net_.traffic_lights().size(), 1u);
  const TrafficLight& light = net_.traffic_lights()[0];
  EXPECT_EQ(light.id, "L1");
  EXPECT_EQ(light.controller, "ctl");
  EXPECT_EQ(light.junction, 0);
  ASSERT_EQ(light.incoming, std::vector<LaneId>{lane("a", -1, 0)});
  ASSERT_EQ(light.stop_lines.size(), 1u);
  const StopLine& stop = light.stop_lines[0];
  EXPECT_NEAR(stop.center.x, 50, 1e-9);
  EXPECT_NEAR(stop.center.y, -1.75, 1e-9);
  EXPECT_NEAR(stop.left.y, 0, 1e-9);
  EXPECT_NEAR(stop.right.y, -3.5, 1e-9);
  EXPECT_NEAR(light.position.x, 48, 1e-9);
  EXPECT_NEAR(light.position.y, -6, 1e-9);
  EXPECT_EQ(net_.junctions()[0].phases, std::vector<std::vector<int>>{{0}});
}

TEST_F(MiniTown, MarksAndKerbs) {
  int centre = 0, solid = 0, curb = 0;
  for (const MarkLine& m : net_.marks()) {
    ASSERT_GE(m.points.size(), 2u);
    if (m.odr_lane == 0) {
      ++centre;
      EXPECT_EQ(m.type, odr::MarkType::kBroken);
      EXPECT_EQ(m.color, odr::MarkColor::kYellow);
      EXPECT_NEAR(m.points.front().y, 0, 1e-12);
    }
    if (m.type == odr::MarkType::kSolid) {
      ++solid;
      EXPECT_NEAR(m.points.back().y, 3.5, 1e-12);  // the outer border of lane 1
    }
    if (m.type == odr::MarkType::kCurb) ++curb;
  }
  EXPECT_EQ(centre, 1);
  EXPECT_EQ(solid, 1);
  EXPECT_EQ(curb, 1);
  // Both sidewalks of road a meet a driving lane: one kerb each, at |t| = 3.5.
  ASSERT_EQ(net_.curbs().size(), 2u);
  for (const CurbLine& c : net_.curbs()) EXPECT_NEAR(std::abs(c.points.front().y), 3.5, 1e-9);
}

TEST_F(MiniTown, StatsAndConnectivity) {
  const NetworkStats& st = net_.stats();
  EXPECT_EQ(st.roads, 4);
  EXPECT_EQ(st.junctions, 1);
  EXPECT_EQ(st.driving_lanes, 10);
  EXPECT_NEAR(st.lane_length_m, 2 * (50 + 10 + 50 + 50), 1e-6);
  EXPECT_EQ(st.traffic_lights, 1);
  EXPECT_NEAR(st.bounds.min_x, 0, 1e-9);
  EXPECT_NEAR(st.bounds.max_x, 160, 1e-9);
  EXPECT_NEAR(st.bounds.min_y, -5.5, 1e-9);
  EXPECT_NEAR(st.bounds.max_y, 5.5, 1e-9);
  // Two one-way chains that dead-end: every drivable lane is its own component.
  EXPECT_EQ(net_.connectivity().components, 10);
  EXPECT_EQ(net_.connectivity().outside_main.size(), 9u);
}

TEST_F(MiniTown, DistanceAndRoadSMapBothWays) {
  const LaneId b1_l = lane("b", 1, 40);  // runs from s = 50 down to s = 25
  EXPECT_NEAR(net_.road_s(b1_l, 0), 50, 1e-9);
  EXPECT_NEAR(net_.road_s(b1_l, 10), 40, 1e-9);
  EXPECT_NEAR(net_.dist_at_s(b1_l, 30), 20, 1e-9);
  LanePoint p = net_.lane_point(b1_l, 10);
  EXPECT_NEAR(p.center.x, 60 + 40, 1e-9);
  EXPECT_NEAR(p.center.y, 1.75, 1e-9);
  LanePoint q = net_.lane_point_at_s(b1_l, 40);
  EXPECT_NEAR(q.center.x, p.center.x, 1e-9);
  EXPECT_NEAR(q.dist, 10, 1e-9);
  EXPECT_EQ(net_.lane_outline(b1_l).size(), 2 * net_.lane(b1_l).samples.size());
}

TEST_F(MiniTown, LocateOnAndOffLanes) {
  Location loc = net_.locate(20, -1.0, 0.1);
  EXPECT_EQ(loc.lane, lane("a", -1, 0));
  EXPECT_EQ(loc.road_id, "a");
  EXPECT_EQ(loc.odr_lane, -1);
  EXPECT_NEAR(loc.s, 20, 1e-9);
  EXPECT_NEAR(loc.offset, 0.75, 1e-9);  // left of the lane centre at y = -1.75
  EXPECT_NEAR(loc.heading_error, 0.1, 1e-12);
  EXPECT_TRUE(loc.on_lane);
  EXPECT_FALSE(loc.in_junction);
  // Driving west on the left lane: offset + is to the left of travel, i.e. toward -y.
  loc = net_.locate(20, 1.0, std::numbers::pi);
  EXPECT_EQ(loc.odr_lane, 1);
  EXPECT_NEAR(loc.offset, 0.75, 1e-9);
  EXPECT_NEAR(loc.dist, 30, 1e-9);
  // On the sidewalk: only the all-lanes index finds it; the drivable one names the nearest lane.
  loc = net_.locate(20, -4.5, LaneSet::kAll);
  EXPECT_EQ(loc.odr_lane, -2);
  EXPECT_TRUE(loc.on_lane);
  loc = net_.locate(20, -4.5);
  EXPECT_EQ(loc.odr_lane, -1);
  EXPECT_FALSE(loc.on_lane);
  EXPECT_NEAR(loc.offset, -2.75, 1e-9);
  loc = net_.locate(55, -1, 0.0);
  EXPECT_TRUE(loc.in_junction);
  EXPECT_EQ(loc.junction, 0);
  // Far from everything.
  EXPECT_EQ(net_.locate(20, 40).lane, kNoLane);
  EXPECT_EQ(net_.locate(1e9, 1e9).lane, kNoLane);
  EXPECT_EQ(net_.locate(std::nan(""), 0).lane, kNoLane);
}

}  // namespace
}  // namespace e2e::map
