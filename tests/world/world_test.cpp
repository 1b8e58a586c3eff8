// Episodes: determinism, bad input, and the infractions a scripted drive causes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "core/base/error.hpp"
#include "core/world/leaderboard_score.hpp"
#include "core/world/world.hpp"

namespace e2e::world {
namespace {

EpisodeConfig town(const char* name, int vehicles, std::uint64_t seed = 1) {
  EpisodeConfig c;
  c.town = name;
  c.vehicles = vehicles;
  c.seed = seed;
  return c;
}

// Holds a speed with a P controller on throttle/brake and steers with `steer`.
VehicleControl cruise(const World& w, double kmh, double steer) {
  const double err = kmh - w.measurements().speed_kmh;
  VehicleControl c;
  c.steer = steer;
  c.throttle = err > 0 ? std::min(1.0, 0.1 * err) : 0;
  c.brake = err < -3 ? std::min(1.0, -0.05 * err) : 0;
  return c;
}

std::vector<std::uint64_t> hashes(const EpisodeConfig& config, int steps) {
  World w;
  w.reset(config);
  std::vector<std::uint64_t> out;
  for (int i = 0; i < steps && !w.done(); ++i) {
    w.step(cruise(w, 25, 0.05 * std::sin(0.02 * i)));
    out.push_back(w.state_hash());
  }
  return out;
}

TEST(World, SameSeedSameEpisodeBitForBit) {
  const EpisodeConfig c = town("town1", 20, 42);
  const auto a = hashes(c, 300), b = hashes(c, 300);
  ASSERT_EQ(a.size(), 300u);
  EXPECT_EQ(a, b);
  EpisodeConfig other = c;
  other.seed = 43;
  EXPECT_NE(hashes(other, 300), a);
}

TEST(World, ResetReplaysTheSameEpisode) {
  World w;
  const EpisodeConfig c = town("town2", 15, 9);
  std::uint64_t first = 0;
  for (int round = 0; round < 2; ++round) {
    w.reset(c);
    for (int i = 0; i < 100; ++i) w.step(cruise(w, 20, 0.0));
    if (round == 0) first = w.state_hash();
  }
  EXPECT_EQ(w.state_hash(), first);
}

template <typename F>
void expect_error(F&& f, ErrorCode code, const std::string& fragment) {
  try {
    f();
    FAIL() << "no error, expected one mentioning '" << fragment << "'";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), code) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(World, BadInputIsAClearError) {
  World w;
  expect_error([&] { w.step({}); }, ErrorCode::kBadState, "reset");
  EpisodeConfig c = town("town9", 0);
  expect_error([&] { w.reset(c); }, ErrorCode::kInvalidArg, "town9");
  c = town("town2", 0);
  c.weather = "Foggy";
  expect_error([&] { w.reset(c); }, ErrorCode::kInvalidArg, "ClearNoon");
  c = town("town2", -3);
  expect_error([&] { w.reset(c); }, ErrorCode::kInvalidArg, "vehicles");
  c = town("town2", 0);
  c.physics_substeps = 2;
  expect_error([&] { w.reset(c); }, ErrorCode::kInvalidArg, "100 Hz");
  c = town("town2", 0);
  c.control_dt = std::numeric_limits<double>::quiet_NaN();
  expect_error([&] { w.reset(c); }, ErrorCode::kInvalidArg, "control_dt");
  c = town("town2", 0);
  c.route = RouteChoice::kGiven;
  expect_error([&] { w.reset(c); }, ErrorCode::kInvalidArg, "route_segments");

  c = town("town2", 0);
  c.time_limit_s = 0.2;
  w.reset(c);
  VehicleControl nan_steer;
  nan_steer.steer = std::numeric_limits<double>::quiet_NaN();
  expect_error([&] { w.step(nan_steer); }, ErrorCode::kInvalidArg, "control.steer");
  w.step({2.0, 7.0, 0, false, false});  // clamped, documented
  EXPECT_EQ(w.measurements().control.steer, 1.0);
  EXPECT_EQ(w.measurements().control.throttle, 1.0);
  while (!w.done()) w.step({});
  EXPECT_EQ(w.status(), EpisodeStatus::kTimeLimit);
  expect_error([&] { w.step({}); }, ErrorCode::kBadState, "over");
}

TEST(World, MeasurementsAtTheStart) {
  World w;
  w.reset(town("town1", 0));
  const Measurements& m = w.measurements();
  EXPECT_TRUE(m.on_lane);
  EXPECT_NEAR(m.lane_offset_m, 0, 0.05);
  EXPECT_NEAR(m.heading_error_rad, 0, 0.02);
  EXPECT_GT(m.speed_limit_kmh, 0);
  EXPECT_NEAR(m.route_progress_m, 0, 0.01);
  EXPECT_GT(m.route_length_m, 500);
  WorldSnapshot snap;
  w.snapshot(snap);
  EXPECT_EQ(snap.vehicles.size(), 1u);
  EXPECT_TRUE(snap.vehicles[0].ego);
  EXPECT_EQ(snap.lights.size(), w.network().traffic_lights().size());
}

int count(const World& w, InfractionKind k) {
  return w.counters().count(k);
}

const InfractionEvent* first(const World& w, InfractionKind k) {
  for (const InfractionEvent& e : w.events()) {
    if (e.kind == k) return &e;
  }
  return nullptr;
}

TEST(Infractions, DriftingLeftTouchesTheLineThenEntersTheOppositeLane) {
  World w;
  w.reset(town("town1", 0));
  for (int i = 0; i < 400 && count(w, InfractionKind::kOppositeLane) == 0; ++i) {
    w.step(cruise(w, 20, i < 40 ? 0.0 : -0.04));
  }
  const InfractionEvent* line = first(w, InfractionKind::kLaneLineTouch);
  const InfractionEvent* opposite = first(w, InfractionKind::kOppositeLane);
  ASSERT_NE(line, nullptr);
  ASSERT_NE(opposite, nullptr);
  EXPECT_EQ(line->severity, Severity::kMinor);
  EXPECT_NE(line->mark_type, map::odr::MarkType::kNone);
  EXPECT_EQ(opposite->severity, Severity::kCatastrophic);
  EXPECT_LT(line->time_s, opposite->time_s);
  EXPECT_EQ(count(w, InfractionKind::kLaneLineTouch), 1);  // one touch, one event
  EXPECT_EQ(w.counters().failures.catastrophic, 1);
}

TEST(Infractions, DriftingRightTouchesTheCurbAndLeavesTheRoad) {
  World w;
  w.reset(town("town1", 0));
  for (int i = 0; i < 400 && count(w, InfractionKind::kOffRoad) == 0; ++i) {
    w.step(cruise(w, 15, i < 40 ? 0.0 : 0.05));
  }
  ASSERT_EQ(count(w, InfractionKind::kCurbTouch), 1);
  ASSERT_EQ(count(w, InfractionKind::kOffRoad), 1);
  const InfractionEvent* curb = first(w, InfractionKind::kCurbTouch);
  const InfractionEvent* off = first(w, InfractionKind::kOffRoad);
  ASSERT_TRUE(curb != nullptr && off != nullptr);
  EXPECT_LE(curb->time_s, off->time_s);
  EXPECT_EQ(curb->severity, Severity::kMinor);
}

TEST(Infractions, DrivingIntoABuildingIsAStaticCollisionWithoutRecovery) {
  World w;
  w.reset(town("town2", 0));
  // The nearest building to the start, driven at with pursuit steering.
  const Pose start = w.measurements().pose;
  double best = 1e9, tx = 0, ty = 0;
  for (const Extrusion& e : w.scene().extrusions) {
    if (e.kind != SceneKind::kBuilding) continue;
    double cx = 0, cy = 0;
    for (const auto& p : e.outline) cx += p.x / 4, cy += p.y / 4;
    const double d = std::hypot(cx - start.position.x, cy - start.position.y);
    if (d < best) best = d, tx = cx, ty = cy;
  }
  for (int i = 0; i < 1200 && !w.done() && count(w, InfractionKind::kStaticNoRecovery) == 0; ++i) {
    const Pose& p = w.measurements().pose;
    const double bearing = std::remainder(std::atan2(ty - p.position.y, tx - p.position.x) - p.yaw,
                                          2 * std::numbers::pi);
    VehicleControl c = cruise(w, 12, std::clamp(-2.0 * bearing, -1.0, 1.0));
    if (count(w, InfractionKind::kStaticCollision) > 0) c.throttle = 0.6, c.brake = 0;
    w.step(c);
  }
  const InfractionEvent* hit = first(w, InfractionKind::kStaticCollision);
  ASSERT_NE(hit, nullptr);
  EXPECT_GT(hit->impulse, 0);
  EXPECT_GE(hit->static_kind, 0);
  ASSERT_EQ(count(w, InfractionKind::kStaticNoRecovery), 1);
  // Counted once, as severe.
  EXPECT_EQ(w.counters().failures.moderate, 0);
  EXPECT_GE(w.counters().failures.severe, 1);
  EXPECT_LT(w.route_score(), kPenaltyStatic + 1e-9);
}

TEST(Infractions, StandingStillIsStuck) {
  World w;
  EpisodeConfig c = town("town2", 0);
  c.stuck_after_s = 3;
  w.reset(c);
  while (!w.done()) w.step({0, 0, 1, false, false});
  EXPECT_EQ(w.status(), EpisodeStatus::kStuck);
  EXPECT_EQ(count(w, InfractionKind::kStuck), 1);
  EXPECT_NEAR(w.measurements().time_s, 3.0, 0.06);
}

TEST(Infractions, VehicleCollisionClassification) {
  // Ego at the origin heading +x.
  EXPECT_EQ(classify_vehicle_collision(0, 0, 0, 2.3, 0, 0.1), CollisionType::kRearEnd);
  EXPECT_EQ(classify_vehicle_collision(0, 0, 0, -2.3, 0, -0.1), CollisionType::kRearEnded);
  EXPECT_EQ(classify_vehicle_collision(0, 0, 0, 2.3, 0.5, 3.0), CollisionType::kOncoming);
  EXPECT_EQ(classify_vehicle_collision(0, 0, 0, 1.0, 0.9, 1.5), CollisionType::kSide);
  EXPECT_EQ(vehicle_collision_severity(CollisionType::kRearEnd, 10), Severity::kModerate);
  EXPECT_EQ(vehicle_collision_severity(CollisionType::kRearEnd, 40), Severity::kSevere);
  EXPECT_EQ(vehicle_collision_severity(CollisionType::kOncoming, 5), Severity::kCatastrophic);
}

TEST(LeaderboardScore, PenaltiesMultiplyPerInfraction) {
  InfractionCounters k;
  EXPECT_DOUBLE_EQ(route_score(0.8, k), 0.8);
  k.by_kind[static_cast<int>(InfractionKind::kVehicleCollision)] = 2;
  k.by_kind[static_cast<int>(InfractionKind::kRedLightRun)] = 1;
  k.by_kind[static_cast<int>(InfractionKind::kStaticCollision)] = 1;
  EXPECT_NEAR(route_score(1.0, k), 0.6 * 0.6 * 0.7 * 0.65, 1e-12);
  EXPECT_NEAR(driving_score({1.0, 0.5, 0.0}), 0.5, 1e-12);
  EXPECT_EQ(driving_score({}), 0.0);
}

}  // namespace
}  // namespace e2e::world
