#pragma once
// Everything an episode is reset with. Defaults give the paper's setting: town1, its default
// route, ClearNoon, the town's regular traffic (CARLA NoCrash: 20 vehicles in town1/Town01, 15 in
// town2/Town02), 20 Hz control with 100 Hz physics.
#include <cstdint>
#include <string>
#include <vector>

#include "core/map/route.hpp"
#include "core/world/traffic_light_controller.hpp"
#include "core/world/vehicle_params.hpp"

namespace e2e::world {

enum class RouteChoice { kDefault, kRandom, kGiven };

// How the ego starts relative to the route's first point: on the centre line (kNone), or in a
// state the expert must recover from. Magnitudes are drawn from the episode seed within the ranges
// given here.
enum class RecoveryStart {
  kNone,
  kOffCentre,         // 0.6..1.1 m to either side of the lane centre
  kHeadingError,      // 12..25 degrees either way
  kAcrossCentreLine,  // centre 0.4..0.8 m across the left lane border, turned 5..12 degrees out
  kAtCurb,            // right wheels 0.1..0.3 m from the right lane border
  kRandom,            // one of the above at random
};

struct EpisodeConfig {
  std::uint64_t seed = 0;
  std::string town = "town1";  // as map::open_town takes it
  RouteChoice route = RouteChoice::kDefault;
  std::vector<map::RouteSegment> route_segments;  // kGiven
  double random_route_length_m = 1000.0;          // kRandom
  std::string weather = "ClearNoon";              // one of kWeatherPresets; carried only
  int vehicles = -1;                              // -1: the town's default
  RecoveryStart recovery = RecoveryStart::kNone;
  // Seconds; 0: the route's length at 10 km/h plus 10 s (CARLA's CoRL timeout) plus 30 s per
  // traffic-light junction on the route for the waits.
  double time_limit_s = 0;
  double stuck_after_s = 90.0;  // no route progress this long ends the episode
  bool end_on_collision = false;
  double control_dt = 0.05;
  int physics_substeps = 5;  // per control step; control_dt / substeps must be <= 0.01 s
  LightTiming lights;
  VehicleParams ego;
  std::uint64_t scene_seed = 1;  // building layout: fixed per town so a town always looks alike
};

// 15 for town2 and CARLA's Town02, else 20.
int default_vehicle_count(const std::string& town);

}  // namespace e2e::world
