#pragma once
// RoadNetwork's derived state, shared by the builders (one file per part) and the accessors.
// It is built in place and never moved: string_views point into `doc`.
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/map/lane_locator.hpp"
#include "core/map/reference_line.hpp"
#include "core/map/road_network.hpp"

namespace e2e::map {

// The lanes of one lane section get consecutive ids: the right lanes from -n to -1, then the
// left lanes from 1 to m.
struct SectionLanes {
  LaneId base = 0;
  int right = 0, left = 0;
  LaneId find(int odr_id) const {
    if (odr_id < 0 && odr_id >= -right) return base + right + odr_id;
    if (odr_id > 0 && odr_id <= left) return base + right + odr_id - 1;
    return kNoLane;
  }
};

struct RoadNetwork::Data {
  Data() = default;
  Data(const Data&) = delete;
  Data& operator=(const Data&) = delete;

  odr::Document doc;
  std::string source_name;
  std::vector<std::string> warnings;
  std::unordered_map<std::string_view, int> road_by_id, junction_by_id;
  std::vector<ReferenceLine> ref_lines;             // per road
  std::vector<std::vector<SectionLanes>> sections;  // per road, per section
  std::vector<Lane> lanes;
  LaneLocator drivable_locator, all_locator;
  std::vector<MarkLine> marks;
  std::vector<CurbLine> curbs;
  std::vector<SpeedSign> speed_signs;
  std::vector<TrafficLight> lights;
  std::vector<JunctionInfo> junctions;
  bool has_relief = false;  // some road has non-zero elevation or superelevation
  NetworkStats stats;
  Connectivity connectivity;
};

// The builders, in the order the constructor runs them; each reads what the earlier ones made.
void build_lanes(RoadNetwork::Data& d);           // lanes, samples, neighbours (lane_graph.cpp)
void link_lanes(RoadNetwork::Data& d);            // successors/predecessors (lane_links.cpp)
void build_junctions(RoadNetwork::Data& d);       // junction_map.cpp
void build_speed_limits(RoadNetwork::Data& d);    // speed_limits.cpp
void build_traffic_lights(RoadNetwork::Data& d);  // traffic_light_map.cpp
void build_marks(RoadNetwork::Data& d);           // lane_marks.cpp
void build_stats(RoadNetwork::Data& d);           // network_stats.cpp
void build_connectivity(RoadNetwork::Data& d);    // lane_connectivity.cpp

// The junction whose outline contains the point, -1 if none (junction_map.cpp).
int junction_containing(const RoadNetwork::Data& d, double x, double y);

// Lanes of a road's section at s (clamped to the road).
std::size_t section_of(const RoadNetwork::Data& d, int road, double s);
// Road s interpolated from a lane's samples at a distance along it, and back.
double lane_s_at(const Lane& lane, double dist);
double lane_dist_at(const Lane& lane, double s);

}  // namespace e2e::map
