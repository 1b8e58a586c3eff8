#pragma once
// Seeded random routes for data collection.
#include <cstdint>

#include "core/map/road_network.hpp"
#include "core/map/route.hpp"

namespace e2e::map {

// Starts part-way along a random lane outside junctions (of the largest strongly connected part
// of the lane graph, so that the route can always go on), then at each junction picks a command
// at random among those the junction offers (left, right, straight with equal chance, so that the
// recorded commands come out balanced) and a lane path for it, until the route is at least
// min_length_m long; it ends at the exit of a lane outside junctions. Same network and seed, same
// route. Error(kInvalidArg) for a non-positive length or a network without such lanes.
Route random_route(const RoadNetwork& network, std::uint64_t seed, double min_length_m);

}  // namespace e2e::map
