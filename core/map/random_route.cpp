#include "core/map/random_route.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "core/base/error.hpp"
#include "core/base/seeded_random.hpp"
#include "core/map/route_moves.hpp"

namespace e2e::map {

Route random_route(const RoadNetwork& network, std::uint64_t seed, double min_length_m) {
  require(std::isfinite(min_length_m) && min_length_m > 0,
          "random route: min_length_m must be a positive number of metres");
  const std::vector<LaneId>& main = network.connectivity().main;
  const std::unordered_set<LaneId> in_main(main.begin(), main.end());
  std::vector<LaneId> starts;
  for (LaneId lane : main) {
    if (network.lane(lane).junction < 0) starts.push_back(lane);
  }
  std::sort(starts.begin(), starts.end());
  require(!starts.empty(), "random route: " + network.source_name() +
                               " has no connected drivable lane outside junctions");
  SeededRandom random(seed);
  LaneId current = starts[random.index(starts.size())];
  const double length = network.lane(current).length;
  std::vector<RouteSegment> segments{{current, random.uniform(0.0, 0.5) * length, length}};
  double total = segments.back().end - segments.back().begin;
  while (total < min_length_m) {
    std::vector<RouteMove> moves = moves_from(network, current);
    std::erase_if(moves, [&](const RouteMove& m) { return !in_main.count(m.exit); });
    // The lane graph's largest component always goes on; a move stays in it.
    if (moves.empty()) fail(ErrorCode::kInternal, "random route: a connected lane has no exit");
    std::vector<Hlc> offered;
    for (const RouteMove& m : moves) {
      if (std::find(offered.begin(), offered.end(), m.command) == offered.end()) {
        offered.push_back(m.command);
      }
    }
    std::sort(offered.begin(), offered.end());
    const Hlc command = offered[random.index(offered.size())];
    std::erase_if(moves, [&](const RouteMove& m) { return m.command != command; });
    const RouteMove& move = moves[random.index(moves.size())];
    for (LaneId lane : move.through) {
      segments.push_back({lane, 0.0, network.lane(lane).length});
      total += network.lane(lane).length;
    }
    current = move.exit;
    segments.push_back({current, 0.0, network.lane(current).length});
    total += network.lane(current).length;
  }
  return Route(network, std::move(segments));
}

}  // namespace e2e::map
