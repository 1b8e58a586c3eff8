#pragma once
// The evaluation route of a town, found from the lane graph alone (nothing per map is built in).
#include "core/map/road_network.hpp"
#include "core/map/route.hpp"

namespace e2e::map {

inline constexpr double kDefaultRouteMinLengthM = 1000.0;
inline constexpr int kDefaultRouteMinManeuvers = 6;

// A loop of at least kDefaultRouteMinLengthM with at least kDefaultRouteMinManeuvers junction
// manoeuvres, among them left, right and straight at least once. It starts and ends half-way
// along the longest lane outside junctions (of the largest strongly connected part of the lane
// graph; ties: the lowest lane id). From there it goes junction by junction, preferring a lane it
// has not driven yet, then a command it has not given yet, then the command given least, then the
// lowest lane id; once long and varied enough it returns to the start by the shortest path. The
// same network always gives the same route. Error(kInvalidArg) when the network has no such loop.
Route default_route(const RoadNetwork& network);

}  // namespace e2e::map
