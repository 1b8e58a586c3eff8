// CARLA's Town01 and Town02 as the loader derives them: the acceptance counts, connectivity,
// traffic lights with their stop lines, speed limits after signs, marks and junction outlines.
// Everything the checks compare against is read from the files themselves.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "map_test_support.hpp"

namespace e2e::map {
namespace {

struct Expected {
  const char* town;
  int junctions, lights, speed_signs;
};

class CarlaTown : public ::testing::TestWithParam<Expected> {
 protected:
  void SetUp() override { E2E_REQUIRE_TOWN(GetParam().town); }
  const RoadNetwork& net() const { return test::town(GetParam().town); }
};

TEST_P(CarlaTown, AcceptanceCounts) {
  const NetworkStats& st = net().stats();
  EXPECT_EQ(st.junctions, GetParam().junctions);
  EXPECT_EQ(st.traffic_lights, GetParam().lights);
  EXPECT_EQ(st.speed_signs, GetParam().speed_signs);
  EXPECT_EQ(st.roads, static_cast<int>(net().document().roads.size()));
  EXPECT_GT(st.driving_lanes, 0);
  EXPECT_LT(st.bounds.min_x, st.bounds.max_x);
  EXPECT_LT(st.bounds.min_y, st.bounds.max_y);
}

TEST_P(CarlaTown, DrivingGraphIsStronglyConnected) {
  const Connectivity& c = net().connectivity();
  EXPECT_EQ(c.components, 1);
  EXPECT_TRUE(c.outside_main.empty());
  EXPECT_EQ(static_cast<int>(c.main.size()), net().stats().driving_lanes);
}

TEST_P(CarlaTown, EveryLightGovernsJunctionEntries) {
  for (const TrafficLight& light : net().traffic_lights()) {
    ASSERT_FALSE(light.incoming.empty()) << "light " << light.id;
    ASSERT_GE(light.junction, 0) << "light " << light.id;
    ASSERT_EQ(light.stop_lines.size(), light.incoming.size());
    for (const StopLine& stop : light.stop_lines) {
      const Lane& lane = net().lane(stop.lane);
      EXPECT_TRUE(lane.drivable);
      EXPECT_LT(lane.junction, 0);
      // The stop line crosses the lane where it enters the light's junction: at the entry of a
      // successor lane of that junction, as wide as the lane.
      bool at_entry = false;
      for (LaneId next : lane.successors) {
        const Lane& n = net().lane(next);
        const Point2 entry = n.samples.front().center;
        if (n.junction == light.junction &&
            std::hypot(entry.x - stop.center.x, entry.y - stop.center.y) < 0.05)
          at_entry = true;
      }
      EXPECT_TRUE(at_entry) << "light " << light.id;
      EXPECT_NEAR(std::hypot(stop.left.x - stop.right.x, stop.left.y - stop.right.y),
                  lane.samples.back().width, 1e-9);
    }
  }
}

TEST_P(CarlaTown, EveryEntryOfASignalisedJunctionHasALight) {
  for (const JunctionInfo& j : net().junctions()) {
    if (j.lights.empty()) continue;
    std::size_t phased = 0;
    for (const auto& phase : j.phases) phased += phase.size();
    EXPECT_EQ(phased, j.lights.size());
    for (LaneId in : j.incoming) {
      bool governed = false;
      for (int li : j.lights) {
        const auto& inc = net().traffic_lights()[static_cast<std::size_t>(li)].incoming;
        governed |= std::find(inc.begin(), inc.end(), in) != inc.end();
      }
      EXPECT_TRUE(governed) << "junction " << j.id << " entry lane " << in;
    }
  }
}

TEST_P(CarlaTown, LaneAfterASpeed60SignReads60) {
  const odr::Document& doc = net().document();
  int checked = 0;
  for (const SpeedSign& sign : net().speed_signs()) {
    const odr::Road& road = doc.roads[static_cast<std::size_t>(sign.road)];
    const bool is_60 = std::any_of(road.objects.begin(), road.objects.end(), [&](const auto& o) {
      return o.id == sign.id && o.name == "Speed_60";
    });
    if (!is_60) continue;
    EXPECT_DOUBLE_EQ(sign.kmh, 60);
    ASSERT_FALSE(sign.lanes.empty()) << "sign " << sign.id;
    for (LaneId id : sign.lanes) {
      const double dist = net().dist_at_s(id, sign.s);
      EXPECT_DOUBLE_EQ(net().speed_limit_kmh(id, dist + 1e-6), 60) << "sign " << sign.id;
      const LanePoint p = net().lane_point(id, std::min(dist + 0.5, net().lane(id).length));
      EXPECT_DOUBLE_EQ(net().locate(p.center.x, p.center.y, p.heading).speed_limit_kmh, 60);
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
}

TEST_P(CarlaTown, SignsRuleTheLanesOnTheirSide) {
  for (const SpeedSign& sign : net().speed_signs())
    for (LaneId id : sign.lanes) {
      const Lane& lane = net().lane(id);
      EXPECT_TRUE(lane.drivable);
      EXPECT_EQ(lane.road, sign.road);
      EXPECT_EQ(lane.odr_id < 0, sign.t < net().lane_offset_at(sign.road, sign.s));
    }
}

TEST_P(CarlaTown, EveryDrivablePointHasASpeedLimit) {
  for (const Lane& lane : net().lanes()) {
    if (!lane.drivable) continue;
    ASSERT_FALSE(lane.speed.empty());
    EXPECT_EQ(lane.speed.front().dist, 0);
    for (const SpeedZone& z : lane.speed) EXPECT_GT(z.kmh, 0);
  }
}

TEST_P(CarlaTown, MarksKerbsAndJunctionOutlines) {
  EXPECT_FALSE(net().marks().empty());
  for (const MarkLine& m : net().marks()) EXPECT_GE(m.points.size(), 2u);
  EXPECT_FALSE(net().curbs().empty());
  for (std::size_t j = 0; j < net().junctions().size(); ++j) {
    const JunctionInfo& info = net().junctions()[j];
    EXPECT_GE(info.outline.size(), 3u);
    EXPECT_FALSE(info.lanes.empty());
    for (LaneId id : info.lanes) {
      const Lane& lane = net().lane(id);
      EXPECT_EQ(lane.junction, static_cast<int>(j));
      const Point2 mid = net().lane_point(id, lane.length / 2).center;
      EXPECT_EQ(net().junction_at(mid.x, mid.y), static_cast<int>(j));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Map, CarlaTown,
                         ::testing::Values(Expected{"Town01", 12, 36, 22},
                                           Expected{"Town02", 8, 24, 21}),
                         [](const ::testing::TestParamInfo<Expected>& p) {
                           return std::string(p.param.town);
                         });

}  // namespace
}  // namespace e2e::map
