#pragma once
// The road network derived from an OpenDRIVE document: sampled lane geometry, the directed lane
// graph, lane marks and curbs, localisation of poses, speed limits, traffic lights with their stop
// lines grouped per junction, junction outlines, statistics and connectivity.
//
// Conventions (all derived from the file; nothing about a particular town is built in):
// - A lane segment ("lane") is one lane of one lane section of one road. Lanes have dense ids
//   0..lanes().size()-1 and are oriented in their driving direction under right-hand traffic:
//   OpenDRIVE lanes with negative ids run along +s, positive ids against it. Non-drivable lanes
//   (sidewalks, shoulders, ...) follow the same rule so that every lane has an entry and an exit.
// - "left"/"right" always mean left/right of the lane's driving direction; lateral offsets are
//   positive to the left of the driving direction.
// - dist is the distance along a lane's centre line from its entry, in [0, length].
// - Indices: road i is document().roads[i], junction j is document().junctions[j] and
// junctions()[j].
//
// Speed limits. A speed sign rules from where it stands, in the driving direction of the lanes it
// applies to, and onward along the lane graph (through junctions) until the next sign: every point
// takes the nearest sign upstream by driving distance (ties: the lower limit). Where no sign lies
// upstream, the road type's speed at that s applies; otherwise kDefaultSpeedLimitKmh.
// Speed signs are objects named "Speed_<kmh>" (CARLA) and signals of type "274" with a positive
// value in their unit. A signal applies by its orientation ('+': lanes running along +s, '-':
// against, otherwise both) and validity. An object applies to the drivable lanes on its side of the
// centre lane (t below the lane offset: the right lanes, above: the left lanes); CARLA's files give
// objects the orientation the sign faces rather than the traffic it rules, so the side is what is
// reliable. An object on the centre line applies by orientation as a signal does.
//
// Traffic lights are dynamic signals of type "1000001". The lanes a light governs come from its
// placements: every <signalReference> to it and, when it has none, its own <signal>. A placement
// selects lanes of its road by validity (when any validity names a lane other than 0) or by
// orientation as for speed signs. A selected lane inside a junction governs the drivable lanes that
// enter it from outside the junction; a selected lane outside junctions governs itself if its exit
// enters a junction. The stop line of an incoming lane lies across its exit. A light belongs to the
// junction whose <controller> entries name a controller that controls it; otherwise to the junction
// its incoming lanes enter. Lights of one controller form a phase; a junction's phases are ordered
// by the junction controllers' sequence (lights without a controller get a phase each).
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/map/odr_model.hpp"
#include "core/map/opendrive_loader.hpp"

