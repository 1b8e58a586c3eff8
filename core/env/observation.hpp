#pragma once
// The flat observation vector a learner gets each step (the C ABI's E2E_OBS_* are these indices)
// and its bounds; every entry is clipped to its bounds so that it always lies in the declared
// space.
#include <array>
#include <span>

#include "core/world/world.hpp"

namespace e2e::env {

enum ObservationIndex : int {
  kObsSpeed = 0,              // speed_kmh / 100
  kObsSpeedLimit = 1,         // speed_limit_kmh / 100
  kObsLight = 2,              // 4: one-hot none, green, yellow, red
  kObsLightDistance = 6,      // light_distance_m / 60; 1 when none
  kObsCommand = 7,            // 4: one-hot follow lane, left, right, straight
  kObsJunctionDistance = 11,  // distance_to_junction_m / 100, at most 1; 1 when none
  kObsLaneOffset = 12,        // lane_offset_m / 2
  kObsHeading = 13,           // 2: sin, cos of heading_error_rad
  kObsRouteLateral = 15,      // route_lateral_m / 2
  kObsRouteProgress = 16,     // 0..1
  kObsOnLane = 17,            // 0 or 1
  kObsInJunction = 18,        // 0 or 1
  kObsYawRate = 19,           // rad/s
  kObsControl = 20,           // 3: applied steer, throttle, brake
  kObsLeadDistance = 23,      // nearest vehicle ahead in the ego's path, m / 50; 1 when none
  kObsLeadClosing = 24,       // its closing speed (ego minus its speed along the heading), m/s / 10
  kObservationSize = 25,
};

struct ObservationBounds {
  std::array<float, kObservationSize> low, high;
};
const ObservationBounds& observation_bounds();

// The nearest traffic vehicle whose centre is ahead of the ego inside a straight corridor 1.8 m
// either side, by the gap between the two bumpers; distance_m < 0 when there is none within 50 m.
struct LeadVehicle {
  double distance_m = -1, closing_mps = 0;
};
LeadVehicle lead_vehicle(const world::World& world);

// `out` holds at least kObservationSize floats (kInvalidArg otherwise).
void write_observation(const world::World& world, std::span<float> out);

}  // namespace e2e::env
