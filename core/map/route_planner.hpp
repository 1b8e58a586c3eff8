#pragma once
// Shortest routes over the drivable lane graph.
#include "core/map/road_network.hpp"
#include "core/map/route.hpp"

namespace e2e::map {

// The shortest route (Dijkstra on lane lengths) from distance `from_dist` along lane `from` to
// `to_dist` along lane `to`, starting and ending part-way along those lanes. When `to` lies ahead
// on the same lane the route is that piece; behind, the route goes round. Error(kInvalidArg) for
// an unknown or non-drivable lane, or when `to` cannot be reached.
Route plan_route(const RoadNetwork& network, LaneId from, double from_dist, LaneId to,
                 double to_dist);

// From a pose (the lane whose heading best matches yaw at that point) to a position. Positions
// farther than kLocateRadiusM from every drivable lane are Error(kInvalidArg).
Route plan_route(const RoadNetwork& network, double x0, double y0, double yaw0, double x1,
                 double y1);

// The shortest path of whole lanes from the exit of `from` to the entry of `to`: the lanes after
// `from` up to the one before `to` (empty when `to` follows `from`). Error(kInvalidArg) when
// there is none.
std::vector<LaneId> shortest_lane_path(const RoadNetwork& network, LaneId from, LaneId to);

}  // namespace e2e::map
