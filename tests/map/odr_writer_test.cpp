// The OpenDRIVE writer: valid 1.4 structure, every field read back exactly, and the same network
// after a round trip for the built-in towns and CARLA's.
#include <gtest/gtest.h>
#include <pugixml.hpp>

#include <unistd.h>
#include <filesystem>

#include "core/base/error.hpp"
#include "core/base/file_read.hpp"
#include "core/map/odr_writer.hpp"
#include "core/map/opendrive_loader.hpp"
#include "core/map/town_catalog.hpp"
#include "tests/map/towns_test_support.hpp"

namespace e2e::map {
namespace {

// Field by field, source lines aside: the writer loses nothing the model holds.
void expect_same_poly(const odr::Poly3& a, const odr::Poly3& b, const std::string& where) {
  EXPECT_EQ(a.a, b.a) << where;
  EXPECT_EQ(a.b, b.b) << where;
  EXPECT_EQ(a.c, b.c) << where;
  EXPECT_EQ(a.d, b.d) << where;
}

void expect_same_link(const odr::Link& a, const odr::Link& b, const std::string& where) {
  EXPECT_EQ(a.present, b.present) << where;
  if (!a.present) return;
  EXPECT_EQ(a.type, b.type) << where;
  EXPECT_EQ(a.id, b.id) << where;
  EXPECT_EQ(a.contact, b.contact) << where;
}

void expect_same_lane(const odr::Lane& a, const odr::Lane& b, const std::string& where) {
  EXPECT_EQ(a.id, b.id) << where;
  EXPECT_EQ(a.type, b.type) << where;
  EXPECT_EQ(a.level, b.level) << where;
  EXPECT_EQ(a.has_predecessor, b.has_predecessor) << where;
  EXPECT_EQ(a.has_successor, b.has_successor) << where;
  if (a.has_predecessor) {
    EXPECT_EQ(a.predecessor, b.predecessor) << where;
  }
  if (a.has_successor) {
    EXPECT_EQ(a.successor, b.successor) << where;
  }
  ASSERT_EQ(a.widths.size(), b.widths.size()) << where;
  for (std::size_t i = 0; i < a.widths.size(); ++i) {
    EXPECT_EQ(a.widths[i].s_offset, b.widths[i].s_offset) << where;
    expect_same_poly(a.widths[i].poly, b.widths[i].poly, where + " width");
  }
  ASSERT_EQ(a.marks.size(), b.marks.size()) << where;
  for (std::size_t i = 0; i < a.marks.size(); ++i) {
    EXPECT_EQ(a.marks[i].s_offset, b.marks[i].s_offset) << where;
    EXPECT_EQ(a.marks[i].type, b.marks[i].type) << where;
    EXPECT_EQ(a.marks[i].color, b.marks[i].color) << where;
    EXPECT_EQ(a.marks[i].width, b.marks[i].width) << where;
  }
}

void expect_same_validity(const std::vector<odr::LaneValidity>& a,
                          const std::vector<odr::LaneValidity>& b, const std::string& where) {
  ASSERT_EQ(a.size(), b.size()) << where;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].from_lane, b[i].from_lane) << where;
    EXPECT_EQ(a[i].to_lane, b[i].to_lane) << where;
  }
}

