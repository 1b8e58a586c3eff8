// Traffic on its own (no ego nearby): no two vehicles ever overlap, and nobody stays stopped.
#include <gtest/gtest.h>

#include <cmath>

#include "core/map/town_catalog.hpp"
#include "core/world/traffic.hpp"
#include "test_towns.hpp"

namespace e2e::world {
namespace {

struct SoakResult {
  int overlap_steps = 0, respawns = 0, idle_windows = 0, vehicles = 0;
};

SoakResult soak(const map::RoadNetwork& net, int vehicles, double minutes, std::uint64_t seed) {
  JunctionConflicts conflicts(net);
  LaneTable lanes(net, conflicts);
  TrafficLightController lights(net, conflicts);
  lights.reset(seed);
  Traffic traffic(net, conflicts, lanes);
  EgoPresence ego;
  ego.x = ego.y = 1e6;  // far away
  TrafficOptions options;
  options.vehicles = vehicles;
  traffic.reset(seed, options, ego);
  SoakResult r;
  r.vehicles = static_cast<int>(traffic.vehicles().size());
  std::vector<double> moved(traffic.vehicles().size(), 0);
  const double dt = 0.05;
  const int window = static_cast<int>(180 / dt);  // every vehicle moves within every 3 minutes
  const int steps = static_cast<int>(minutes * 60 / dt);
  for (int i = 0; i < steps; ++i) {
    lights.advance(dt);
    traffic.step(dt, lights, ego);
    for (const TrafficVehicle& v : traffic.vehicles()) {
      const double d = std::hypot(v.x - v.prev_x, v.y - v.prev_y);
      if (d < 5) moved[static_cast<std::size_t>(v.id - 1)] += d;
    }
    if (traffic.overlapping_pairs() > 0) ++r.overlap_steps;
    if ((i + 1) % window == 0) {
      for (double& m : moved) {
        if (m < 1.0) ++r.idle_windows;
        m = 0;
      }
    }
  }
  for (const TrafficVehicle& v : traffic.vehicles()) r.respawns += v.respawns;
  return r;
}

TEST(Traffic, Town1ThreeMinutesTwentyVehicles) {
  const SoakResult r = soak(map::open_town("town1"), 20, 3, 11);
  EXPECT_EQ(r.vehicles, 20);
  EXPECT_EQ(r.overlap_steps, 0);
  EXPECT_EQ(r.idle_windows, 0);
  EXPECT_EQ(r.respawns, 0);
}

TEST(Traffic, SpawnsAreDeterministicAndApart) {
  const map::RoadNetwork net = map::open_town("town2");
  JunctionConflicts conflicts(net);
  LaneTable lanes(net, conflicts);
  Traffic a(net, conflicts, lanes), b(net, conflicts, lanes);
  EgoPresence ego;
  TrafficOptions options;
  options.vehicles = 15;
  a.reset(3, options, ego);
  b.reset(3, options, ego);
  ASSERT_EQ(a.vehicles().size(), 15u);
  for (std::size_t i = 0; i < 15; ++i) {
    EXPECT_EQ(a.vehicles()[i].x, b.vehicles()[i].x);
    EXPECT_GE(std::hypot(a.vehicles()[i].x - ego.x, a.vehicles()[i].y - ego.y),
              options.start_ego_distance_m);
    EXPECT_FALSE(lanes[a.vehicles()[i].lane].in_junction);
  }
  EXPECT_EQ(a.overlapping_pairs(), 0);
}

// Slow: the acceptance soak. 30 simulated minutes of 40 vehicles in CARLA's Town01.
TEST(SlowTraffic, CarlaTown01ThirtyMinutesFortyVehicles) {
  if (!testing::have_carla_map("Town01")) GTEST_SKIP() << "CARLA maps not present";
  const SoakResult r = soak(map::open_town(testing::carla_map("Town01")), 40, 30, 7);
  EXPECT_EQ(r.vehicles, 40);
  EXPECT_EQ(r.overlap_steps, 0);
  EXPECT_EQ(r.idle_windows, 0);
  EXPECT_LE(r.respawns, 4);
}

}  // namespace
}  // namespace e2e::world
