// The world on a network with height (tests/data/map/bridge.xodr, a figure eight whose road
// "bridge" passes 6.5 m over road "ground"): the road surface is a collision mesh the wheels stand
// on, the ego starts on its lane's surface pitched with it, it is localised on its own level where
// the roads overlap, and traffic rides at its lane's height. Flat towns get none of it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/map/town_catalog.hpp"
#include "core/world/collision_groups.hpp"
#include "core/world/static_colliders.hpp"
#include "core/world/world.hpp"

namespace e2e::world {
namespace {

std::string bridge_path() {
  return std::string(E2E_TEST_DATA_DIR) + "/map/bridge.xodr";
}

int road_meshes(const map::RoadNetwork& network) {
  const StaticColliders colliders(build_static_scene(network, 1));
  int n = 0;
  for (const StaticCollider& c : colliders.ground())
    n += c.kind == static_cast<int>(BodyKind::kRoadSurface) ? 1 : 0;
  return n;
}

// A given route on one lane of a road, from `begin` to `end` metres along it.
EpisodeConfig on_road(const map::RoadNetwork& net, const char* road, double begin, double end) {
  EpisodeConfig c;
  c.town = bridge_path();
  c.vehicles = 0;
  c.route = RouteChoice::kGiven;
  c.route_segments = {{net.find_lane(net.road_index(road), -1, begin), begin, end}};
  return c;
}

// Pitch of the body's forward axis from the pose's rotation (w, x, y, z; x forward).
double pitch_of(const Pose& p) {
  const double w = p.rotation[0], x = p.rotation[1], y = p.rotation[2], z = p.rotation[3];
  return std::asin(std::clamp(2 * (x * z - w * y), -1.0, 1.0));
}

TEST(BridgeWorld, OnlyARaisedNetworkHasARoadMesh) {
  EXPECT_EQ(road_meshes(map::open_town(bridge_path())), 1);
  EXPECT_EQ(road_meshes(map::open_town("town2")), 0);
}

TEST(BridgeWorld, EgoStartsOnTheRampAndStaysOnIt) {
  const map::RoadNetwork net = map::open_town(bridge_path());
  World w;
  w.reset(on_road(net, "bridge", 60, 200));
  const map::LanePoint lp = net.lane_point(w.route().segments().front().lane, 60);
  ASSERT_GT(lp.z, 2.5);
  EXPECT_NEAR(w.ego().pose().position.z, lp.z, 0.05);
  EXPECT_NEAR(pitch_of(w.ego().pose()), std::atan(lp.grade), 0.01);
  VehicleControl hold;
  hold.brake = 1;
  for (int i = 0; i < 40; ++i) w.step(hold);  // 2 s on the brake
  EXPECT_NEAR(w.ego().pose().position.z, lp.z, 0.08);
  EXPECT_LT(std::abs(w.measurements().speed_kmh), 1.0);
  EXPECT_TRUE(w.measurements().on_lane);
  EXPECT_EQ(net.lane(w.measurements().lane).road, net.road_index("bridge"));
}

TEST(BridgeWorld, OnTheDeckTheEgoIsOnTheBridgeNotOnTheRoadBelow) {
  const map::RoadNetwork net = map::open_town(bridge_path());
  World w;
  // The bridge lane crosses the origin (over road "ground") about 168 m along it.
  w.reset(on_road(net, "bridge", 150, 190));
  VehicleControl go;
  go.throttle = 0.4;
  bool crossed = false;
  while (!w.done() && w.measurements().route_progress_m < 35) {
    w.step(go);
    const Pose p = w.ego().pose();
    if (std::hypot(p.position.x, p.position.y) < 2.0) {
      crossed = true;
      EXPECT_GT(p.position.z, 6.0);
      EXPECT_EQ(net.lane(w.measurements().lane).road, net.road_index("bridge"));
      EXPECT_TRUE(w.measurements().on_lane);
    }
  }
  EXPECT_TRUE(crossed);
  EXPECT_EQ(w.counters().count(InfractionKind::kLaneLineTouch), 0);
  EXPECT_EQ(w.counters().count(InfractionKind::kOppositeLane), 0);
  EXPECT_EQ(w.counters().count(InfractionKind::kOffRoad), 0);
}

TEST(BridgeWorld, TrafficRidesAtItsLaneHeight) {
  const map::RoadNetwork net = map::open_town(bridge_path());
  World w;
  EpisodeConfig c = on_road(net, "ground", 20, 120);
  c.vehicles = 6;
  w.reset(c);
  VehicleControl hold;
  hold.brake = 1;
  bool raised = false;
  for (int i = 0; i < 100; ++i) {
    w.step(hold);
    for (const TrafficVehicle& v : w.traffic().vehicles()) {
      const double dist = std::clamp(v.dist, 0.0, net.lane(v.lane).length);
      ASSERT_NEAR(v.z, net.lane_point(v.lane, dist).z, 1e-9);
      raised = raised || v.z > 1.0;
    }
  }
  EXPECT_TRUE(raised) << "no traffic went up the ramp in 5 s";
  WorldSnapshot snap;
  w.snapshot(snap);
  for (std::size_t i = 1; i < snap.vehicles.size(); ++i)
    EXPECT_NEAR(snap.vehicles[i].pose.position.z, w.traffic().vehicles()[i - 1].z, 1e-12);
}

}  // namespace
}  // namespace e2e::world
