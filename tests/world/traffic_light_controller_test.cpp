#include <gtest/gtest.h>

#include "core/base/error.hpp"
#include "core/map/town_catalog.hpp"
#include "core/world/junction_conflicts.hpp"
#include "core/world/traffic_light_controller.hpp"
#include "test_towns.hpp"

namespace e2e::world {
namespace {

// Over two whole cycles: every light goes green, yellow and red for the set times, and no two
// lights whose movements conflict are ever green or yellow together.
void check_cycles(const map::RoadNetwork& net, const LightTiming& timing) {
  JunctionConflicts conflicts(net);
  TrafficLightController c(net, conflicts, timing);
  c.reset(5);
  const auto& lights = net.traffic_lights();
  std::vector<double> green(lights.size(), 0), yellow(lights.size(), 0);
  const double dt = 0.05;
  const double horizon = 2 * 4 * (timing.green_s + timing.yellow_s + timing.all_red_s) + 1;
  for (double t = 0; t < horizon; t += dt) {
    c.advance(dt);
    for (std::size_t a = 0; a < lights.size(); ++a) {
      if (c.state(static_cast<int>(a)) == LightState::kGreen) green[a] += dt;
      if (c.state(static_cast<int>(a)) == LightState::kYellow) yellow[a] += dt;
      if (c.state(static_cast<int>(a)) == LightState::kRed) continue;
      for (std::size_t b = a + 1; b < lights.size(); ++b) {
        if (c.state(static_cast<int>(b)) == LightState::kRed) continue;
        for (map::LaneId in_a : lights[a].incoming) {
          for (map::LaneId ja : net.lane(in_a).successors) {
            for (map::LaneId in_b : lights[b].incoming) {
              for (map::LaneId jb : net.lane(in_b).successors) {
                ASSERT_FALSE(conflicts.conflict(ja, jb))
                    << "lights " << a << " and " << b << " open conflicting paths at t=" << t;
              }
            }
          }
        }
      }
    }
  }
  for (std::size_t a = 0; a < lights.size(); ++a) {
    EXPECT_GT(green[a], timing.green_s - 0.1) << "light " << a;
    EXPECT_GT(yellow[a], timing.yellow_s - 0.1) << "light " << a;
  }
}

TEST(TrafficLightController, Town1PhasesCycleWithoutConflicts) {
  check_cycles(map::open_town("town1"), LightTiming{});
}

TEST(TrafficLightController, CarlaTown01PhasesCycleWithoutConflicts) {
  if (!testing::have_carla_map("Town01")) GTEST_SKIP() << "CARLA maps not present";
  check_cycles(map::open_town(testing::carla_map("Town01")), LightTiming{6, 2, 1});
}

TEST(TrafficLightController, StateChangesAtTheConfiguredTimes) {
  const map::RoadNetwork net = map::open_town("town2");
  JunctionConflicts conflicts(net);
  TrafficLightController c(net, conflicts, LightTiming{7, 2, 1});
  c.reset(1);
  const int light = net.junctions()[0].lights[0];
  // Run to the start of a green.
  LightState last = c.state(light);
  double t = 0;
  while (!(last != LightState::kGreen && c.state(light) == LightState::kGreen)) {
    last = c.state(light);
    c.advance(0.01);
    t += 0.01;
    ASSERT_LT(t, 200);
  }
  EXPECT_NEAR(c.time_to_change(light), 7.0, 0.02);
  double green = 0;
  while (c.state(light) == LightState::kGreen) c.advance(0.01), green += 0.01;
  EXPECT_NEAR(green, 7.0, 0.02);
  EXPECT_EQ(c.state(light), LightState::kYellow);
  double yellow = 0;
  while (c.state(light) == LightState::kYellow) c.advance(0.01), yellow += 0.01;
  EXPECT_NEAR(yellow, 2.0, 0.02);
  EXPECT_EQ(c.state(light), LightState::kRed);
}

TEST(TrafficLightController, ConflictingMapPhasesAreDerivedFromGeometry) {
  // One controller for every light of each junction: a phase that opens crossing movements.
  map::odr::Document doc = map::town_document("town1");
  for (map::odr::Junction& j : doc.junctions) {
    if (j.controllers.size() < 2) continue;
    std::vector<map::odr::Control> all;
    for (const auto& jc : j.controllers) {
      for (const auto& ctrl : doc.controllers) {
        if (ctrl.id == jc.id) all.insert(all.end(), ctrl.controls.begin(), ctrl.controls.end());
      }
    }
    for (auto& ctrl : doc.controllers) {
      if (ctrl.id == j.controllers[0].id) ctrl.controls = all;
      for (std::size_t k = 1; k < j.controllers.size(); ++k) {
        if (ctrl.id == j.controllers[k].id) ctrl.controls.clear();
      }
    }
  }
  const map::RoadNetwork net(std::move(doc), "merged");
  JunctionConflicts conflicts(net);
  TrafficLightController c(net, conflicts);
  int derived = 0;
  for (std::size_t j = 0; j < net.junctions().size(); ++j) {
    if (net.junctions()[j].lights.size() > 1 && c.derived(static_cast<int>(j))) ++derived;
  }
  EXPECT_GT(derived, 0);
  check_cycles(net, LightTiming{});
}

TEST(TrafficLightController, RejectsBadTiming) {
  const map::RoadNetwork net = map::open_town("town2");
  JunctionConflicts conflicts(net);
  EXPECT_THROW(TrafficLightController(net, conflicts, LightTiming{0, 3, 1}), Error);
  EXPECT_THROW(TrafficLightController(net, conflicts, LightTiming{10, -1, 1}), Error);
}

}  // namespace
}  // namespace e2e::world