namespace e2e::map {

using LaneId = std::int32_t;
inline constexpr LaneId kNoLane = -1;
// Applies where neither a sign nor the road type says anything (CARLA's towns are urban).
inline constexpr double kDefaultSpeedLimitKmh = 30.0;
// Off every lane, locate() reports the nearest lane whose border is within this distance.
inline constexpr double kLocateRadiusM = 10.0;
// locate_3d counts a lane as the query's level when its surface is at most this far above or
// below the query's z (a car's ground point is on its surface; decks are metres apart).
inline constexpr double kSameLevelM = 2.0;

struct Point2 {
  double x = 0, y = 0;
};

// A point of a road's reference line.
struct RefPoint {
  double x = 0, y = 0, hdg = 0, curvature = 0;
};

// A cross-section of a lane, seen in its driving direction.
struct LanePoint {
  double s = 0;     // road s
  double dist = 0;  // along the lane's centre line from its entry
  Point2 center, left, right;
  double heading = 0;  // of the driving direction at the centre
  double width = 0;
  // Heights of the surface at the centre and the two borders, and the grade of the driving
  // direction (dz per metre, + uphill); all 0 on a flat network.
  double z = 0, z_left = 0, z_right = 0, grade = 0;
};

// Where a speed limit starts along a lane; it holds until the next zone or the lane's exit.
struct SpeedZone {
  double dist = 0;
  double kmh = kDefaultSpeedLimitKmh;
  int sign = -1;  // index into speed_signs(), -1 when from the road type or the default
};

struct Lane {
  LaneId id = kNoLane;
  int road = -1;     // index into document().roads
  int section = -1;  // index into that road's sections
  int odr_id = 0;    // OpenDRIVE lane id
  odr::LaneType type = odr::LaneType::kNone;
  bool drivable = false;          // driving, entry, exit and ramp lanes
  bool forward = true;            // drives along +s
  int junction = -1;              // index into junctions(), -1 outside junctions
  double s_begin = 0, s_end = 0;  // road s range of its section
  double length = 0;              // of the centre line in the driving direction
  std::vector<LaneId> successors, predecessors;
  // The adjacent lanes of the same section (any type), and whether each runs the same way.
  LaneId left = kNoLane, right = kNoLane;
  bool left_same_direction = false, right_same_direction = false;
  // From entry to exit, at most 0.5 m apart, denser on tight curves, and at every break of
  // geometry, width or lane offset; first at dist 0, last at dist length.
  std::vector<LanePoint> samples;
  std::vector<SpeedZone> speed;  // first at dist 0; meaningful for drivable lanes
};

// A lane mark as a polyline along the outer border of a lane (odr_lane 0: the centre line).
struct MarkLine {
  std::vector<Point2> points;
  std::vector<double> z;  // height of each point; empty on a road without relief (all 0)
  odr::MarkType type = odr::MarkType::kNone;
  odr::MarkColor color = odr::MarkColor::kStandard;
  double width = 0;
  int road = -1, section = -1, odr_lane = 0;
};

// The road-side edge of a sidewalk lane (where the kerb stands), entry to exit.
struct CurbLine {
  std::vector<Point2> points;
  LaneId sidewalk = kNoLane;
};

struct SpeedSign {
  std::string_view id;  // the signal's or object's id in the file
  int road = -1;
  double s = 0, t = 0;
  Point2 position;
  double kmh = 0;
  bool is_object = false;     // a CARLA "Speed_<kmh>" object, else a type-274 signal
  std::vector<LaneId> lanes;  // lanes it rules, from the point where it stands
  int source_line = 0;
};

struct StopLine {
  LaneId lane = kNoLane;  // the incoming lane, stopping at its exit
  Point2 left, right;     // endpoints, on the lane's borders
  Point2 center;
  double heading = 0;  // of the lane at the line
};

struct TrafficLight {
  std::string_view id;  // the signal's id in the file
  int road = -1;
  double s = 0, t = 0;
  Point2 position;
  double heading = 0;                // reference line heading plus the signal's hOffset
  int junction = -1;                 // index into junctions(), -1 if it governs no junction entry
  std::string_view controller;       // id of the controller that controls it, empty if none
  std::vector<LaneId> incoming;      // lanes it stops, outside the junction
  std::vector<StopLine> stop_lines;  // one per incoming lane, same order
  int source_line = 0;
};

struct JunctionInfo {
  std::string_view id;
  std::vector<LaneId> lanes;     // drivable lanes inside it
  std::vector<LaneId> incoming;  // drivable lanes outside whose exit enters it
  std::vector<LaneId> outgoing;  // drivable lanes outside whose entry leaves it
  Point2 center;
  std::vector<Point2> outline;           // convex hull of all its lanes, counter-clockwise
  std::vector<int> lights;               // indices into traffic_lights()
  std::vector<std::vector<int>> phases;  // lights grouped per controller, in sequence order
};

struct Location {
  LaneId lane = kNoLane;     // kNoLane: no lane within kLocateRadiusM
  std::string_view road_id;  // as in the file
  int road = -1;
  int odr_lane = 0;          // OpenDRIVE lane id
  double s = 0;              // road s
  double dist = 0;           // along the lane from its entry
  double offset = 0;         // from the lane centre, + to the left of the driving direction
  double heading_error = 0;  // yaw minus lane heading, in [-pi, pi]; 0 when no yaw given
  double width = 0;          // of the lane there
  bool on_lane = false;      // inside the lane's borders (else the nearest lane)
  double z = 0;              // the lane surface's height there (0 on a flat network)
  bool in_junction = false;
  int junction = -1;
  double speed_limit_kmh = 0;
};

enum class LaneSet { kDrivable, kAll };

struct Bounds {
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;
};

struct NetworkStats {
  int roads = 0, junctions = 0;
  int driving_lanes = 0;     // drivable lane segments
  double lane_length_m = 0;  // centre-line length of drivable lanes, junction lanes included
  int traffic_lights = 0;    // dynamic traffic-light signals
  int speed_signs = 0;       // speed-limit signals and objects
  Bounds bounds;             // of every lane border
};

// Strongly-connected components of the drivable lane graph.
struct Connectivity {
  int components = 0;
  std::vector<LaneId> main;          // the largest component
  std::vector<LaneId> outside_main;  // every drivable lane not in it
};

class RoadNetwork {
 public:
  // Checks the document (check_document) and derives everything; Error(kFormat) on an
  // inconsistent document. `source_name` prefixes error messages. `warnings` are what the loader
  // repaired in the document (parse_opendrive), kept for warnings().
  explicit RoadNetwork(odr::Document doc, const std::string& source_name = "document",
                       std::vector<std::string> warnings = {});
  // load_opendrive_file + construction.
  static RoadNetwork load(const std::string& path, const LoadOptions& options = {});

