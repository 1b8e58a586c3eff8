#pragma once
// The dynamic state of the world at one instant, as the renderer (and a top-down view) needs it
// each frame: every vehicle's pose, size, colour and wheels, and every traffic light's state.
// The static rest of the town is in StaticScene. Filled by World::snapshot() into a caller-owned
// object whose vectors keep their capacity, so a frame loop does not allocate.
#include <array>
#include <cstdint>
#include <vector>

#include "core/world/light_state.hpp"
#include "core/world/static_scene.hpp"

namespace e2e::world {

// A rigid pose: position of the body's reference point and orientation as a unit quaternion
// (w, x, y, z) that maps the body frame (x forward, y left, z up) to the map frame; yaw is the
// heading of x about z, given too because most users only want it.
struct Pose {
  Vec3 position;
  std::array<double, 4> rotation{1, 0, 0, 0};
  double yaw = 0;
};

struct VehicleDimensions {
  double length = 4.6, width = 1.9, height = 1.5;
  double wheelbase = 2.8, track = 1.6, wheel_radius = 0.34;
};

struct VehicleSnapshot {
  int id = 0;  // 0 is the ego; traffic vehicles are 1..N and keep their id when respawned
  bool ego = false;
  // The centre of the vehicle's bounding box projected to the ground below the body (z of the
  // contact patch plane), so a box of `dimensions` drawn from z to z + height sits on the road.
  Pose pose;
  VehicleDimensions dimensions;
  Rgb color{200, 200, 200};
  double speed_mps = 0;
  double wheel_steer_rad = 0;  // front wheels, + to the left
  double wheel_spin_rad = 0;   // rotation of the wheels about their axles, for drawn spokes
  bool braking = false;        // brake lights
};

struct WorldSnapshot {
  double time_s = 0;
  std::uint64_t step = 0;
  std::vector<VehicleSnapshot> vehicles;  // the ego first
  std::vector<LightState> lights;         // indexed like RoadNetwork::traffic_lights()
};

}  // namespace e2e::world
