#include "core/map/opendrive_loader.hpp"

#include <pugixml.hpp>

#include <algorithm>
#include <cstring>
#include <filesystem>

#include "core/base/error.hpp"
#include "core/base/file_read.hpp"
#include "core/map/xml_fields.hpp"

namespace e2e::map {
namespace {

using pugi::xml_node;

// Lane types the standard does not list (vendor extensions) read as kOther: they are still lanes
// with a width, only not ones the engine drives or walks on.
odr::LaneType lane_type_of(std::string_view s) {
  struct Entry {
    const char* name;
    odr::LaneType type;
  };
  static constexpr Entry kTypes[] = {
      {"none", odr::LaneType::kNone},
      {"driving", odr::LaneType::kDriving},
      {"sidewalk", odr::LaneType::kSidewalk},
      {"walking", odr::LaneType::kSidewalk},
      {"shoulder", odr::LaneType::kShoulder},
      {"parking", odr::LaneType::kParking},
      {"border", odr::LaneType::kBorder},
      {"biking", odr::LaneType::kBiking},
      {"restricted", odr::LaneType::kRestricted},
      {"median", odr::LaneType::kMedian},
      {"stop", odr::LaneType::kStop},
      {"curb", odr::LaneType::kCurb},
      {"entry", odr::LaneType::kEntry},
      {"exit", odr::LaneType::kExit},
      {"onRamp", odr::LaneType::kOnRamp},
      {"offRamp", odr::LaneType::kOffRamp},
      {"connectingRamp", odr::LaneType::kConnectingRamp},
      {"bidirectional", odr::LaneType::kBidirectional},
      {"special1", odr::LaneType::kSpecial},
      {"special2", odr::LaneType::kSpecial},
      {"special3", odr::LaneType::kSpecial},
  };
  for (const Entry& e : kTypes)
    if (s == e.name) return e.type;
  return odr::LaneType::kOther;
}

// Unknown mark types read as kCustom and unknown colours as kOther: a mark that is drawn in
// some way the engine does not know.
odr::MarkType mark_type_of(std::string_view s) {
  struct Entry {
    const char* name;
    odr::MarkType type;
  };
  static constexpr Entry kTypes[] = {
      {"none", odr::MarkType::kNone},
      {"solid", odr::MarkType::kSolid},
      {"broken", odr::MarkType::kBroken},
      {"solid solid", odr::MarkType::kSolidSolid},
      {"solid broken", odr::MarkType::kSolidBroken},
      {"broken solid", odr::MarkType::kBrokenSolid},
      {"broken broken", odr::MarkType::kBrokenBroken},
      {"botts dots", odr::MarkType::kBottsDots},
      {"grass", odr::MarkType::kGrass},
      {"curb", odr::MarkType::kCurb},
      {"custom", odr::MarkType::kCustom},
      {"edge", odr::MarkType::kEdge},
  };
  for (const Entry& e : kTypes)
    if (s == e.name) return e.type;
  return odr::MarkType::kCustom;
}

odr::MarkColor mark_color_of(std::string_view s) {
  struct Entry {
    const char* name;
    odr::MarkColor color;
  };
  static constexpr Entry kColors[] = {
      {"standard", odr::MarkColor::kStandard}, {"white", odr::MarkColor::kWhite},
      {"yellow", odr::MarkColor::kYellow},     {"blue", odr::MarkColor::kBlue},
      {"green", odr::MarkColor::kGreen},       {"red", odr::MarkColor::kRed},
      {"orange", odr::MarkColor::kOrange},
  };
  for (const Entry& e : kColors)
    if (s == e.name) return e.color;
  return odr::MarkColor::kOther;
}

class Loader {
 public:
  Loader(std::string_view xml, const std::string& source_name) : xml_(xml), f_(xml, source_name) {}

