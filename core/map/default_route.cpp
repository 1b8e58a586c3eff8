#include "core/map/default_route.hpp"

#include <algorithm>
#include <array>
#include <unordered_set>

#include "core/base/error.hpp"
#include "core/map/route_moves.hpp"
#include "core/map/route_planner.hpp"

namespace e2e::map {
namespace {

// Enough junctions to cover any town several times; a walk that has not found a varied loop by
// then will not.
constexpr int kMaxMoves = 400;

struct Coverage {
  double length = 0;
  int maneuvers = 0;
  std::array<int, 4> per_command{};  // indexed by Hlc

  bool enough() const {
    return length >= kDefaultRouteMinLengthM && maneuvers >= kDefaultRouteMinManeuvers &&
           per_command[static_cast<int>(Hlc::kLeft)] > 0 &&
           per_command[static_cast<int>(Hlc::kRight)] > 0 &&
           per_command[static_cast<int>(Hlc::kStraight)] > 0;
  }
};

LaneId longest_lane_outside_junctions(const RoadNetwork& network, const std::vector<LaneId>& main) {
  LaneId best = kNoLane;
  for (LaneId lane : main) {
    const Lane& l = network.lane(lane);
    if (l.junction >= 0) continue;
    if (best == kNoLane || l.length > network.lane(best).length ||
        (l.length == network.lane(best).length && lane < best)) {
      best = lane;
    }
  }
  return best;
}

}  // namespace

Route default_route(const RoadNetwork& network) {
  const std::string no_loop = "default route: " + network.source_name() +
                              " has no loop of 1 km with left, right and straight manoeuvres";
  const std::vector<LaneId>& main = network.connectivity().main;
  const std::unordered_set<LaneId> in_main(main.begin(), main.end());
  const LaneId start = longest_lane_outside_junctions(network, main);
  if (start == kNoLane) fail(ErrorCode::kInvalidArg, no_loop);

  const double start_length = network.lane(start).length;
  const double begin = 0.5 * start_length;
  std::vector<RouteSegment> segments{{start, begin, start_length}};
  Coverage coverage;
  coverage.length = start_length - begin;
  std::unordered_set<LaneId> driven{start};
  LaneId current = start;
  for (int step = 0; !coverage.enough(); ++step) {
    if (step == kMaxMoves) fail(ErrorCode::kInvalidArg, no_loop);
    std::vector<RouteMove> moves = moves_from(network, current);
    std::erase_if(moves, [&](const RouteMove& m) { return !in_main.count(m.exit); });
    if (moves.empty()) fail(ErrorCode::kInvalidArg, no_loop);
    const auto score = [&](const RouteMove& m) {
      int s = driven.count(m.exit) ? 0 : 1000;
      if (m.is_maneuver) {
        const int given = coverage.per_command[static_cast<int>(m.command)];
        if (given == 0) s += 100;
        s -= given;
      }
      return s;
    };
    // max_element keeps the first of equals: the lowest exit lane id.
    const RouteMove move = *std::max_element(
        moves.begin(), moves.end(),
        [&](const RouteMove& a, const RouteMove& b) { return score(a) < score(b); });
    for (LaneId lane : move.through) segments.push_back({lane, 0.0, network.lane(lane).length});
    segments.push_back({move.exit, 0.0, network.lane(move.exit).length});
    coverage.length += move.length + network.lane(move.exit).length;
    if (move.is_maneuver) {
      ++coverage.maneuvers;
      ++coverage.per_command[static_cast<int>(move.command)];
    }
    driven.insert(move.exit);
    current = move.exit;
  }
  for (LaneId lane : shortest_lane_path(network, current, start)) {
    segments.push_back({lane, 0.0, network.lane(lane).length});
  }
  segments.push_back({start, 0.0, begin});
  return Route(network, std::move(segments));
}

}  // namespace e2e::map
