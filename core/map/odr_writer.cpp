#include "core/map/odr_writer.hpp"

#include <pugixml.hpp>

#include <charconv>
#include <sstream>

#include "core/base/atomic_file.hpp"

namespace e2e::map {
namespace {

using pugi::xml_node;

// Lane types and mark colours the model keeps for vendor values the standard lacks have no
// OpenDRIVE name of their own; they are written as the standard's neutral value.
const char* lane_type_name(odr::LaneType type) {
  switch (type) {
    case odr::LaneType::kNone:
      return "none";
    case odr::LaneType::kDriving:
      return "driving";
    case odr::LaneType::kSidewalk:
      return "sidewalk";
    case odr::LaneType::kShoulder:
      return "shoulder";
    case odr::LaneType::kParking:
      return "parking";
    case odr::LaneType::kBorder:
      return "border";
    case odr::LaneType::kBiking:
      return "biking";
    case odr::LaneType::kRestricted:
      return "restricted";
    case odr::LaneType::kMedian:
      return "median";
    case odr::LaneType::kStop:
      return "stop";
    case odr::LaneType::kCurb:
      return "curb";
    case odr::LaneType::kEntry:
      return "entry";
    case odr::LaneType::kExit:
      return "exit";
    case odr::LaneType::kOnRamp:
      return "onRamp";
    case odr::LaneType::kOffRamp:
      return "offRamp";
    case odr::LaneType::kConnectingRamp:
      return "connectingRamp";
    case odr::LaneType::kBidirectional:
      return "bidirectional";
    case odr::LaneType::kSpecial:
      return "special1";
    case odr::LaneType::kOther:
      return "none";
  }
  return "none";
}

const char* mark_type_name(odr::MarkType type) {
  switch (type) {
    case odr::MarkType::kNone:
      return "none";
    case odr::MarkType::kSolid:
      return "solid";
    case odr::MarkType::kBroken:
      return "broken";
    case odr::MarkType::kSolidSolid:
      return "solid solid";
    case odr::MarkType::kSolidBroken:
      return "solid broken";
    case odr::MarkType::kBrokenSolid:
      return "broken solid";
    case odr::MarkType::kBrokenBroken:
      return "broken broken";
    case odr::MarkType::kBottsDots:
      return "botts dots";
    case odr::MarkType::kGrass:
      return "grass";
    case odr::MarkType::kCurb:
      return "curb";
    case odr::MarkType::kCustom:
      return "custom";
    case odr::MarkType::kEdge:
      return "edge";
  }
  return "none";
}

const char* mark_color_name(odr::MarkColor color) {
  switch (color) {
    case odr::MarkColor::kStandard:
      return "standard";
    case odr::MarkColor::kWhite:
      return "white";
    case odr::MarkColor::kYellow:
      return "yellow";
    case odr::MarkColor::kBlue:
      return "blue";
    case odr::MarkColor::kGreen:
      return "green";
    case odr::MarkColor::kRed:
      return "red";
    case odr::MarkColor::kOrange:
      return "orange";
    case odr::MarkColor::kOther:
      return "standard";
  }
  return "standard";
}

const char* contact_name(odr::ContactPoint contact) {
  return contact == odr::ContactPoint::kEnd ? "end" : "start";
}

const char* orientation_name(char orientation) {
  if (orientation == '+') return "+";
  if (orientation == '-') return "-";
  return "none";
}

// The shortest decimal text that parses back to exactly `value`.
std::string number(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

void set(xml_node node, const char* name, double value) {
  node.append_attribute(name).set_value(number(value).c_str());
}

void set(xml_node node, const char* name, const std::string& value) {
  node.append_attribute(name).set_value(value.c_str());
}

void set(xml_node node, const char* name, const char* value) {
  node.append_attribute(name).set_value(value);
}

void set(xml_node node, const char* name, long long value) {
  node.append_attribute(name).set_value(std::to_string(value).c_str());
}

void set_poly(xml_node node, const odr::Poly3& p, const char* a = "a", const char* b = "b",
              const char* c = "c", const char* d = "d") {
  set(node, a, p.a);
  set(node, b, p.b);
  set(node, c, p.c);
  set(node, d, p.d);
}

void write_header(xml_node root, const odr::Header& h) {
  xml_node n = root.append_child("header");
  set(n, "revMajor", static_cast<long long>(h.rev_major));
  set(n, "revMinor", static_cast<long long>(h.rev_minor));
  set(n, "name", h.name);
  set(n, "version", h.version);
  set(n, "date", h.date);
  set(n, "north", h.north);
  set(n, "south", h.south);
  set(n, "east", h.east);
  set(n, "west", h.west);
  set(n, "vendor", h.vendor);
}

void write_road_link(xml_node parent, const char* tag, const odr::Link& link) {
  if (!link.present) return;
  xml_node n = parent.append_child(tag);
  set(n, "elementType", link.type == odr::ElementType::kJunction ? "junction" : "road");
  set(n, "elementId", link.id);
  if (link.type == odr::ElementType::kRoad) set(n, "contactPoint", contact_name(link.contact));
}

void write_geometry(xml_node plan_view, const odr::Geometry& g) {
  xml_node n = plan_view.append_child("geometry");
  set(n, "s", g.s);
  set(n, "x", g.x);
  set(n, "y", g.y);
  set(n, "hdg", g.hdg);
  set(n, "length", g.length);
  switch (g.kind) {
    case odr::GeometryKind::kLine:
      n.append_child("line");
      break;
    case odr::GeometryKind::kArc:
      set(n.append_child("arc"), "curvature", g.curvature);
      break;
    case odr::GeometryKind::kSpiral: {
      xml_node spiral = n.append_child("spiral");
      set(spiral, "curvStart", g.curv_start);
      set(spiral, "curvEnd", g.curv_end);
      break;
    }
    case odr::GeometryKind::kPoly3:
      set_poly(n.append_child("poly3"), g.poly3);
      break;
    case odr::GeometryKind::kParamPoly3: {
      xml_node p = n.append_child("paramPoly3");
      set_poly(p, g.u, "aU", "bU", "cU", "dU");
      set_poly(p, g.v, "aV", "bV", "cV", "dV");
      set(p, "pRange", g.p_range_normalized ? "normalized" : "arcLength");
      break;
    }
  }
}

void write_lane(xml_node side, const odr::Lane& lane) {
  xml_node n = side.append_child("lane");
  set(n, "id", static_cast<long long>(lane.id));
  set(n, "type", lane_type_name(lane.type));
  set(n, "level", lane.level ? "true" : "false");
  if (lane.has_predecessor || lane.has_successor) {
    xml_node link = n.append_child("link");
    if (lane.has_predecessor) {
      set(link.append_child("predecessor"), "id", static_cast<long long>(lane.predecessor));
    }
    if (lane.has_successor) {
      set(link.append_child("successor"), "id", static_cast<long long>(lane.successor));
    }
  }
  for (const odr::LaneWidth& w : lane.widths) {
    xml_node width = n.append_child("width");
    set(width, "sOffset", w.s_offset);
    set_poly(width, w.poly);
  }
  for (const odr::RoadMark& m : lane.marks) {
    xml_node mark = n.append_child("roadMark");
    set(mark, "sOffset", m.s_offset);
    set(mark, "type", mark_type_name(m.type));
    set(mark, "weight", "standard");
    set(mark, "color", mark_color_name(m.color));
    set(mark, "width", m.width);
  }
}

void write_section(xml_node lanes, const odr::LaneSection& section) {
  xml_node n = lanes.append_child("laneSection");
  set(n, "s", section.s);
  if (section.single_side) set(n, "singleSide", "true");
  // OpenDRIVE lists the left lanes from the outermost inward, the right ones from the centre out.
  if (!section.left.empty()) {
    xml_node left = n.append_child("left");
    for (auto it = section.left.rbegin(); it != section.left.rend(); ++it) write_lane(left, *it);
  }
  write_lane(n.append_child("center"), section.center);
  if (!section.right.empty()) {
    xml_node right = n.append_child("right");
    for (const odr::Lane& lane : section.right) write_lane(right, lane);
  }
}

void write_validity(xml_node n, const std::vector<odr::LaneValidity>& validity) {
  for (const odr::LaneValidity& v : validity) {
    xml_node child = n.append_child("validity");
    set(child, "fromLane", static_cast<long long>(v.from_lane));
    set(child, "toLane", static_cast<long long>(v.to_lane));
  }
}

void write_signal(xml_node signals, const odr::Signal& sig) {
  xml_node n = signals.append_child("signal");
  set(n, "s", sig.s);
  set(n, "t", sig.t);
  set(n, "id", sig.id);
  set(n, "name", sig.name);
  set(n, "dynamic", sig.dynamic ? "yes" : "no");
  set(n, "orientation", orientation_name(sig.orientation));
  set(n, "zOffset", sig.z_offset);
  set(n, "country", sig.country);
  set(n, "type", sig.type);
  set(n, "subtype", sig.subtype);
  set(n, "value", sig.value);
  if (!sig.unit.empty()) set(n, "unit", sig.unit);
  set(n, "height", sig.height);
  set(n, "width", sig.width);
  set(n, "text", sig.text);
  set(n, "hOffset", sig.h_offset);
  write_validity(n, sig.validity);
}

void write_signal_reference(xml_node signals, const odr::SignalReference& ref) {
  xml_node n = signals.append_child("signalReference");
  set(n, "s", ref.s);
  set(n, "t", ref.t);
  set(n, "id", ref.id);
  set(n, "orientation", orientation_name(ref.orientation));
  write_validity(n, ref.validity);
}

void write_object(xml_node objects, const odr::Object& obj) {
  xml_node n = objects.append_child("object");
  set(n, "type", obj.type);
  set(n, "name", obj.name);
  set(n, "id", obj.id);
  set(n, "s", obj.s);
  set(n, "t", obj.t);
  set(n, "zOffset", obj.z_offset);
  set(n, "orientation", orientation_name(obj.orientation));
  set(n, "length", obj.length);
  set(n, "width", obj.width);
  set(n, "radius", obj.radius);
  set(n, "height", obj.height);
  set(n, "hdg", obj.hdg);
}

// Only a road that has the records gets the element, so a flat town exports as before.
void write_profile(xml_node road, const char* profile, const char* element,
                   const std::vector<odr::ProfileRecord>& records) {
  if (records.empty()) return;
  xml_node p = road.append_child(profile);
  for (const odr::ProfileRecord& r : records) {
    xml_node e = p.append_child(element);
    set(e, "s", r.s);
    set_poly(e, r.poly);
  }
}

void write_road(xml_node root, const odr::Road& road) {
  xml_node n = root.append_child("road");
  set(n, "name", road.name);
  set(n, "length", road.length);
  set(n, "id", road.id);
  set(n, "junction", road.junction);
  if (road.predecessor.present || road.successor.present) {
    xml_node link = n.append_child("link");
    write_road_link(link, "predecessor", road.predecessor);
    write_road_link(link, "successor", road.successor);
  }
  for (const odr::RoadType& t : road.types) {
    xml_node type = n.append_child("type");
    set(type, "s", t.s);
    set(type, "type", t.type);
    if (t.has_speed) {
      xml_node speed = type.append_child("speed");
      set(speed, "max", t.max_speed_mps);
      set(speed, "unit", "m/s");
    }
  }
  xml_node plan_view = n.append_child("planView");
  for (const odr::Geometry& g : road.plan_view) write_geometry(plan_view, g);
  write_profile(n, "elevationProfile", "elevation", road.elevation);
  write_profile(n, "lateralProfile", "superelevation", road.superelevation);
  xml_node lanes = n.append_child("lanes");
  for (const odr::LaneOffset& o : road.lane_offsets) {
    xml_node offset = lanes.append_child("laneOffset");
    set(offset, "s", o.s);
    set_poly(offset, o.poly);
  }
  for (const odr::LaneSection& section : road.sections) write_section(lanes, section);
  if (!road.objects.empty()) {
    xml_node objects = n.append_child("objects");
    for (const odr::Object& obj : road.objects) write_object(objects, obj);
  }
  if (!road.signals.empty() || !road.signal_references.empty()) {
    xml_node signals = n.append_child("signals");
    for (const odr::Signal& sig : road.signals) write_signal(signals, sig);
    for (const odr::SignalReference& ref : road.signal_references) {
      write_signal_reference(signals, ref);
    }
  }
}

void write_junction(xml_node root, const odr::Junction& junction) {
  xml_node n = root.append_child("junction");
  set(n, "id", junction.id);
  set(n, "name", junction.name);
  for (const odr::Connection& c : junction.connections) {
    xml_node connection = n.append_child("connection");
    set(connection, "id", c.id);
    set(connection, "incomingRoad", c.incoming_road);
    set(connection, "connectingRoad", c.connecting_road);
    set(connection, "contactPoint", contact_name(c.contact));
    for (const odr::LaneLink& l : c.lane_links) {
      xml_node link = connection.append_child("laneLink");
      set(link, "from", static_cast<long long>(l.from));
      set(link, "to", static_cast<long long>(l.to));
    }
  }
  for (const odr::JunctionController& c : junction.controllers) {
    xml_node controller = n.append_child("controller");
    set(controller, "id", c.id);
    set(controller, "type", c.type);
    set(controller, "sequence", static_cast<long long>(c.sequence));
  }
}

void write_controller(xml_node root, const odr::Controller& controller) {
  xml_node n = root.append_child("controller");
  set(n, "name", controller.name);
  set(n, "id", controller.id);
  set(n, "sequence", static_cast<long long>(controller.sequence));
  for (const odr::Control& c : controller.controls) {
    xml_node control = n.append_child("control");
    set(control, "signalId", c.signal_id);
    set(control, "type", c.type);
  }
}

}  // namespace

std::string write_opendrive(const odr::Document& document) {
  pugi::xml_document dom;
  xml_node declaration = dom.append_child(pugi::node_declaration);
  set(declaration, "version", "1.0");
  set(declaration, "encoding", "UTF-8");
  xml_node root = dom.append_child("OpenDRIVE");
  write_header(root, document.header);
  for (const odr::Road& road : document.roads) write_road(root, road);
  for (const odr::Controller& controller : document.controllers) write_controller(root, controller);
  for (const odr::Junction& junction : document.junctions) write_junction(root, junction);
  std::ostringstream out;
  dom.save(out, "  ", pugi::format_default, pugi::encoding_utf8);
  return out.str();
}

void write_opendrive_file(const odr::Document& document, const std::string& path) {
  write_file_atomic(path, write_opendrive(document));
}

}  // namespace e2e::map
