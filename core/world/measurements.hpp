#pragma once
// What the ego knows about itself each step (the recorded measurements and the model inputs).
#include <cstdint>

#include "core/map/high_level_command.hpp"
#include "core/map/road_network.hpp"
#include "core/world/light_state.hpp"
#include "core/world/vehicle_control.hpp"
#include "core/world/world_snapshot.hpp"

namespace e2e::world {

struct Measurements {
  double time_s = 0;
  std::uint64_t step = 0;
  Pose pose;                   // bounding-box centre on the ground
  double speed_kmh = 0;        // signed along the heading
  double speed_limit_kmh = 0;  // of the lane the ego is on (the last one, when off every lane)
  // The light that governs the route ahead: the first traffic-light lane on the route from here,
  // until the ego's centre passes its stop line. kNone when no light lies within 60 m.
  LightState light = LightState::kNone;
  int light_index = -1;          // into RoadNetwork::traffic_lights()
  double light_distance_m = -1;  // from the ego's centre to the stop line along the route
  map::Hlc command = map::Hlc::kFollowLane;
  double route_progress = 0;  // 0..1
  double route_progress_m = 0;
  double route_length_m = 0;
  double distance_to_junction_m = -1;
  double route_lateral_m = 0;  // from the route's centre line, + left
  // From the lane the ego's centre is on (or nearest), as RoadNetwork::locate reports it.
  map::LaneId lane = map::kNoLane;
  double lane_offset_m = 0;      // + left of the lane centre
  double heading_error_rad = 0;  // ego yaw minus lane heading
  bool on_lane = false, in_junction = false;
  double yaw_rate = 0;
  VehicleControl control;  // as applied (sanitized)
};

}  // namespace e2e::world
