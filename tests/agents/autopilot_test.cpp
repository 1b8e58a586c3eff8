// The expert on the default routes with traffic, and the infractions only a driven car can cause.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "core/agents/autopilot.hpp"
#include "core/agents/expert_driver.hpp"
#include "core/world/world.hpp"

namespace e2e::agents {
namespace {

using world::InfractionKind;

std::string carla(const char* name) {
  return std::string(E2E_SHARED_MAPS_DIR) + "/" + name + ".xodr";
}

struct RunResult {
  bool completed = false;
  int collisions = 0, red = 0, opposite = 0, minor = 0;
};

RunResult drive(const std::string& town, std::uint64_t seed, int vehicles = -1) {
  world::World w;
  world::EpisodeConfig c;
  c.town = town;
  c.seed = seed;
  c.vehicles = vehicles;
  w.reset(c);
  Autopilot ap;
  ap.reset(w);
  while (!w.done()) w.step(ap.control(w));
  const world::InfractionCounters& k = w.counters();
  RunResult r;
  r.completed = w.status() == world::EpisodeStatus::kCompleted;
  r.collisions =
      k.count(InfractionKind::kVehicleCollision) + k.count(InfractionKind::kStaticCollision);
  r.red = k.count(InfractionKind::kRedLightRun);
  r.opposite = k.count(InfractionKind::kOppositeLane);
  r.minor = k.failures.minor;
  return r;
}

void expect_clean_runs(const std::string& town, int runs) {
  int minor = 0;
  for (int i = 0; i < runs; ++i) {
    const RunResult r = drive(town, 100 + static_cast<std::uint64_t>(i));
    EXPECT_TRUE(r.completed) << town << " seed " << 100 + i;
    EXPECT_EQ(r.collisions, 0) << town << " seed " << 100 + i;
    EXPECT_EQ(r.red, 0) << town << " seed " << 100 + i;
    EXPECT_EQ(r.opposite, 0) << town << " seed " << 100 + i;
    minor += r.minor;
  }
  EXPECT_LE(minor, runs) << town << ": at most one minor failure per run on average";
}

TEST(Autopilot, Town2DefaultRouteWithTrafficIsClean) {
  expect_clean_runs("town2", 1);
}

// Slow: the acceptance runs, 3 seeds per town (the report's 10 come from a scratch program).
TEST(SlowAutopilot, Town1DefaultRoute) {
  expect_clean_runs("town1", 3);
}
TEST(SlowAutopilot, Town2DefaultRoute) {
  expect_clean_runs("town2", 3);
}
TEST(SlowAutopilot, CarlaTown01DefaultRoute) {
  if (!std::filesystem::exists(carla("Town01"))) GTEST_SKIP() << "CARLA maps not present";
  expect_clean_runs(carla("Town01"), 3);
}
TEST(SlowAutopilot, CarlaTown02DefaultRoute) {
  if (!std::filesystem::exists(carla("Town02"))) GTEST_SKIP() << "CARLA maps not present";
  expect_clean_runs(carla("Town02"), 3);
}

TEST(Autopilot, RecoversFromEveryRecoveryStart) {
  using world::RecoveryStart;
  for (RecoveryStart kind : {RecoveryStart::kOffCentre, RecoveryStart::kHeadingError,
                             RecoveryStart::kAcrossCentreLine, RecoveryStart::kAtCurb}) {
    world::World w;
    world::EpisodeConfig c;
    c.town = "town1";
    c.vehicles = 0;
    c.recovery = kind;
    c.seed = 5;
    w.reset(c);
    const double start_offset = std::abs(w.measurements().route_lateral_m) +
                                std::abs(w.measurements().pose.yaw - w.route().start().heading);
    EXPECT_GT(start_offset, 0.1) << static_cast<int>(kind);
    Autopilot ap;
    ap.reset(w);
    for (int i = 0; i < 200; ++i) w.step(ap.control(w));  // 10 s
    EXPECT_LT(std::abs(w.measurements().route_lateral_m), 0.3) << static_cast<int>(kind);
    EXPECT_LT(std::abs(w.measurements().heading_error_rad), 0.05) << static_cast<int>(kind);
    EXPECT_EQ(w.status(), world::EpisodeStatus::kRunning);
  }
}

TEST(Autopilot, StopsForRedAtTheStopLine) {
  world::World w;
  world::EpisodeConfig c;
  c.town = "town2";
  c.vehicles = 0;
  w.reset(c);
  Autopilot ap;
  ap.reset(w);
  int stopped_at_red = 0;
  for (int i = 0; i < 4000 && !w.done(); ++i) {
    w.step(ap.control(w));
    const world::Measurements& m = w.measurements();
    if (m.light == world::LightState::kRed && m.speed_kmh < 0.5 && m.light_distance_m < 6) {
      ++stopped_at_red;
      EXPECT_GT(m.light_distance_m, 0.5 * w.ego().params().dimensions.length);
    }
  }
  EXPECT_GT(stopped_at_red, 0);
  EXPECT_EQ(w.counters().count(InfractionKind::kRedLightRun), 0);
}

// The brake shares of a route with traffic: of the frames in a run of braking that ends at a
// standstill (a stop for a light, a junction or a car), and at a standstill, how many brake above
// the model driver's 0.4.
struct StopShares {
  int stopping = 0, over = 0;
  double max_decel = 0;
};
StopShares stop_shares(AutopilotParams params) {
  world::World w;
  world::EpisodeConfig c;
  c.town = "town2";
  c.seed = 100;
  w.reset(c);
  Autopilot ap(params);
  ap.reset(w);
  StopShares s;
  std::vector<double> run;  // the brake of the current run of braking frames
  double v_before = 0;
  while (!w.done()) {
    const world::VehicleControl control = ap.control(w);
    w.step(control);
    const double v = w.measurements().speed_kmh / 3.6;
    if (v_before > 0.5) s.max_decel = std::max(s.max_decel, (v_before - v) / w.config().control_dt);
    v_before = v;
    if (control.brake > 0) {
      run.push_back(control.brake);
      continue;
    }
    if (!run.empty() && v < 0.3) {
      s.stopping += static_cast<int>(run.size());
      for (double b : run) s.over += b > 0.4 ? 1 : 0;
    }
    run.clear();
  }
  EXPECT_EQ(w.status(), world::EpisodeStatus::kCompleted);
  return s;
}

TEST(Autopilot, StopsDecisivelySoThatTheBrakeCrossesTheDriversThreshold) {
  const StopShares decisive = stop_shares({});
  ASSERT_GT(decisive.stopping, 40);
  EXPECT_GE(decisive.over, 0.95 * decisive.stopping)
      << decisive.over << " of " << decisive.stopping;
  EXPECT_LT(decisive.max_decel, 10.5);  // within the tyres
  AutopilotParams smooth;
  smooth.decisive_stop = false;
  const StopShares old = stop_shares(smooth);
  ASSERT_GT(old.stopping, 40);
  EXPECT_LT(old.over, 0.5 * old.stopping) << old.over << " of " << old.stopping;
}

// Autopilot steering with the throttle held: ignores lights and traffic.
void drive_blind(world::World& w, Autopilot& ap, InfractionKind until, int max_steps) {
  for (int i = 0; i < max_steps && !w.done() && w.counters().count(until) == 0; ++i) {
    world::VehicleControl c = ap.control(w);
    c.throttle = w.measurements().speed_kmh < 30 ? 0.6 : 0.0;
    c.brake = 0;
    w.step(c);
  }
}

TEST(Infractions, RunningLightsGivesARedLightRunSayingHowLongTheLightHadBeenRed) {
  world::World w;
  world::EpisodeConfig c;
  c.town = "town1";
  c.vehicles = 0;
  w.reset(c);
  Autopilot ap;
  ap.reset(w);
  // When each light turned red, watched from outside the monitor (-1: red at the first step,
  // which is all the monitor knows of such a light).
  const std::size_t n = w.lights().states().size();
  std::vector<double> red_since(n, -1);
  std::vector<bool> seen_other(n, false);
  for (int i = 0; i < 8000 && !w.done() && w.counters().count(InfractionKind::kRedLightRun) == 0;
       ++i) {
    world::VehicleControl ctl = ap.control(w);
    ctl.throttle = w.measurements().speed_kmh < 30 ? 0.6 : 0.0;
    ctl.brake = 0;
    w.step(ctl);
    for (std::size_t li = 0; li < n; ++li) {
      const bool red = w.lights().state(static_cast<int>(li)) == world::LightState::kRed;
      if (!red) {
        seen_other[li] = true;
        red_since[li] = -1;
      } else if (i > 0 && seen_other[li] && red_since[li] < 0) {
        red_since[li] = w.measurements().time_s;
      }
    }
  }
  ASSERT_GE(w.counters().count(InfractionKind::kRedLightRun), 1);
  for (const auto& e : w.events()) {
    if (e.kind != InfractionKind::kRedLightRun) continue;
    EXPECT_EQ(e.severity, world::Severity::kCatastrophic);
    ASSERT_GE(e.other, 0);
    const double since = red_since[static_cast<std::size_t>(e.other)];
    if (since < 0) {
      EXPECT_EQ(e.light_red_s, -1);  // red since the episode began
    } else {
      EXPECT_NEAR(e.light_red_s, e.time_s - since, w.config().control_dt + 1e-9);
      EXPECT_GE(e.light_red_s, 0);
    }
  }
}

TEST(Infractions, IgnoringTrafficGivesAVehicleCollision) {
  world::World w;
  world::EpisodeConfig c;
  c.town = "town2";
  c.vehicles = 60;
  c.seed = 3;
  w.reset(c);
  Autopilot ap;
  ap.reset(w);
  drive_blind(w, ap, InfractionKind::kVehicleCollision, 8000);
  ASSERT_GE(w.counters().count(InfractionKind::kVehicleCollision), 1);
  for (const auto& e : w.events()) {
    if (e.kind != InfractionKind::kVehicleCollision) continue;
    EXPECT_NE(e.collision, world::CollisionType::kNone);
    EXPECT_GE(e.other, 1);
    EXPECT_GT(e.impulse, 0);
  }
}

TEST(Infractions, GoingStraightAtATurnIgnoresTheCommand) {
  world::World w;
  world::EpisodeConfig c;
  c.town = "town1";
  c.vehicles = 0;
  w.reset(c);
  Autopilot ap;
  ap.reset(w);
  const map::Maneuver* turn = nullptr;
  for (const auto& m : w.route().maneuvers()) {
    if (m.command == map::Hlc::kLeft || m.command == map::Hlc::kRight) {
      turn = &m;
      break;
    }
  }
  ASSERT_NE(turn, nullptr);
  for (int i = 0; i < 8000 && !w.done(); ++i) {
    world::VehicleControl ctl = ap.control(w);
    if (w.measurements().route_progress_m > turn->entry_m - 6) ctl.steer = 0;
    w.step(ctl);
  }
  EXPECT_EQ(w.status(), world::EpisodeStatus::kOffRoute);
  EXPECT_EQ(w.counters().count(InfractionKind::kIgnoredCommand) +
                w.counters().count(InfractionKind::kRouteDeviation),
            1);
}

TEST(Infractions, CompletingTheRouteIsReported) {
  world::World w;
  world::EpisodeConfig c;
  c.town = "town2";
  c.vehicles = 0;
  c.route = world::RouteChoice::kRandom;
  c.random_route_length_m = 300;
  c.seed = 4;
  w.reset(c);
  Autopilot ap;
  ap.reset(w);
  while (!w.done()) w.step(ap.control(w));
  EXPECT_EQ(w.status(), world::EpisodeStatus::kCompleted);
  EXPECT_EQ(w.counters().count(InfractionKind::kRouteCompleted), 1);
  EXPECT_DOUBLE_EQ(w.route_score(), 1.0);
}

}  // namespace
}  // namespace e2e::agents
