#pragma once
// The objects behind the opaque map handles. Routes and followers hold the network by value:
// RoadNetwork shares its immutable data, so a route keeps its map alive after e2e_map_destroy.
#include <memory>

#include "core/map/road_network.hpp"
#include "core/map/route.hpp"
#include "core/map/route_follower.hpp"

struct e2e_map {
  e2e::map::RoadNetwork network;
};

struct e2e_route {
  e2e::map::Route route;
};

struct e2e_route_follower {
  e2e::map::RouteFollower follower;
};
