#include "core/world/lane_table.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace e2e::world {

namespace {

// Largest curvature along a lane, from heading changes over at least 2 m so sampling noise does
// not count as a bend.
double max_curvature(const map::Lane& lane) {
  double best = 0;
  std::size_t j = 0;
  for (std::size_t i = 0; i < lane.samples.size(); ++i) {
    while (j < lane.samples.size() && lane.samples[j].dist - lane.samples[i].dist < 2.0) ++j;
    if (j >= lane.samples.size()) break;
    const double dh = std::abs(
        std::remainder(lane.samples[j].heading - lane.samples[i].heading, 2 * std::numbers::pi));
    best = std::max(best, dh / (lane.samples[j].dist - lane.samples[i].dist));
  }
  return best;
}

}  // namespace

LaneTable::LaneTable(const map::RoadNetwork& network, const JunctionConflicts& conflicts)
    : facts_(network.lanes().size()) {
  for (map::LaneId id : network.connectivity().main) facts_[id].in_main = true;
  for (const map::Lane& lane : network.lanes()) {
    LaneFacts& f = facts_[lane.id];
    f.length = lane.length;
    f.drivable = lane.drivable;
    f.in_junction = lane.junction >= 0;
    const double k = max_curvature(lane);
    if (k > 1e-4) f.curve_speed = std::sqrt(kComfortLateralAccel / k);
  }
  for (const map::Lane& lane : network.lanes()) {
    LaneFacts& f = facts_[lane.id];
    if (!f.in_main) continue;
    for (map::LaneId s : lane.successors) {
      if (facts_[s].in_main && facts_[s].drivable) f.next.push_back(s);
    }
    f.spawnable = !f.in_junction && !f.next.empty() && lane.length > 12.0;
    if (f.spawnable) spawn_.push_back(lane.id);
    if (f.in_junction && conflicts.entry(lane.id) != map::kNoLane) {
      for (map::LaneId other : network.lanes()[conflicts.entry(lane.id)].successors) {
        if (other != lane.id && facts_[other].in_junction) f.siblings.push_back(other);
      }
    }
  }
}

}  // namespace e2e::world