void expect_same_road(const odr::Road& a, const odr::Road& b) {
  const std::string where = "road " + a.id;
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.name, b.name) << where;
  EXPECT_EQ(a.length, b.length) << where;
  EXPECT_EQ(a.junction, b.junction) << where;
  expect_same_link(a.predecessor, b.predecessor, where + " predecessor");
  expect_same_link(a.successor, b.successor, where + " successor");
  ASSERT_EQ(a.types.size(), b.types.size()) << where;
  for (std::size_t i = 0; i < a.types.size(); ++i) {
    EXPECT_EQ(a.types[i].s, b.types[i].s) << where;
    EXPECT_EQ(a.types[i].type, b.types[i].type) << where;
    EXPECT_EQ(a.types[i].has_speed, b.types[i].has_speed) << where;
    EXPECT_EQ(a.types[i].max_speed_mps, b.types[i].max_speed_mps) << where;
  }
  ASSERT_EQ(a.plan_view.size(), b.plan_view.size()) << where;
  for (std::size_t i = 0; i < a.plan_view.size(); ++i) {
    const odr::Geometry &g = a.plan_view[i], &h = b.plan_view[i];
    EXPECT_EQ(g.kind, h.kind) << where;
    EXPECT_EQ(g.s, h.s) << where;
    EXPECT_EQ(g.x, h.x) << where;
    EXPECT_EQ(g.y, h.y) << where;
    EXPECT_EQ(g.hdg, h.hdg) << where;
    EXPECT_EQ(g.length, h.length) << where;
    EXPECT_EQ(g.curvature, h.curvature) << where;
    EXPECT_EQ(g.curv_start, h.curv_start) << where;
    EXPECT_EQ(g.curv_end, h.curv_end) << where;
    expect_same_poly(g.poly3, h.poly3, where + " poly3");
    expect_same_poly(g.u, h.u, where + " u");
    expect_same_poly(g.v, h.v, where + " v");
    EXPECT_EQ(g.p_range_normalized, h.p_range_normalized) << where;
  }
  ASSERT_EQ(a.lane_offsets.size(), b.lane_offsets.size()) << where;
  for (std::size_t i = 0; i < a.lane_offsets.size(); ++i) {
    EXPECT_EQ(a.lane_offsets[i].s, b.lane_offsets[i].s) << where;
    expect_same_poly(a.lane_offsets[i].poly, b.lane_offsets[i].poly, where + " lane offset");
  }
  ASSERT_EQ(a.sections.size(), b.sections.size()) << where;
  for (std::size_t i = 0; i < a.sections.size(); ++i) {
    const odr::LaneSection &p = a.sections[i], &q = b.sections[i];
    EXPECT_EQ(p.s, q.s) << where;
    EXPECT_EQ(p.single_side, q.single_side) << where;
    expect_same_lane(p.center, q.center, where + " centre");
    ASSERT_EQ(p.left.size(), q.left.size()) << where;
    ASSERT_EQ(p.right.size(), q.right.size()) << where;
    for (std::size_t k = 0; k < p.left.size(); ++k) expect_same_lane(p.left[k], q.left[k], where);
    for (std::size_t k = 0; k < p.right.size(); ++k)
      expect_same_lane(p.right[k], q.right[k], where);
  }
  ASSERT_EQ(a.signals.size(), b.signals.size()) << where;
  for (std::size_t i = 0; i < a.signals.size(); ++i) {
    const odr::Signal &p = a.signals[i], &q = b.signals[i];
    const std::string w = where + " signal " + p.id;
    EXPECT_EQ(p.id, q.id) << w;
    EXPECT_EQ(p.name, q.name) << w;
    EXPECT_EQ(p.type, q.type) << w;
    EXPECT_EQ(p.subtype, q.subtype) << w;
    EXPECT_EQ(p.country, q.country) << w;
    EXPECT_EQ(p.unit, q.unit) << w;
    EXPECT_EQ(p.text, q.text) << w;
    EXPECT_EQ(p.s, q.s) << w;
    EXPECT_EQ(p.t, q.t) << w;
    EXPECT_EQ(p.z_offset, q.z_offset) << w;
    EXPECT_EQ(p.h_offset, q.h_offset) << w;
    EXPECT_EQ(p.height, q.height) << w;
    EXPECT_EQ(p.width, q.width) << w;
    EXPECT_EQ(p.value, q.value) << w;
    EXPECT_EQ(p.dynamic, q.dynamic) << w;
    EXPECT_EQ(p.orientation, q.orientation) << w;
    expect_same_validity(p.validity, q.validity, w);
  }
  ASSERT_EQ(a.signal_references.size(), b.signal_references.size()) << where;
  for (std::size_t i = 0; i < a.signal_references.size(); ++i) {
    const odr::SignalReference &p = a.signal_references[i], &q = b.signal_references[i];
    EXPECT_EQ(p.id, q.id) << where;
    EXPECT_EQ(p.s, q.s) << where;
    EXPECT_EQ(p.t, q.t) << where;
    EXPECT_EQ(p.orientation, q.orientation) << where;
    expect_same_validity(p.validity, q.validity, where);
  }
  ASSERT_EQ(a.objects.size(), b.objects.size()) << where;
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    const odr::Object &p = a.objects[i], &q = b.objects[i];
    const std::string w = where + " object " + p.id;
    EXPECT_EQ(p.id, q.id) << w;
    EXPECT_EQ(p.name, q.name) << w;
    EXPECT_EQ(p.type, q.type) << w;
    EXPECT_EQ(p.s, q.s) << w;
    EXPECT_EQ(p.t, q.t) << w;
    EXPECT_EQ(p.z_offset, q.z_offset) << w;
    EXPECT_EQ(p.hdg, q.hdg) << w;
    EXPECT_EQ(p.height, q.height) << w;
    EXPECT_EQ(p.width, q.width) << w;
    EXPECT_EQ(p.length, q.length) << w;
    EXPECT_EQ(p.radius, q.radius) << w;
    EXPECT_EQ(p.orientation, q.orientation) << w;
  }
}