  odr::Document run() {
    pugi::xml_document dom;
    pugi::xml_parse_result result =
        dom.load_buffer(xml_.data(), xml_.size(), pugi::parse_default, pugi::encoding_utf8);
    if (!result)
      e2e::fail(ErrorCode::kFormat, f_.source_name() + ":" +
                                        std::to_string(f_.line_at(result.offset)) +
                                        ": not valid XML: " + result.description());
    xml_node root = dom.document_element();
    if (!root) e2e::fail(ErrorCode::kFormat, f_.source_name() + ":1: no root element");
    if (std::strcmp(root.name(), "OpenDRIVE") != 0)
      f_.fail(root, "is the root element; an OpenDRIVE file has <OpenDRIVE>");

    odr::Document doc;
    if (xml_node header = root.child("header")) doc.header = read_header(header);
    for (xml_node road : root.children("road")) doc.roads.push_back(read_road(road));
    for (xml_node junction : root.children("junction"))
      doc.junctions.push_back(read_junction(junction));
    for (xml_node controller : root.children("controller"))
      doc.controllers.push_back(read_controller(controller));
    return doc;
  }

 private:
  odr::Header read_header(const xml_node& n) const {
    odr::Header h;
    h.rev_major = n.attribute("revMajor") ? f_.integer(n, "revMajor") : h.rev_major;
    h.rev_minor = n.attribute("revMinor") ? f_.integer(n, "revMinor") : h.rev_minor;
    h.name = f_.text_or(n, "name", "");
    h.version = f_.text_or(n, "version", "");
    h.date = f_.text_or(n, "date", "");
    h.vendor = f_.text_or(n, "vendor", "");
    h.north = f_.number_or(n, "north", 0);
    h.south = f_.number_or(n, "south", 0);
    h.east = f_.number_or(n, "east", 0);
    h.west = f_.number_or(n, "west", 0);
    return h;
  }

  odr::Poly3 read_poly(const xml_node& n, const char* a, const char* b, const char* c,
                       const char* d) const {
    return {f_.number(n, a), f_.number(n, b), f_.number(n, c), f_.number(n, d)};
  }

  odr::ProfileRecord read_profile(const xml_node& n) const {
    return {f_.number(n, "s"), read_poly(n, "a", "b", "c", "d"), f_.line_of(n)};
  }

  // A bad number in a height record says which road it belongs to: profiles carry no ids.
  void read_profiles(const xml_node& n, odr::Road& road) const {
    try {
      if (xml_node profile = n.child("elevationProfile"))
        for (xml_node e : profile.children("elevation")) road.elevation.push_back(read_profile(e));
      if (xml_node profile = n.child("lateralProfile"))
        for (xml_node e : profile.children("superelevation"))
          road.superelevation.push_back(read_profile(e));
    } catch (const Error& e) {
      fail(e.code(), std::string(e.what()) + " (in road \"" + road.id.substr(0, 40) + "\")");
    }
  }

  odr::ContactPoint read_contact(const xml_node& n) const {
    std::string s = f_.text(n, "contactPoint");
    if (s == "start") return odr::ContactPoint::kStart;
    if (s == "end") return odr::ContactPoint::kEnd;
    f_.fail(n, "attribute 'contactPoint' is neither start nor end: \"" + s.substr(0, 40) + "\"");
  }

  char read_orientation(const xml_node& n, char fallback) const {
    if (!n.attribute("orientation")) return fallback;
    std::string s = f_.text(n, "orientation");
    if (s == "+") return '+';
    if (s == "-") return '-';
    if (s == "none") return 'n';
    f_.fail(n, "attribute 'orientation' is not +, - or none: \"" + s.substr(0, 40) + "\"");
  }

  odr::Link read_road_link(const xml_node& n) const {
    odr::Link link;
    link.present = true;
    link.source_line = f_.line_of(n);
    std::string type = f_.text(n, "elementType");
    link.id = f_.text(n, "elementId");
    if (type == "road") {
      link.type = odr::ElementType::kRoad;
      link.contact = read_contact(n);
    } else if (type == "junction") {
      link.type = odr::ElementType::kJunction;
    } else {
      f_.fail(n, "attribute 'elementType' is neither road nor junction: \"" + type.substr(0, 40) +
                     "\"");
    }
    return link;
  }

