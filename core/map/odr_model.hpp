#pragma once
// The road network as OpenDRIVE describes it: a plain description of what the file says, with
// nothing derived. The loader fills it from XML, the town generator builds it from a seed, the
// writer turns it back into XML, and RoadNetwork derives everything else (lane graph, sampled
// geometry, localisation, speed limits, light groups) from it. Units: metres, radians, seconds.
#include <cstdint>
#include <string>
#include <vector>

namespace e2e::map::odr {

// a + b*ds + c*ds^2 + d*ds^3, with ds measured from the record's own start.
struct Poly3 {
  double a = 0, b = 0, c = 0, d = 0;
  double value(double ds) const { return a + ds * (b + ds * (c + ds * d)); }
  double slope(double ds) const { return b + ds * (2 * c + ds * 3 * d); }
};

enum class GeometryKind { kLine, kArc, kSpiral, kPoly3, kParamPoly3 };

struct Geometry {
  double s = 0, x = 0, y = 0, hdg = 0, length = 0;
  GeometryKind kind = GeometryKind::kLine;
  double curvature = 0;                 // arc
  double curv_start = 0, curv_end = 0;  // spiral
  Poly3 poly3;                          // poly3: v(u) in the local frame
  Poly3 u, v;                           // paramPoly3: u(p), v(p)
  bool p_range_normalized = true;       // paramPoly3: p in [0,1] (else p in [0,length])
  int source_line = 0;                  // line in the file it came from (0: not from a file)
};

enum class LaneType {
  kNone,
  kDriving,
  kSidewalk,
  kShoulder,
  kParking,
  kBorder,
  kBiking,
  kRestricted,
  kMedian,
  kStop,
  kCurb,
  kEntry,
  kExit,
  kOnRamp,
  kOffRamp,
  kConnectingRamp,
  kBidirectional,
  kSpecial,
  kOther
};

enum class MarkType {
  kNone,
  kSolid,
  kBroken,
  kSolidSolid,
  kSolidBroken,
  kBrokenSolid,
  kBrokenBroken,
  kBottsDots,
  kGrass,
  kCurb,
  kCustom,
  kEdge
};

enum class MarkColor { kStandard, kWhite, kYellow, kBlue, kGreen, kRed, kOrange, kOther };

struct RoadMark {
  double s_offset = 0;  // from the lane section's start
  MarkType type = MarkType::kNone;
  MarkColor color = MarkColor::kStandard;
  double width = 0.15;
};

struct LaneWidth {
  double s_offset = 0;  // from the lane section's start
  Poly3 poly;
};

struct Lane {
  int id = 0;  // OpenDRIVE numbering: >0 left of the reference line, <0 right, 0 centre
  LaneType type = LaneType::kNone;
  bool level = false;
  bool has_predecessor = false, has_successor = false;
  int predecessor = 0, successor = 0;  // lane ids in the linked section/road
  std::vector<LaneWidth> widths;       // empty for the centre lane
  std::vector<RoadMark> marks;
  int source_line = 0;
};

struct LaneSection {
  double s = 0;
  bool single_side = false;
  std::vector<Lane> left;   // ids 1, 2, ... (ordered outward)
  Lane center;              // id 0, carries the centre mark
  std::vector<Lane> right;  // ids -1, -2, ... (ordered outward)
  int source_line = 0;
};

struct LaneOffset {
  double s = 0;
  Poly3 poly;
};

// <elevationProfile><elevation>: the reference line's height; <lateralProfile><superelevation>:
// the roll of the road about its reference line (radians, + falling to the right). Both hold from
// their s to the next record's.
struct ProfileRecord {
  double s = 0;
  Poly3 poly;
  int source_line = 0;
};

enum class ElementType { kRoad, kJunction };
enum class ContactPoint { kNone, kStart, kEnd };

struct Link {
  bool present = false;
  ElementType type = ElementType::kRoad;
  std::string id;
  ContactPoint contact = ContactPoint::kNone;  // kNone for junction links
  int source_line = 0;
};

struct RoadType {
  double s = 0;
  std::string type;  // "town", "rural", "motorway", ...
  bool has_speed = false;
  double max_speed_mps = 0;  // converted from the file's unit
};

struct LaneValidity {
  int from_lane = 0, to_lane = 0;
};

struct Signal {
  std::string id, name, type, subtype, country, unit, text;
  double s = 0, t = 0, z_offset = 0, h_offset = 0, height = 0, width = 0;
  double value = 0;        // e.g. the speed of a speed-limit sign, in `unit`
  bool dynamic = false;    // traffic lights are dynamic
  char orientation = '+';  // '+': valid in the road's s direction, '-': against, 'n': both
  std::vector<LaneValidity> validity;
  int source_line = 0;
};

// A road that refers to a signal placed on another road (OpenDRIVE <signalReference>).
struct SignalReference {
  std::string id;
  double s = 0, t = 0;
  char orientation = '+';
  std::vector<LaneValidity> validity;
  int source_line = 0;
};

struct Object {
  std::string id, name, type;
  double s = 0, t = 0, z_offset = 0, hdg = 0, height = 0, width = 0, length = 0, radius = 0;
  char orientation = 'n';
  int source_line = 0;
};

struct Road {
  std::string id, name;
  double length = 0;
  std::string junction = "-1";  // id of the junction this road belongs to, "-1" for none
  Link predecessor, successor;
  std::vector<RoadType> types;
  std::vector<Geometry> plan_view;
  std::vector<LaneOffset> lane_offsets;
  std::vector<ProfileRecord> elevation, superelevation;
  std::vector<LaneSection> sections;
  std::vector<Signal> signals;
  std::vector<SignalReference> signal_references;
  std::vector<Object> objects;
  int source_line = 0;
};

struct LaneLink {
  int from = 0, to = 0;
  int source_line = 0;
};

struct Connection {
  std::string id, incoming_road, connecting_road;
  ContactPoint contact = ContactPoint::kStart;
  std::vector<LaneLink> lane_links;
  int source_line = 0;
};

struct JunctionController {
  std::string id, type;
  std::uint32_t sequence = 0;
  int source_line = 0;
};

struct Junction {
  std::string id, name;
  std::vector<Connection> connections;
  std::vector<JunctionController> controllers;
  int source_line = 0;
};

struct Control {
  std::string signal_id, type;
  int source_line = 0;
};

struct Controller {
  std::string id, name;
  std::uint32_t sequence = 0;
  std::vector<Control> controls;
  int source_line = 0;
};

struct Header {
  int rev_major = 1, rev_minor = 4;
  std::string name, version, date, vendor;
  double north = 0, south = 0, east = 0, west = 0;
};

struct Document {
  Header header;
  std::vector<Road> roads;
  std::vector<Junction> junctions;
  std::vector<Controller> controllers;
};

}  // namespace e2e::map::odr
