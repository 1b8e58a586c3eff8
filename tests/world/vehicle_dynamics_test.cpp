// The ego car against the figures of a mid-size saloon, on flat ground with nothing else.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "core/world/ego_vehicle.hpp"
#include "core/world/physics_world.hpp"

namespace e2e::world {
namespace {

constexpr double kDt = 0.01;

struct Flat {
  Flat() : colliders(std::make_shared<StaticColliders>(StaticScene{})), physics(colliders) {}
  std::shared_ptr<StaticColliders> colliders;
  PhysicsWorld physics;
};

void run(EgoVehicle& ego, PhysicsWorld& physics, int steps) {
  for (int i = 0; i < steps; ++i) {
    ego.apply(kDt);
    physics.step(kDt);
  }
}

TEST(VehicleDynamics, RestsAtEquilibriumHeight) {
  Flat f;
  EgoVehicle ego(f.physics.bullet(), VehicleParams{}, 10, 5, 0.7, 0);
  run(ego, f.physics, 200);
  EXPECT_NEAR(ego.pose().position.z, 0.0, 0.03);
  EXPECT_NEAR(ego.x(), 10, 0.05);
  EXPECT_NEAR(ego.y(), 5, 0.05);
  EXPECT_NEAR(ego.yaw(), 0.7, 1e-3);
}

TEST(VehicleDynamics, ZeroToHundredInEightToTwelveSeconds) {
  Flat f;
  EgoVehicle ego(f.physics.bullet(), VehicleParams{}, 0, 0, 0.3, 0);
  ego.set_control({0, 1, 0, false, false});
  double t = 0;
  while (ego.speed_mps() * 3.6 < 100 && t < 30) {
    run(ego, f.physics, 1);
    t += kDt;
  }
  EXPECT_GE(t, 8.0);
  EXPECT_LE(t, 12.0);
  EXPECT_NEAR(ego.yaw(), 0.3, 0.01);  // straight
}

TEST(VehicleDynamics, BrakesFromFiftyInUnderFifteenMetres) {
  Flat f;
  EgoVehicle ego(f.physics.bullet(), VehicleParams{}, 0, 0, 0, 0);
  ego.set_control({0, 1, 0, false, false});
  while (ego.speed_mps() * 3.6 < 50) run(ego, f.physics, 1);
  const double x0 = ego.x();
  ego.set_control({0, 0, 1, false, false});
  for (int i = 0; i < 1000 && ego.speed_mps() > 0.01; ++i) run(ego, f.physics, 1);
  EXPECT_LT(ego.x() - x0, 15.0);
  EXPECT_GT(ego.x() - x0, 8.0);  // tyres, not a wall
  EXPECT_NEAR(ego.speed_mps(), 0, 0.05);
}

TEST(VehicleDynamics, FullLockCircleIsTightAndSteerSignIsCarla) {
  for (double steer : {-1.0, 1.0}) {
    Flat f;
    EgoVehicle ego(f.physics.bullet(), VehicleParams{}, 0, 0, 0, 0);
    double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
    for (int i = 0; i < 3000; ++i) {
      ego.set_control({steer, ego.speed_mps() < 2.0 ? 0.3 : 0.0, 0, false, false});
      run(ego, f.physics, 1);
      if (i == 300) {
        // CARLA: positive steer turns right (clockwise, yaw decreasing).
        EXPECT_LT(ego.yaw() * steer, 0.0) << "steer " << steer;
      }
      if (i > 1000) {
        min_x = std::min(min_x, ego.x());
        max_x = std::max(max_x, ego.x());
        min_y = std::min(min_y, ego.y());
        max_y = std::max(max_y, ego.y());
      }
    }
    // The centre's circle at full lock: kerb-to-kerb about 11 m for this car.
    EXPECT_LT(max_x - min_x, 11.0);
    EXPECT_GT(max_x - min_x, 7.0);
    EXPECT_NEAR(max_x - min_x, max_y - min_y, 0.5);
  }
}

TEST(VehicleDynamics, SteeringIsRateLimited) {
  Flat f;
  VehicleParams p;
  EgoVehicle ego(f.physics.bullet(), p, 0, 0, 0, 0);
  ego.set_control({1, 0, 0, false, false});
  run(ego, f.physics, 10);  // 0.1 s: at most 12 degrees of the inner wheel
  const double inner_limit = p.steer_rate_deg_s * 0.1 * std::numbers::pi / 180.0;
  EXPECT_LE(std::abs(ego.front_wheel_angle()), inner_limit + 1e-6);
  EXPECT_GT(std::abs(ego.front_wheel_angle()), 0.5 * inner_limit);
  run(ego, f.physics, 100);
  EXPECT_NEAR(std::abs(ego.front_wheel_angle()), p.max_wheel_angle_deg * std::numbers::pi / 180.0,
              0.1);
}

TEST(VehicleDynamics, ReverseDrivesBackwards) {
  Flat f;
  EgoVehicle ego(f.physics.bullet(), VehicleParams{}, 0, 0, 0, 0);
  ego.set_control({0, 0.5, 0, true, false});
  run(ego, f.physics, 200);
  EXPECT_LT(ego.speed_mps(), -1.0);
  EXPECT_LT(ego.x(), -0.5);
}

}  // namespace
}  // namespace e2e::world