  // A speed in the file's unit, in m/s; OpenDRIVE's "no limit" and "undefined" mean none.
  bool read_speed(const xml_node& n, double* mps) const {
    std::string max = f_.text(n, "max");
    if (max == "no limit" || max == "undefined") return false;
    double value = f_.number(n, "max");
    std::string unit = f_.text_or(n, "unit", "m/s");
    if (unit == "m/s") {
      *mps = value;
    } else if (unit == "km/h") {
      *mps = value / 3.6;
    } else if (unit == "mph") {
      *mps = value * 0.44704;
    } else {
      f_.fail(n, "attribute 'unit' is not a speed unit (m/s, km/h, mph): \"" + unit.substr(0, 40) +
                     "\"");
    }
    if (*mps <= 0) f_.fail(n, "attribute 'max' is not a positive speed");
    return true;
  }

  odr::Geometry read_geometry(const xml_node& n) const {
    odr::Geometry g;
    g.source_line = f_.line_of(n);
    g.s = f_.number(n, "s");
    g.x = f_.number(n, "x");
    g.y = f_.number(n, "y");
    g.hdg = f_.number(n, "hdg");
    g.length = f_.number(n, "length");
    xml_node shape = n.first_child();
    while (shape && shape.type() != pugi::node_element) shape = shape.next_sibling();
    if (!shape) f_.fail(n, "has no shape (line, arc, spiral, poly3 or paramPoly3)");
    std::string_view kind = shape.name();
    if (kind == "line") {
      g.kind = odr::GeometryKind::kLine;
    } else if (kind == "arc") {
      g.kind = odr::GeometryKind::kArc;
      g.curvature = f_.number(shape, "curvature");
    } else if (kind == "spiral") {
      g.kind = odr::GeometryKind::kSpiral;
      g.curv_start = f_.number(shape, "curvStart");
      g.curv_end = f_.number(shape, "curvEnd");
    } else if (kind == "poly3") {
      g.kind = odr::GeometryKind::kPoly3;
      g.poly3 = read_poly(shape, "a", "b", "c", "d");
    } else if (kind == "paramPoly3") {
      g.kind = odr::GeometryKind::kParamPoly3;
      g.u = read_poly(shape, "aU", "bU", "cU", "dU");
      g.v = read_poly(shape, "aV", "bV", "cV", "dV");
      std::string range = f_.text_or(shape, "pRange", "normalized");
      if (range == "normalized") {
        g.p_range_normalized = true;
      } else if (range == "arcLength") {
        g.p_range_normalized = false;
      } else {
        f_.fail(shape, "attribute 'pRange' is neither normalized nor arcLength: \"" +
                           range.substr(0, 40) + "\"");
      }
    } else {
      f_.fail(shape, "is not a geometry shape (line, arc, spiral, poly3 or paramPoly3)");
    }
    return g;
  }

  odr::Lane read_lane(const xml_node& n) const {
    odr::Lane lane;
    lane.source_line = f_.line_of(n);
    lane.id = f_.integer(n, "id");
    lane.type = lane_type_of(f_.text(n, "type"));
    lane.level = f_.flag_or(n, "level", false);
    if (xml_node link = n.child("link")) {
      if (xml_node p = link.child("predecessor")) {
        lane.has_predecessor = true;
        lane.predecessor = f_.integer(p, "id");
      }
      if (xml_node s = link.child("successor")) {
        lane.has_successor = true;
        lane.successor = f_.integer(s, "id");
      }
    }
    for (xml_node w : n.children("width")) {
      odr::LaneWidth width;
      width.s_offset = f_.number(w, "sOffset");
      width.poly = read_poly(w, "a", "b", "c", "d");
      lane.widths.push_back(width);
    }
    for (xml_node m : n.children("roadMark")) {
      odr::RoadMark mark;
      mark.s_offset = f_.number(m, "sOffset");
      mark.type = mark_type_of(f_.text(m, "type"));
      mark.color = mark_color_of(f_.text_or(m, "color", "standard"));
      mark.width = f_.number_or(m, "width", mark.width);
      lane.marks.push_back(mark);
    }
    return lane;
  }

