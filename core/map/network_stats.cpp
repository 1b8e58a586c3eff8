// build_stats: the figures `e2e map info` reports.
#include <algorithm>
#include <limits>

#include "core/map/road_network_data.hpp"

namespace e2e::map {

void build_stats(RoadNetwork::Data& d) {
  NetworkStats& st = d.stats;
  st.roads = static_cast<int>(d.doc.roads.size());
  st.junctions = static_cast<int>(d.doc.junctions.size());
  st.traffic_lights = static_cast<int>(d.lights.size());
  st.speed_signs = static_cast<int>(d.speed_signs.size());
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Bounds b{kInf, kInf, -kInf, -kInf};
  for (const Lane& lane : d.lanes) {
    if (lane.drivable) {
      ++st.driving_lanes;
      st.lane_length_m += lane.length;
    }
    for (const LanePoint& p : lane.samples)
      for (const Point2& q : {p.left, p.right}) {
        b.min_x = std::min(b.min_x, q.x);
        b.min_y = std::min(b.min_y, q.y);
        b.max_x = std::max(b.max_x, q.x);
        b.max_y = std::max(b.max_y, q.y);
      }
  }
  if (d.lanes.empty()) b = Bounds{};
  st.bounds = b;
}

}  // namespace e2e::map
