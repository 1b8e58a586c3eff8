#pragma once
// The ego car: a mid-size saloon (about a VW Passat / Toyota Camry). The figures are what the
// acceptance tests measure against: 0-100 km/h in about 10 s (power-limited drive force), braking
// from 50 km/h in about 12 m (tyre-limited, mu = 1), a kerb-to-kerb turning circle of about 11 m.
#include "core/world/world_snapshot.hpp"

namespace e2e::world {

struct VehicleParams {
  VehicleDimensions dimensions;  // 4.6 x 1.9 x 1.5 m, wheelbase 2.8 m, track 1.6 m
  double mass_kg = 1500;
  double cg_height_m = 0.55;  // of the centre of mass above the ground at rest
  double ground_clearance_m = 0.25;
  double max_wheel_angle_deg = 35;  // at full steer (the inner wheel; Ackermann on the outer)
  double steer_rate_deg_s = 120;    // the fastest the front wheels turn
  double max_drive_force_n = 6000;  // at the contact patches, below the power limit's speed
  double max_power_w = 95000;
  double reverse_force_n = 3000;
  double brake_force_n = 15000;      // all four wheels at full brake (tyres limit it further)
  double hand_brake_force_n = 6000;  // rear wheels
  double drag_area_m2 = 0.68;        // Cd x frontal area
  double rolling_resistance = 0.012;
  double tyre_friction = 1.0;  // dry asphalt
  // Suspension per wheel, in Bullet's per-unit-mass units (force = value x chassis mass).
  double suspension_stiffness = 20;  // ~1.4 Hz body bounce
  double damping_compression = 2.2;
  double damping_relaxation = 2.8;
  double suspension_rest_m = 0.30;
  double suspension_travel_m = 0.20;
  double roll_influence = 0.1;  // how much of the tyres' side force rolls the body
};

}  // namespace e2e::world