void expect_same_document(const odr::Document& a, const odr::Document& b) {
  EXPECT_EQ(a.header.rev_major, b.header.rev_major);
  EXPECT_EQ(a.header.rev_minor, b.header.rev_minor);
  EXPECT_EQ(a.header.name, b.header.name);
  EXPECT_EQ(a.header.version, b.header.version);
  EXPECT_EQ(a.header.date, b.header.date);
  EXPECT_EQ(a.header.vendor, b.header.vendor);
  EXPECT_EQ(a.header.north, b.header.north);
  EXPECT_EQ(a.header.south, b.header.south);
  EXPECT_EQ(a.header.east, b.header.east);
  EXPECT_EQ(a.header.west, b.header.west);
  ASSERT_EQ(a.roads.size(), b.roads.size());
  for (std::size_t i = 0; i < a.roads.size(); ++i) expect_same_road(a.roads[i], b.roads[i]);
  ASSERT_EQ(a.junctions.size(), b.junctions.size());
  for (std::size_t i = 0; i < a.junctions.size(); ++i) {
    const odr::Junction &p = a.junctions[i], &q = b.junctions[i];
    EXPECT_EQ(p.id, q.id);
    EXPECT_EQ(p.name, q.name);
    ASSERT_EQ(p.connections.size(), q.connections.size()) << "junction " << p.id;
    for (std::size_t k = 0; k < p.connections.size(); ++k) {
      const odr::Connection &c = p.connections[k], &d = q.connections[k];
      EXPECT_EQ(c.id, d.id);
      EXPECT_EQ(c.incoming_road, d.incoming_road);
      EXPECT_EQ(c.connecting_road, d.connecting_road);
      EXPECT_EQ(c.contact, d.contact);
      ASSERT_EQ(c.lane_links.size(), d.lane_links.size());
      for (std::size_t l = 0; l < c.lane_links.size(); ++l) {
        EXPECT_EQ(c.lane_links[l].from, d.lane_links[l].from);
        EXPECT_EQ(c.lane_links[l].to, d.lane_links[l].to);
      }
    }
    ASSERT_EQ(p.controllers.size(), q.controllers.size()) << "junction " << p.id;
    for (std::size_t k = 0; k < p.controllers.size(); ++k) {
      EXPECT_EQ(p.controllers[k].id, q.controllers[k].id);
      EXPECT_EQ(p.controllers[k].type, q.controllers[k].type);
      EXPECT_EQ(p.controllers[k].sequence, q.controllers[k].sequence);
    }
  }
  ASSERT_EQ(a.controllers.size(), b.controllers.size());
  for (std::size_t i = 0; i < a.controllers.size(); ++i) {
    const odr::Controller &p = a.controllers[i], &q = b.controllers[i];
    EXPECT_EQ(p.id, q.id);
    EXPECT_EQ(p.name, q.name);
    EXPECT_EQ(p.sequence, q.sequence);
    ASSERT_EQ(p.controls.size(), q.controls.size());
    for (std::size_t k = 0; k < p.controls.size(); ++k) {
      EXPECT_EQ(p.controls[k].signal_id, q.controls[k].signal_id);
      EXPECT_EQ(p.controls[k].type, q.controls[k].type);
    }
  }
}

