#include "core/map/route_planner.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <string>

#include "core/base/error.hpp"

namespace e2e::map {
namespace {

void check_lane(const RoadNetwork& network, LaneId lane, const char* what) {
  require(lane >= 0 && static_cast<std::size_t>(lane) < network.lanes().size(),
          std::string("route ") + what + " lane " + std::to_string(lane) + " does not exist");
  require(network.lane(lane).drivable,
          std::string("route ") + what + " lane " + std::to_string(lane) + " is not drivable");
}

Location locate_or_fail(const RoadNetwork& network, double x, double y, const double* yaw,
                        const char* what) {
  const Location loc = yaw ? network.locate(x, y, *yaw) : network.locate(x, y);
  if (loc.lane == kNoLane) {
    fail(ErrorCode::kInvalidArg, std::string("route ") + what + " (" + std::to_string(x) + ", " +
                                     std::to_string(y) + ") is not within " +
                                     std::to_string(kLocateRadiusM) + " m of a driving lane");
  }
  return loc;
}

}  // namespace

std::vector<LaneId> shortest_lane_path(const RoadNetwork& network, LaneId from, LaneId to) {
  check_lane(network, from, "start");
  check_lane(network, to, "goal");
  const auto& lanes = network.lanes();
  // cost[l]: driving distance from the exit of `from` to the entry of l.
  std::vector<double> cost(lanes.size(), std::numeric_limits<double>::infinity());
  std::vector<LaneId> parent(lanes.size(), kNoLane);
  using Item = std::pair<double, LaneId>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  for (LaneId next : lanes[static_cast<std::size_t>(from)].successors) {
    if (!lanes[static_cast<std::size_t>(next)].drivable) continue;
    cost[static_cast<std::size_t>(next)] = 0;
    open.push({0.0, next});
  }
  while (!open.empty()) {
    const auto [c, lane] = open.top();
    open.pop();
    if (c > cost[static_cast<std::size_t>(lane)]) continue;
    if (lane == to) break;
    const Lane& l = lanes[static_cast<std::size_t>(lane)];
    for (LaneId next : l.successors) {
      if (!lanes[static_cast<std::size_t>(next)].drivable) continue;
      const double through = c + l.length;
      if (through < cost[static_cast<std::size_t>(next)]) {
        cost[static_cast<std::size_t>(next)] = through;
        parent[static_cast<std::size_t>(next)] = lane;
        open.push({through, next});
      }
    }
  }
  if (!(cost[static_cast<std::size_t>(to)] < std::numeric_limits<double>::infinity())) {
    fail(ErrorCode::kInvalidArg, "no route from lane " + std::to_string(from) + " to lane " +
                                     std::to_string(to) + ": it cannot be reached");
  }
  std::vector<LaneId> path;
  for (LaneId l = parent[static_cast<std::size_t>(to)]; l != kNoLane;
       l = parent[static_cast<std::size_t>(l)]) {
    path.push_back(l);
  }
  std::reverse(path.begin(), path.end());
  return path;
}

Route plan_route(const RoadNetwork& network, LaneId from, double from_dist, LaneId to,
                 double to_dist) {
  check_lane(network, from, "start");
  check_lane(network, to, "goal");
  const double from_length = network.lane(from).length;
  from_dist = std::clamp(from_dist, 0.0, from_length);
  to_dist = std::clamp(to_dist, 0.0, network.lane(to).length);
  if (from == to && to_dist > from_dist) return Route(network, {{from, from_dist, to_dist}});
  std::vector<RouteSegment> segments{{from, from_dist, from_length}};
  for (LaneId lane : shortest_lane_path(network, from, to)) {
    segments.push_back({lane, 0.0, network.lane(lane).length});
  }
  segments.push_back({to, 0.0, to_dist});
  return Route(network, std::move(segments));
}

Route plan_route(const RoadNetwork& network, double x0, double y0, double yaw0, double x1,
                 double y1) {
  const Location start = locate_or_fail(network, x0, y0, &yaw0, "start");
  const Location goal = locate_or_fail(network, x1, y1, nullptr, "goal");
  return plan_route(network, start.lane, start.dist, goal.lane, goal.dist);
}

}  // namespace e2e::map
