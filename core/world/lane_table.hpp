#pragma once
// Per-lane facts the traffic and the autopilot need every step, computed once per network so the
// hot loop only indexes arrays: length, the successors traffic may take (drivable lanes of the
// main strongly-connected component, so that a vehicle can drive forever), the comfortable speed
// through curves, whether a lane is a junction lane and which junction lanes leave the same
// incoming lane ("siblings", which overlap near their start).
#include <vector>

#include "core/map/road_network.hpp"
#include "core/world/junction_conflicts.hpp"

namespace e2e::world {

// Lateral acceleration drivers accept in urban turns.
inline constexpr double kComfortLateralAccel = 2.0;

struct LaneFacts {
  double length = 0;
  bool drivable = false;
  bool in_junction = false;
  bool in_main = false;               // in the main strongly-connected component
  bool spawnable = false;             // traffic may start here: main component, outside junctions
  double curve_speed = 1e9;           // m/s: sqrt(comfortable lateral accel / largest curvature)
  std::vector<map::LaneId> next;      // successors traffic may take
  std::vector<map::LaneId> siblings;  // junction lanes with the same entry, not itself
};

class LaneTable {
 public:
  LaneTable(const map::RoadNetwork& network, const JunctionConflicts& conflicts);
  const LaneFacts& operator[](map::LaneId lane) const { return facts_[lane]; }
  const std::vector<map::LaneId>& spawn_lanes() const { return spawn_; }

 private:
  std::vector<LaneFacts> facts_;
  std::vector<map::LaneId> spawn_;
};

}  // namespace e2e::world
