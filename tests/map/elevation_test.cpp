// Height in the road network: <elevation> and <superelevation> read into every lane point (checked
// against the cubics worked by hand from the records in tests/data/map/bridge.xodr), their faults
// refused with the road and the field named, written back by the writer, and locate_3d telling
// the bridge from the road under it by the query's height.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/base/error.hpp"
#include "core/base/file_read.hpp"
#include "core/map/odr_writer.hpp"
#include "core/map/opendrive_loader.hpp"
#include "core/map/road_network.hpp"
#include "core/map/town_catalog.hpp"

namespace e2e::map {
namespace {

std::string bridge_xml() {
  return read_file(std::string(E2E_TEST_DATA_DIR) + "/map/bridge.xodr");
}

RoadNetwork bridge() {
  return RoadNetwork(parse_opendrive(bridge_xml(), "bridge.xodr"), "bridge.xodr");
}

// The file's numbers, as written there.
constexpr double kRampEnd = 117.8097245;       // second <elevation>'s s (end of the first arc)
constexpr double kC = 0.00140498707984;        // first <elevation>'s c
constexpr double kD = -7.95060048842e-06;      // first <elevation>'s d
constexpr double kBankC = -0.000133333333333;  // <superelevation s="20">'s c
constexpr double kBankD = 2.96296296296e-06;   // and d

LaneId lane_of(const RoadNetwork& net, const char* road, int odr_lane, double s) {
  return net.find_lane(net.road_index(road), odr_lane, s);
}

std::string error_of(const std::string& xml) {
  try {
    RoadNetwork net(parse_opendrive(xml, "bad.xodr"), "bad.xodr");
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kFormat);
    return e.what();
  }
  return "";
}

std::string replaced(std::string xml, const std::string& from, const std::string& to) {
  const std::size_t at = xml.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return xml.replace(at, from.size(), to);
}

TEST(Elevation, LanePointsFollowTheHandComputedCubic) {
  const RoadNetwork net = bridge();
  ASSERT_TRUE(net.has_relief());
  const odr::Road& road = net.document().roads[static_cast<std::size_t>(net.road_index("bridge"))];
  ASSERT_EQ(road.elevation.size(), 3u);
  ASSERT_EQ(road.superelevation.size(), 5u);
  EXPECT_DOUBLE_EQ(road.elevation[1].s, kRampEnd);
  EXPECT_DOUBLE_EQ(road.elevation[0].poly.c, kC);

  // s = 10: on the ramp, before the bank starts; lane -1's centre is 1.75 m right of the line.
  const LaneId right = lane_of(net, "bridge", -1, 10);
  LanePoint p = net.lane_point_at_s(right, 10);
  EXPECT_NEAR(p.z, kC * 100 + kD * 1000, 1e-9);
  EXPECT_NEAR(p.z_left, p.z, 1e-12);
  // Uphill along +s; on the left-hand arc (curvature 1/50) lane -1's centre runs 1.035 m per
  // metre of s, so its grade is the line's slope over that.
  EXPECT_NEAR(p.grade, (2 * kC * 10 + 3 * kD * 100) / (1 + 1.75 / 50), 1e-9);

  // s = 30: in the bank; roll = c 10^2 + d 10^3 about the reference line (+ falls right).
  p = net.lane_point_at_s(right, 30);
  const double z_ref = kC * 900 + kD * 27000;
  const double roll = kBankC * 100 + kBankD * 1000;
  EXPECT_NEAR(p.z, z_ref + (-1.75) * std::sin(roll), 1e-9);
  EXPECT_NEAR(p.z_left, z_ref, 1e-9);  // lane -1's left border is the reference line
  EXPECT_NEAR(p.z_right, z_ref + (-3.5) * std::sin(roll), 1e-9);

  // On the level top, and the lane that runs against s sees the slope as downhill.
  EXPECT_NEAR(net.lane_point_at_s(right, 150).z, 6.5, 1e-6);
  const LaneId left = lane_of(net, "bridge", 1, 10);
  EXPECT_LT(net.lane_point_at_s(left, 10).grade, 0);
  // The samples carry the same heights (linear between them).
  const Lane& lane = net.lane(right);
  for (const LanePoint& q : lane.samples)
    ASSERT_NEAR(q.z, net.lane_point_at_s(right, q.s).z, 1e-9) << "s " << q.s;
  // The road below and the marks on the bridge.
  EXPECT_EQ(net.lane_point_at_s(lane_of(net, "ground", -1, 167), 167).z, 0);
  bool raised_mark = false;
  for (const MarkLine& m : net.marks())
    if (!m.z.empty() && m.z.size() == m.points.size()) raised_mark = true;
  EXPECT_TRUE(raised_mark);
}

TEST(Elevation, FlatTownsHaveNoRelief) {
  EXPECT_FALSE(open_town("town1").has_relief());
  EXPECT_FALSE(open_town("town2").has_relief());
  // Zero records (as CARLA writes them) are no relief either.
  std::string xml = bridge_xml();
  const std::size_t from = xml.find("<elevationProfile>");
  const std::size_t to = xml.find("</lateralProfile>") + std::string("</lateralProfile>").size();
  xml.replace(from, to - from,
              "<elevationProfile><elevation s=\"0\" a=\"0\" b=\"0\" c=\"0\" d=\"0\"/>"
              "</elevationProfile>");
  const RoadNetwork flat(parse_opendrive(xml, "flat.xodr"), "flat.xodr");
  EXPECT_FALSE(flat.has_relief());
  for (const Lane& lane : flat.lanes())
    for (const LanePoint& p : lane.samples) ASSERT_EQ(p.z, 0);
}

TEST(Elevation, BadRecordsNameTheRoadAndTheField) {
  const std::string xml = bridge_xml();
  std::string msg = error_of(replaced(xml, "<elevation s=\"117.8097245\" a=\"6.5\"",
                                      "<elevation s=\"117.8097245\" a=\"nan\""));
  EXPECT_NE(msg.find("<elevation> attribute 'a' is not finite"), std::string::npos) << msg;
  EXPECT_NE(msg.find("road \"bridge\""), std::string::npos) << msg;
  EXPECT_NE(msg.find("bad.xodr:"), std::string::npos) << msg;

  msg = error_of(replaced(xml, "<superelevation s=\"50\"", "<superelevation s=\"10\""));
  EXPECT_NE(msg.find("<superelevation> of road \"bridge\": attribute 's' decreases: 10 after 20"),
            std::string::npos)
      << msg;
  msg = error_of(replaced(xml, "<elevation s=\"217.8097245\"", "<elevation s=\"400\""));
  EXPECT_NE(msg.find("<elevation> of road \"bridge\": attribute 's' = 400 lies outside the road"),
            std::string::npos)
      << msg;
  msg = error_of(
      replaced(xml, "<superelevation s=\"50\" a=\"-0.04\"", "<superelevation s=\"50\" a=\"2\""));
  EXPECT_NE(msg.find("<superelevation> of road \"bridge\": attribute 'a' = 2 is beyond"),
            std::string::npos)
      << msg;
}

TEST(Elevation, WriterWritesTheProfilesBack) {
  const RoadNetwork net = bridge();
  const odr::Document again = parse_opendrive(write_opendrive(net.document()), "again.xodr");
  for (std::size_t r = 0; r < again.roads.size(); ++r) {
    const odr::Road& a = net.document().roads[r];
    const odr::Road& b = again.roads[r];
    ASSERT_EQ(a.elevation.size(), b.elevation.size());
    ASSERT_EQ(a.superelevation.size(), b.superelevation.size());
    for (std::size_t i = 0; i < a.elevation.size(); ++i) {
      EXPECT_DOUBLE_EQ(a.elevation[i].s, b.elevation[i].s);
      EXPECT_DOUBLE_EQ(a.elevation[i].poly.d, b.elevation[i].poly.d);
    }
    for (std::size_t i = 0; i < a.superelevation.size(); ++i)
      EXPECT_DOUBLE_EQ(a.superelevation[i].poly.c, b.superelevation[i].poly.c);
  }
  // A flat generated town writes no profile at all.
  EXPECT_EQ(write_opendrive(open_town("town1").document()).find("elevationProfile"),
            std::string::npos);
}

TEST(Elevation, Locate3dPicksTheLevelByHeight) {
  const RoadNetwork net = bridge();
  const int ground = net.road_index("ground"), over = net.road_index("bridge");
  // Near the origin, on both roads' lane -1: ground's heads north-east, the bridge's south-east.
  const double ne = std::atan2(1, 1), se = -ne;
  for (double yaw : {ne, se}) {
    const Location low = net.locate_3d(0.5, -1.0, 0.0, yaw);
    EXPECT_EQ(low.road, ground) << "yaw " << yaw;
    EXPECT_TRUE(low.on_lane);
    EXPECT_NEAR(low.z, 0, 1e-9);
    const Location high = net.locate_3d(0.5, -1.0, 6.6, yaw);
    EXPECT_EQ(high.road, over) << "yaw " << yaw;
    EXPECT_TRUE(high.on_lane);
    EXPECT_NEAR(high.z, 6.5, 1e-6);
  }
  // Without a yaw the level still decides.
  EXPECT_EQ(net.locate_3d(0.5, -1.0, 6.6, LaneSet::kDrivable).road, over);
  EXPECT_EQ(net.locate_3d(0.5, -1.0, 0.0, LaneSet::kDrivable).road, ground);
  // Without a height the planar answer stands: overlapping lanes told apart by heading.
  EXPECT_EQ(net.locate(0.5, -1.0, ne).road, ground);
  EXPECT_EQ(net.locate(0.5, -1.0, se).road, over);
  // Far above both decks: no lane contains the point; beyond the radius in 3D there is none.
  const Location above = net.locate_3d(0.5, -1.0, 12.0, se);
  EXPECT_FALSE(above.on_lane);
  EXPECT_EQ(net.locate_3d(0.5, -1.0, 30.0, se).lane, kNoLane);
  // Off the side of the bridge but over the road below: the bridge lane, not on it.
  const Location edge = net.locate_3d(4.2, 1.0, 6.5, se);
  EXPECT_EQ(edge.road, over);
  EXPECT_FALSE(edge.on_lane);
}

}  // namespace
}  // namespace e2e::map