  std::vector<odr::Lane> read_side(const xml_node& side) const {
    std::vector<odr::Lane> lanes;
    for (xml_node lane : side.children("lane")) lanes.push_back(read_lane(lane));
    // The model keeps lanes ordered outward from the centre.
    std::stable_sort(lanes.begin(), lanes.end(), [](const odr::Lane& a, const odr::Lane& b) {
      return std::abs(static_cast<long>(a.id)) < std::abs(static_cast<long>(b.id));
    });
    return lanes;
  }

  odr::LaneSection read_section(const xml_node& n) const {
    odr::LaneSection sec;
    sec.source_line = f_.line_of(n);
    sec.s = f_.number(n, "s");
    sec.single_side = f_.flag_or(n, "singleSide", false);
    if (xml_node left = n.child("left")) sec.left = read_side(left);
    if (xml_node right = n.child("right")) sec.right = read_side(right);
    if (xml_node center = n.child("center")) {
      if (xml_node lane = center.child("lane")) sec.center = read_lane(lane);
    }
    return sec;
  }

  std::vector<odr::LaneValidity> read_validity(const xml_node& n) const {
    std::vector<odr::LaneValidity> out;
    for (xml_node v : n.children("validity"))
      out.push_back({f_.integer(v, "fromLane"), f_.integer(v, "toLane")});
    return out;
  }

  odr::Signal read_signal(const xml_node& n) const {
    odr::Signal sig;
    sig.source_line = f_.line_of(n);
    sig.id = f_.text(n, "id");
    sig.s = f_.number(n, "s");
    sig.t = f_.number(n, "t");
    sig.name = f_.text_or(n, "name", "");
    sig.type = f_.text_or(n, "type", "");
    sig.subtype = f_.text_or(n, "subtype", "");
    sig.country = f_.text_or(n, "country", "");
    sig.unit = f_.text_or(n, "unit", "");
    sig.text = f_.text_or(n, "text", "");
    sig.z_offset = f_.number_or(n, "zOffset", 0);
    sig.h_offset = f_.number_or(n, "hOffset", 0);
    sig.height = f_.number_or(n, "height", 0);
    sig.width = f_.number_or(n, "width", 0);
    sig.value = f_.number_or(n, "value", 0);
    sig.dynamic = f_.flag_or(n, "dynamic", false);
    sig.orientation = read_orientation(n, '+');
    sig.validity = read_validity(n);
    return sig;
  }

  odr::SignalReference read_signal_reference(const xml_node& n) const {
    odr::SignalReference ref;
    ref.source_line = f_.line_of(n);
    ref.id = f_.text(n, "id");
    ref.s = f_.number(n, "s");
    ref.t = f_.number(n, "t");
    ref.orientation = read_orientation(n, '+');
    ref.validity = read_validity(n);
    return ref;
  }

  odr::Object read_object(const xml_node& n) const {
    odr::Object obj;
    obj.source_line = f_.line_of(n);
    obj.id = f_.text(n, "id");
    obj.s = f_.number(n, "s");
    obj.t = f_.number(n, "t");
    obj.name = f_.text_or(n, "name", "");
    obj.type = f_.text_or(n, "type", "");
    obj.z_offset = f_.number_or(n, "zOffset", 0);
    obj.hdg = f_.number_or(n, "hdg", 0);
    obj.height = f_.number_or(n, "height", 0);
    obj.width = f_.number_or(n, "width", 0);
    obj.length = f_.number_or(n, "length", 0);
    obj.radius = f_.number_or(n, "radius", 0);
    obj.orientation = read_orientation(n, 'n');
    return obj;
  }

