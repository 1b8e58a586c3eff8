#pragma once
// A route: a path over the drivable lane graph, as consecutive pieces of lanes, with its junction
// manoeuvres and a dense centre line for tracking a vehicle along it.
#include <cstddef>
#include <vector>

#include "core/map/high_level_command.hpp"
#include "core/map/road_network.hpp"

namespace e2e::map {

// A piece of one lane, from `begin` to `end` (distances along the lane from its entry).
struct RouteSegment {
  LaneId lane = kNoLane;
  double begin = 0, end = 0;
};

// One pass through a junction. Its command comes from geometry: the heading change from where the
// route enters the junction's lanes to where it leaves them (classify_turn).
struct Maneuver {
  Hlc command = Hlc::kStraight;
  int junction = -1;                                // index into RoadNetwork::junctions()
  double entry_m = 0;                               // route distance where it enters the junction
  double exit_m = 0;                                // ... and where it leaves it
  Point2 entry;                                     // position at the entry
  double turn_rad = 0;                              // heading change, + left
  std::size_t first_segment = 0, last_segment = 0;  // the segments inside the junction
  LaneId exit_lane = kNoLane;  // the lane the route takes after the junction, if any
};

// A point of the route's centre line.
struct RoutePoint {
  Point2 position;
  double heading = 0;
  double distance = 0;  // along the route from its start
};

// The nearest point of the route to a position, and how far off it the position is.
struct RouteProjection {
  double distance = 0;  // along the route
  double lateral = 0;   // + to the left of the route
  double gap = 0;       // straight-line distance to the route
};

class Route {
 public:
  // Error(kInvalidArg) unless the segments form a path: drivable lanes, 0 <= begin <= end <= the
  // lane's length, each lane a successor of the one before, left at its exit and entered at its
  // entry, and a positive total length.
  Route(RoadNetwork network, std::vector<RouteSegment> segments);

  const RoadNetwork& network() const { return network_; }
  const std::vector<RouteSegment>& segments() const { return segments_; }
  double length() const { return length_; }
  // Route distance where segment i begins.
  double segment_start(std::size_t i) const { return starts_[i]; }
  // Complete passes through junctions, in order. A route that starts or ends inside a junction
  // has no manoeuvre for that partial pass.
  const std::vector<Maneuver>& maneuvers() const { return maneuvers_; }
  std::vector<Hlc> commands() const;
  // Ends where it starts (on the same lane at the same distance).
  bool is_loop() const;

  // The centre line at a route distance (clamped to [0, length]).
  RoutePoint point_at(double distance) const;
  RoutePoint start() const { return point_at(0); }
  // Points every `step` metres from the start, and the end.
  std::vector<RoutePoint> polyline(double step) const;
  // The nearest point of the centre line whose route distance lies in [from, to].
  RouteProjection project(double x, double y, double from, double to) const;

 private:
  RoadNetwork network_;
  std::vector<RouteSegment> segments_;
  std::vector<double> starts_;
  double length_ = 0;
  std::vector<Maneuver> maneuvers_;
  std::vector<RoutePoint> track_;  // dense centre line: every lane sample in the route
};

}  // namespace e2e::map
