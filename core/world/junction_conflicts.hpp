#pragma once
// Which paths through a junction may not be used at the same time: two junction lanes conflict
// when their centre lines cross or come closer than two car widths, or when they merge into the
// same lane, unless they leave the same incoming lane (then the vehicles on them are in one queue
// and car following keeps them apart) or follow one another. Precomputed once per network.
#include <vector>

#include "core/map/road_network.hpp"

namespace e2e::world {

class JunctionConflicts {
 public:
  explicit JunctionConflicts(const map::RoadNetwork& network);

  // The junction lanes that conflict with a junction lane (empty for lanes outside junctions).
  const std::vector<map::LaneId>& conflicts(map::LaneId lane) const { return conflicts_[lane]; }
  bool conflict(map::LaneId a, map::LaneId b) const;
  // The incoming lane (outside the junction) a junction lane is entered from, kNoLane if none.
  map::LaneId entry(map::LaneId lane) const { return entry_[lane]; }

 private:
  std::vector<std::vector<map::LaneId>> conflicts_;
  std::vector<map::LaneId> entry_;
};

}  // namespace e2e::world