  odr::Road read_road(const xml_node& n) const {
    odr::Road road;
    road.source_line = f_.line_of(n);
    road.id = f_.text(n, "id");
    road.name = f_.text_or(n, "name", "");
    road.length = f_.number(n, "length");
    road.junction = f_.text_or(n, "junction", "-1");
    if (xml_node link = n.child("link")) {
      if (xml_node p = link.child("predecessor")) road.predecessor = read_road_link(p);
      if (xml_node s = link.child("successor")) road.successor = read_road_link(s);
    }
    for (xml_node t : n.children("type")) {
      odr::RoadType type;
      type.s = f_.number(t, "s");
      type.type = f_.text(t, "type");
      if (xml_node speed = t.child("speed"))
        type.has_speed = read_speed(speed, &type.max_speed_mps);
      road.types.push_back(type);
    }
    if (xml_node plan = n.child("planView"))
      for (xml_node g : plan.children("geometry")) road.plan_view.push_back(read_geometry(g));
    read_profiles(n, road);
    if (xml_node lanes = n.child("lanes")) {
      for (xml_node o : lanes.children("laneOffset"))
        road.lane_offsets.push_back({f_.number(o, "s"), read_poly(o, "a", "b", "c", "d")});
      for (xml_node sec : lanes.children("laneSection")) road.sections.push_back(read_section(sec));
    }
    if (xml_node signals = n.child("signals")) {
      for (xml_node s : signals.children("signal")) road.signals.push_back(read_signal(s));
      for (xml_node r : signals.children("signalReference"))
        road.signal_references.push_back(read_signal_reference(r));
    }
    if (xml_node objects = n.child("objects"))
      for (xml_node o : objects.children("object")) road.objects.push_back(read_object(o));
    return road;
  }

  odr::Junction read_junction(const xml_node& n) const {
    odr::Junction j;
    j.source_line = f_.line_of(n);
    j.id = f_.text(n, "id");
    j.name = f_.text_or(n, "name", "");
    for (xml_node c : n.children("connection")) {
      odr::Connection conn;
      conn.source_line = f_.line_of(c);
      conn.id = f_.text_or(c, "id", "");
      conn.incoming_road = f_.text(c, "incomingRoad");
      conn.connecting_road = f_.text(c, "connectingRoad");
      conn.contact = read_contact(c);
      for (xml_node l : c.children("laneLink"))
        conn.lane_links.push_back({f_.integer(l, "from"), f_.integer(l, "to"), f_.line_of(l)});
      j.connections.push_back(conn);
    }
    for (xml_node c : n.children("controller"))
      j.controllers.push_back({f_.text(c, "id"), f_.text_or(c, "type", ""),
                               f_.count_or(c, "sequence", 0), f_.line_of(c)});
    return j;
  }

  odr::Controller read_controller(const xml_node& n) const {
    odr::Controller c;
    c.source_line = f_.line_of(n);
    c.id = f_.text(n, "id");
    c.name = f_.text_or(n, "name", "");
    c.sequence = f_.count_or(n, "sequence", 0);
    for (xml_node k : n.children("control"))
      c.controls.push_back({f_.text(k, "signalId"), f_.text_or(k, "type", ""), f_.line_of(k)});
    return c;
  }

  std::string_view xml_;
  XmlFields f_;
};

}  // namespace

odr::Document parse_opendrive(std::string_view xml, const std::string& source_name,
                              const LoadOptions& options, std::vector<std::string>* warnings) {
  odr::Document doc = Loader(xml, source_name).run();
  if (options.strict) {
    check_document(doc, source_name);
    return doc;
  }
  std::vector<ToleratedFault> faults;
  check_document(doc, source_name, &faults);
  if (faults.empty()) return doc;
  std::vector<std::string> repaired = repair_document(doc, faults, source_name);
  // A repair must not let anything past the checks: the mended document passes them all.
  check_document(doc, source_name);
  if (warnings) warnings->insert(warnings->end(), repaired.begin(), repaired.end());
  return doc;
}

odr::Document load_opendrive_file(const std::string& path, const LoadOptions& options,
                                  std::vector<std::string>* warnings) {
  std::string text = read_file(path);
  return parse_opendrive(text, std::filesystem::path(path).filename().string(), options, warnings);
}

}  // namespace e2e::map