  const odr::Document& document() const;
  const std::string& source_name() const;
  // What the loader repaired in the file, one line each ("<file>:<line>: <fault>; <what was
  // done>"); empty for a file without such faults and for documents built in code.
  const std::vector<std::string>& warnings() const;

  // Roads and junctions by their id in the file; -1 when there is none.
  int road_index(std::string_view id) const;
  int junction_index(std::string_view id) const;

  const std::vector<Lane>& lanes() const;
  const Lane& lane(LaneId id) const;
  // The lane segment of a road's OpenDRIVE lane at road s (clamped to the road); kNoLane if none.
  LaneId find_lane(int road, int odr_lane, double s) const;

  // Exact evaluation of the reference line and lanes at any s (clamped to the road).
  RefPoint reference_at(int road, double s) const;
  double lane_offset_at(int road, double s) const;
  LanePoint lane_point_at_s(LaneId lane, double s) const;
  // From the samples (linear between them): the cross-section at a distance along the lane.
  LanePoint lane_point(LaneId lane, double dist) const;
  double road_s(LaneId lane, double dist) const;
  double dist_at_s(LaneId lane, double s) const;
  // The lane's area as a closed polygon: left border entry to exit, right border back.
  std::vector<Point2> lane_outline(LaneId lane) const;

  const std::vector<MarkLine>& marks() const;
  const std::vector<CurbLine>& curbs() const;

  // Localises a pose through a uniform grid over the sampled lanes. With yaw, overlapping lanes
  // (junctions) are told apart by heading: the lane whose heading is closest to yaw wins.
  Location locate(double x, double y, double yaw, LaneSet set = LaneSet::kDrivable) const;
  Location locate(double x, double y, LaneSet set = LaneSet::kDrivable) const;
  // In 3D: where lanes overlap in x, y at different heights (a bridge over a road), only lanes
  // within kSameLevelM of z count as containing the point, and the nearest lane off every lane
  // is nearest in 3D. On a flat network it answers as locate(x, y, yaw, set).
  Location locate_3d(double x, double y, double z, double yaw,
                     LaneSet set = LaneSet::kDrivable) const;
  // Without a yaw: among the lanes at the query's level, the one the point is most central in.
  Location locate_3d(double x, double y, double z, LaneSet set) const;
  // True when some road has a non-zero <elevation> or <superelevation>: only such a network
  // takes the 3D paths of the world (road surface mesh, heights of vehicles).
  bool has_relief() const;
  // The junction whose outline contains the point, -1 if none.
  int junction_at(double x, double y) const;

  double speed_limit_kmh(LaneId lane, double dist) const;
  const std::vector<SpeedSign>& speed_signs() const;
  const std::vector<TrafficLight>& traffic_lights() const;
  const std::vector<JunctionInfo>& junctions() const;

  const NetworkStats& stats() const;
  const Connectivity& connectivity() const;

  struct Data;  // the derived state, defined in road_network_data.hpp for the builders

 private:
  // Shared and immutable: copies are cheap and string_views stay valid while any copy lives.
  std::shared_ptr<const Data> data_;
};

}  // namespace e2e::map
