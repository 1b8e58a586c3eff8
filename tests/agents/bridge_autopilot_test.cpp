// The acceptance of elevation (issue 16): on tests/data/map/bridge.xodr, a figure eight whose road
// "bridge" passes 6.5 m over road "ground", the expert drives a route over the bridge and a route
// under it, 10 seeds each with traffic, and completes every one without a collision, without
// leaving its lane's road, without getting stuck and without taking the other level's lanes for
// its own (which would show as opposite-lane or off-road events where the roads cross).
#include <gtest/gtest.h>

#include <string>

#include "core/agents/autopilot.hpp"
#include "core/map/town_catalog.hpp"
#include "core/world/world.hpp"

namespace e2e::agents {
namespace {

using world::InfractionKind;

std::string bridge_path() {
  return std::string(E2E_TEST_DATA_DIR) + "/map/bridge.xodr";
}

// Over: from the end of "ground" up the ramp, across the deck and down onto "ground" again.
// Under: along "ground" through the crossing under the deck. Lane -1 runs along +s.
std::vector<map::RouteSegment> route(const map::RoadNetwork& net, bool over) {
  const map::LaneId ground = net.find_lane(net.road_index("ground"), -1, 0);
  const map::LaneId bridge = net.find_lane(net.road_index("bridge"), -1, 0);
  const double g = net.lane(ground).length, b = net.lane(bridge).length;
  if (over) return {{ground, g - 60, g}, {bridge, 0, b}, {ground, 0, 20}};
  return {{ground, 20, g - 20}};
}

struct Drive {
  world::EpisodeStatus status = world::EpisodeStatus::kRunning;
  int collisions = 0, opposite = 0, offroad = 0, lines = 0;
  double min_z = 1e9, max_z = -1e9;
};

Drive drive(const map::RoadNetwork& net, bool over, std::uint64_t seed) {
  world::World w;
  world::EpisodeConfig c;
  c.town = bridge_path();
  c.seed = seed;
  c.vehicles = 4;
  c.route = world::RouteChoice::kGiven;
  c.route_segments = route(net, over);
  w.reset(c);
  Autopilot ap;
  ap.reset(w);
  Drive d;
  while (!w.done()) {
    w.step(ap.control(w));
    const double z = w.ego().pose().position.z;
    d.min_z = std::min(d.min_z, z);
    d.max_z = std::max(d.max_z, z);
  }
  const world::InfractionCounters& k = w.counters();
  d.status = w.status();
  d.collisions =
      k.count(InfractionKind::kVehicleCollision) + k.count(InfractionKind::kStaticCollision);
  d.opposite = k.count(InfractionKind::kOppositeLane);
  d.offroad = k.count(InfractionKind::kOffRoad);
  d.lines = k.count(InfractionKind::kLaneLineTouch);
  return d;
}

void expect_ten_clean(bool over) {
  const map::RoadNetwork net = map::open_town(bridge_path());
  int completed = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Drive d = drive(net, over, seed);
    const char* which = over ? "over" : "under";
    completed += d.status == world::EpisodeStatus::kCompleted ? 1 : 0;
    EXPECT_EQ(d.status, world::EpisodeStatus::kCompleted)
        << which << " seed " << seed << ": " << world::episode_status_name(d.status);
    EXPECT_EQ(d.collisions, 0) << which << " seed " << seed;
    EXPECT_EQ(d.opposite, 0) << which << " seed " << seed;
    EXPECT_EQ(d.offroad, 0) << which << " seed " << seed;
    EXPECT_EQ(d.lines, 0) << which << " seed " << seed;
    if (over) {
      EXPECT_GT(d.max_z, 6.3) << "seed " << seed << ": never on the deck";
    } else {
      EXPECT_LT(d.max_z, 0.3) << "seed " << seed << ": left the ground road";
    }
    EXPECT_GT(d.min_z, -0.3) << which << " seed " << seed;
  }
  EXPECT_EQ(completed, 10) << (over ? "over" : "under") << " the bridge";
}

TEST(BridgeAutopilot, DrivesOverTheBridgeTenOfTen) {
  expect_ten_clean(true);
}

TEST(BridgeAutopilot, DrivesUnderTheBridgeTenOfTen) {
  expect_ten_clean(false);
}

}  // namespace
}  // namespace e2e::agents
