#include "core/map/route_moves.hpp"

#include <algorithm>
#include <functional>

namespace e2e::map {
namespace {

// A junction has few lanes in a row; this bounds the search on malformed graphs with cycles
// inside a junction.
constexpr std::size_t kMaxJunctionLanes = 16;

}  // namespace

double heading_change(const RoadNetwork& network, const std::vector<LaneId>& lanes) {
  const LanePoint in = network.lane_point(lanes.front(), 0);
  const LanePoint out = network.lane_point(lanes.back(), network.lane(lanes.back()).length);
  return wrap_angle(out.heading - in.heading);
}

std::vector<RouteMove> moves_from(const RoadNetwork& network, LaneId lane) {
  std::vector<RouteMove> moves;
  std::vector<LaneId> path;
  const std::function<void(LaneId)> extend = [&](LaneId current) {
    for (LaneId next : network.lane(current).successors) {
      const Lane& n = network.lane(next);
      if (!n.drivable) continue;
      if (n.junction < 0) {
        RouteMove move;
        move.through = path;
        move.exit = next;
        if (!path.empty()) {
          move.is_maneuver = true;
          move.turn_rad = heading_change(network, path);
          move.command = classify_turn(move.turn_rad);
          for (LaneId l : path) move.length += network.lane(l).length;
        }
        moves.push_back(std::move(move));
      } else if (path.size() < kMaxJunctionLanes &&
                 std::find(path.begin(), path.end(), next) == path.end()) {
        path.push_back(next);
        extend(next);
        path.pop_back();
      }
    }
  };
  extend(lane);
  std::sort(moves.begin(), moves.end(), [](const RouteMove& a, const RouteMove& b) {
    if (a.exit != b.exit) return a.exit < b.exit;
    return a.through < b.through;
  });
  return moves;
}

}  // namespace e2e::map
