#pragma once
// The ways a route can go on from the exit of a lane outside junctions: through the junction ahead
// (one move per path of junction lanes to a lane outside it), or straight into the next lane when
// no junction lies between. Random and default routes are built from these moves.
#include <vector>

#include "core/map/high_level_command.hpp"
#include "core/map/road_network.hpp"

namespace e2e::map {

struct RouteMove {
  std::vector<LaneId> through;  // junction lanes, in order (empty when no junction lies ahead)
  LaneId exit = kNoLane;        // the lane outside junctions it ends on
  bool is_maneuver = false;     // passes a junction
  Hlc command = Hlc::kFollowLane;
  double turn_rad = 0;
  double length = 0;  // of the junction lanes
};

// Moves from the exit of `lane`, ordered by exit lane id then path, so that callers that pick
// among them stay deterministic. Only drivable lanes are used.
std::vector<RouteMove> moves_from(const RoadNetwork& network, LaneId lane);

// The heading change from the entry of the first lane to the exit of the last, + left: what
// Route uses to classify a junction pass.
double heading_change(const RoadNetwork& network, const std::vector<LaneId>& lanes);

}  // namespace e2e::map
