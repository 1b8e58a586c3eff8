// Localisation round trip: 10,000 random poses on driving lanes (random lane, random s, random
// lateral offset inside the lane, yaw along the lane) must come back to the lane they were made
// on with under 1 cm lateral error. Junction lanes overlap where they share an entry: there a
// different lane that contains the point with the same heading is as right as the original (a
// vehicle there is on both), so it is accepted when locate's own answer reproduces the point.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "map_test_support.hpp"

namespace e2e::map {
namespace {

class Localisation : public ::testing::TestWithParam<const char*> {};

TEST_P(Localisation, RandomPointsComeBackToTheirLane) {
  E2E_REQUIRE_TOWN(GetParam());
  const RoadNetwork& net = test::town(GetParam());
  std::vector<LaneId> driving;
  for (const Lane& lane : net.lanes())
    if (lane.drivable) driving.push_back(lane.id);
  std::mt19937_64 rng(20240611);
  std::uniform_int_distribution<std::size_t> pick(0, driving.size() - 1);
  std::uniform_real_distribution<double> unit(0, 1);
  int same = 0, overlapping = 0;
  double worst = 0;
  for (int i = 0; i < 10000; ++i) {
    const Lane& lane = net.lane(driving[pick(rng)]);
    const double s = lane.s_begin + (lane.s_end - lane.s_begin) * (0.001 + 0.998 * unit(rng));
    const LanePoint at = net.lane_point_at_s(lane.id, s);  // exact, not from the samples
    const double offset = (unit(rng) - 0.5) * 0.8 * at.width;
    const double nx = (at.left.x - at.right.x) / at.width, ny = (at.left.y - at.right.y) / at.width;
    const double x = at.center.x + offset * nx, y = at.center.y + offset * ny;
    const Location loc = net.locate(x, y, at.heading);
    ASSERT_NE(loc.lane, kNoLane);
    ASSERT_TRUE(loc.on_lane);
    if (loc.lane == lane.id) {
      ++same;
      worst = std::max(worst, std::abs(loc.offset - offset));
      EXPECT_NEAR(loc.offset, offset, 0.01) << "lane " << lane.id << " s " << s;
      EXPECT_NEAR(loc.s, s, 0.01);
      EXPECT_NEAR(loc.heading_error, 0, 0.01);
      EXPECT_EQ(loc.road_id, net.document().roads[static_cast<std::size_t>(lane.road)].id);
      EXPECT_EQ(loc.odr_lane, lane.odr_id);
      continue;
    }
    ++overlapping;
    const Lane& other = net.lane(loc.lane);
    EXPECT_TRUE(lane.junction >= 0 && other.junction == lane.junction)
        << "lane " << lane.id << " located as " << loc.lane << " outside a junction";
    EXPECT_LT(std::abs(loc.heading_error), 0.05);
    const LanePoint o = net.lane_point_at_s(loc.lane, loc.s);
    const double px = o.center.x + loc.offset * (o.left.x - o.right.x) / o.width;
    const double py = o.center.y + loc.offset * (o.left.y - o.right.y) / o.width;
    EXPECT_LT(std::hypot(px - x, py - y), 0.01);
  }
  EXPECT_GT(same, 9000);
  RecordProperty("same_lane", same);
  RecordProperty("overlapping_junction_lane", overlapping);
  RecordProperty("worst_lateral_error_m", std::to_string(worst));
}

TEST_P(Localisation, SidewalksOnlyInTheAllLanesIndex) {
  E2E_REQUIRE_TOWN(GetParam());
  const RoadNetwork& net = test::town(GetParam());
  int checked = 0;
  for (const Lane& lane : net.lanes()) {
    if (lane.type != odr::LaneType::kSidewalk || lane.junction >= 0 || lane.length < 5) continue;
    const LanePoint p = net.lane_point(lane.id, lane.length / 2);
    const Location all = net.locate(p.center.x, p.center.y, LaneSet::kAll);
    EXPECT_EQ(all.lane, lane.id);
    EXPECT_TRUE(all.on_lane);
    const Location drivable = net.locate(p.center.x, p.center.y);
    if (drivable.lane != kNoLane) {
      EXPECT_TRUE(net.lane(drivable.lane).drivable);
      EXPECT_FALSE(drivable.on_lane);
    }
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

INSTANTIATE_TEST_SUITE_P(Map, Localisation, ::testing::Values("Town01", "Town02"));

}  // namespace
}  // namespace e2e::map