// The same network: same figures, and every lane's sampled centre line within 1 mm.
void expect_same_network(const RoadNetwork& a, const RoadNetwork& b) {
  const NetworkStats &p = a.stats(), &q = b.stats();
  EXPECT_EQ(p.roads, q.roads);
  EXPECT_EQ(p.junctions, q.junctions);
  EXPECT_EQ(p.driving_lanes, q.driving_lanes);
  EXPECT_EQ(p.traffic_lights, q.traffic_lights);
  EXPECT_EQ(p.speed_signs, q.speed_signs);
  EXPECT_NEAR(p.lane_length_m, q.lane_length_m, 1e-3);
  ASSERT_EQ(a.lanes().size(), b.lanes().size());
  for (const Lane& lane : a.lanes()) {
    const Lane& other = b.lane(lane.id);
    EXPECT_EQ(lane.successors, other.successors) << "lane " << lane.id;
    ASSERT_EQ(lane.samples.size(), other.samples.size()) << "lane " << lane.id;
    for (std::size_t i = 0; i < lane.samples.size(); ++i) {
      ASSERT_LT(test::distance(lane.samples[i].center, other.samples[i].center), 1e-3)
          << "lane " << lane.id << " sample " << i;
    }
  }
}

odr::Document written_and_read(const odr::Document& doc) {
  return parse_opendrive(write_opendrive(doc), "round-trip.xodr");
}

TEST(WriterRoundTrip, BuiltInTownsReadBackUnchanged) {
  for (const std::string& name : test::builtin_names()) {
    SCOPED_TRACE(name);
    const RoadNetwork& net = test::network_of(name);
    const odr::Document again = written_and_read(net.document());
    expect_same_document(net.document(), again);
    expect_same_network(net, RoadNetwork(again, name));
  }
}

class WriterCarlaRoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(WriterCarlaRoundTrip, ReadsBackUnchanged) {
  E2E_REQUIRE_TOWN(GetParam());
  const RoadNetwork& net = test::town(GetParam());
  const odr::Document again = written_and_read(net.document());
  expect_same_document(net.document(), again);
  expect_same_network(net, RoadNetwork(again, GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Carla, WriterCarlaRoundTrip, ::testing::Values("Town01", "Town02"));

// A document with what the towns lack: spirals, cubic polynomials, parametric cubics in both
// ranges, objects, signal references, junction links without contact points, several lane
// sections and offsets.
odr::Document every_kind() {
  odr::Document doc;
  doc.header.name = "kinds";
  doc.header.date = "2026-01-01T00:00:00";
  doc.header.vendor = "test";
  doc.header.north = 1.0 / 3.0;
  odr::Road road;
  road.id = "7";
  road.name = "Mixed";
  odr::Geometry g;
  g.kind = odr::GeometryKind::kLine;
  g.length = 10.1;
  road.plan_view.push_back(g);
  g = odr::Geometry{};
  g.s = 10.1;
  g.x = 10.1;
  g.kind = odr::GeometryKind::kSpiral;
  g.curv_start = 0;
  g.curv_end = 0.01;
  g.length = 20;
  road.plan_view.push_back(g);
  g = odr::Geometry{};
  g.s = 30.1;
  g.kind = odr::GeometryKind::kPoly3;
  g.poly3 = {0, 0, 1e-3, -2e-5};
  g.length = 5;
  road.plan_view.push_back(g);
  g = odr::Geometry{};
  g.s = 35.1;
  g.kind = odr::GeometryKind::kParamPoly3;
  g.u = {0, 10, 0.1, 0};
  g.v = {0, 0, 0.5, -0.1};
  g.p_range_normalized = true;
  g.length = 10.2;
  road.plan_view.push_back(g);
  g.s = 45.3;
  g.u = {0, 1, 0, 0};
  g.v = {0, 0, 1e-3, 0};
  g.p_range_normalized = false;
  g.length = 4.7;
  road.plan_view.push_back(g);
  road.length = 50;
  road.lane_offsets.push_back({0, {0.1, 0.01, 0, 0}});
  road.lane_offsets.push_back({25, {0.35, 0, 0, 0}});
  for (double s : {0.0, 25.0}) {
    odr::LaneSection sec;
    sec.s = s;
    sec.single_side = s > 0;
    odr::Lane lane;
    lane.id = -1;
    lane.type = odr::LaneType::kDriving;
    lane.widths.push_back({0, {3.5, 0, 0, 0}});
    lane.widths.push_back({10, {3.5, 0.01, 0, 0}});
    lane.marks.push_back({0, odr::MarkType::kSolidBroken, odr::MarkColor::kYellow, 0.12});
    lane.has_successor = s == 0;
    lane.successor = -1;
    sec.right.push_back(lane);
    lane.id = -2;
    lane.type = odr::LaneType::kParking;
    lane.level = true;
    sec.right.push_back(lane);
    lane.id = 1;
    lane.type = odr::LaneType::kBiking;
    sec.left.push_back(lane);
    lane.id = 2;
    lane.type = odr::LaneType::kCurb;
    sec.left.push_back(lane);
    sec.center.marks.push_back({0, odr::MarkType::kBottsDots, odr::MarkColor::kWhite, 0.1});
    road.sections.push_back(sec);
  }
  road.types.push_back({0, "town", true, 13.4112});
  road.types.push_back({20, "rural", false, 0});
  odr::Signal stop;
  stop.id = "s1";
  stop.name = "Stop";
  stop.type = "206";
  stop.country = "DE";
  stop.s = 40;
  stop.t = -5;
  stop.orientation = 'n';
  stop.text = "STOP";
  stop.validity.push_back({-2, -1});
  road.signals.push_back(stop);
  odr::SignalReference ref;
  ref.id = "s1";
  ref.s = 12.5;
  ref.orientation = '-';
  ref.validity.push_back({1, 1});
  road.signal_references.push_back(ref);
  odr::Object sign;
  sign.id = "o1";
  sign.name = "Speed_40";
  sign.type = "-1";
  sign.s = 3;
  sign.t = -4.25;
  sign.hdg = 0.5;
  sign.radius = 0.3;
  sign.orientation = '-';
  road.objects.push_back(sign);
  doc.roads.push_back(road);
  odr::Controller controller;
  controller.id = "c1";
  controller.name = "ctrl";
  controller.sequence = 2;
  controller.controls.push_back({"s1", "0"});
  doc.controllers.push_back(controller);
  return doc;
}

TEST(Writer, EveryFieldReadsBackExactly) {
  const odr::Document doc = every_kind();
  expect_same_document(doc, written_and_read(doc));
}

TEST(Writer, WritesOpenDrive14Structure) {
  const odr::Document& doc = test::network_of("town2").document();
  const std::string xml = write_opendrive(doc);
  pugi::xml_document dom;
  ASSERT_TRUE(dom.load_string(xml.c_str()));
  const pugi::xml_node root = dom.child("OpenDRIVE");
  ASSERT_TRUE(root);
  EXPECT_EQ(root.child("header").attribute("revMajor").as_int(), 1);
  EXPECT_EQ(root.child("header").attribute("revMinor").as_int(), 4);
  // Top level in the order of the 1.4 schema: header, roads, controllers, junctions.
  std::vector<std::string> order;
  for (const pugi::xml_node& n : root.children()) {
    if (order.empty() || order.back() != n.name()) order.push_back(n.name());
  }
  EXPECT_EQ(order, (std::vector<std::string>{"header", "road", "controller", "junction"}));
  EXPECT_EQ(static_cast<std::size_t>(
                std::distance(root.children("road").begin(), root.children("road").end())),
            doc.roads.size());
  const pugi::xml_node road = root.child("road");
  std::vector<std::string> road_order;
  for (const pugi::xml_node& n : road.children()) road_order.push_back(n.name());
  EXPECT_EQ(road_order, (std::vector<std::string>{"link", "type", "planView", "lanes", "signals"}));
}

TEST(Writer, WritesFilesAtomicallyAndReportsBadPaths) {
  const std::string dir = ::testing::TempDir() + "/writer_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/town2.xodr";
  const odr::Document& doc = test::network_of("town2").document();
  write_opendrive_file(doc, path);
  EXPECT_EQ(read_file(path), write_opendrive(doc));
  expect_same_document(doc, load_opendrive_file(path));
  try {
    write_opendrive_file(doc, dir + "/missing/folder/town2.xodr");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kIo);
    EXPECT_NE(std::string(e.what()).find("missing/folder/town2.xodr"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace e2e::map
