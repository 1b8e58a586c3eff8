// The built-in towns: sizes, cross-sections, junctions with lights, speed zones, determinism,
// connectivity and exact geometry at every link.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/base/error.hpp"
#include "core/map/high_level_command.hpp"
#include "core/map/odr_writer.hpp"
#include "core/map/town_generator.hpp"
#include "core/map/town_spec.hpp"
#include "tests/map/towns_test_support.hpp"

namespace e2e::map {
namespace {

using test::network_of;

odr::Document builtin_document(const std::string& name) {
  const auto town = builtin_town(name);
  EXPECT_TRUE(town.has_value());
  return generate_town(town->spec, town->seed);
}

TEST(TownGenerator, Town1IsAbout400By300WithTwelveJunctions) {
  const NetworkStats& s = network_of("town1").stats();
  EXPECT_GE(s.junctions, 12);
  EXPECT_NEAR(s.bounds.max_x - s.bounds.min_x, 400, 40);
  EXPECT_NEAR(s.bounds.max_y - s.bounds.min_y, 300, 30);
}

TEST(TownGenerator, Town2IsAbout200By200WithEightJunctions) {
  const NetworkStats& s = network_of("town2").stats();
  EXPECT_GE(s.junctions, 8);
  EXPECT_NEAR(s.bounds.max_x - s.bounds.min_x, 200, 20);
  EXPECT_NEAR(s.bounds.max_y - s.bounds.min_y, 200, 20);
}

TEST(TownGenerator, TownsHaveDifferentLayouts) {
  EXPECT_NE(write_opendrive(builtin_document("town1")), write_opendrive(builtin_document("town2")));
}

TEST(TownGenerator, StreetsHaveOneLaneEachWaySidewalksAndCurbs) {
  for (const std::string& name : test::builtin_names()) {
    const odr::Document doc = builtin_document(name);
    for (const odr::Road& road : doc.roads) {
      if (road.junction != "-1") continue;
      ASSERT_EQ(road.sections.size(), 1u) << name << " road " << road.id;
      const odr::LaneSection& sec = road.sections[0];
      for (const auto* side : {&sec.left, &sec.right}) {
        ASSERT_EQ(side->size(), 3u) << name << " road " << road.id;
        const odr::Lane& driving = (*side)[0];
        EXPECT_EQ(driving.type, odr::LaneType::kDriving);
        EXPECT_GE(driving.widths[0].poly.a, 3.5);
        EXPECT_LE(driving.widths[0].poly.a, 4.0);
        EXPECT_EQ((*side)[1].type, odr::LaneType::kShoulder);
        EXPECT_EQ((*side)[1].marks[0].type, odr::MarkType::kCurb);  // on the sidewalk's edge
        const odr::Lane& sidewalk = (*side)[2];
        EXPECT_EQ(sidewalk.type, odr::LaneType::kSidewalk);
        EXPECT_GE(sidewalk.widths[0].poly.a, 2.0);
        EXPECT_LE(sidewalk.widths[0].poly.a, 3.0);
      }
      std::set<std::pair<odr::MarkType, odr::MarkColor>> centre;
      for (const odr::RoadMark& m : sec.center.marks) centre.insert({m.type, m.color});
      EXPECT_TRUE(centre.count({odr::MarkType::kSolid, odr::MarkColor::kYellow}))
          << name << " road " << road.id;
    }
  }
}

TEST(TownGenerator, CentreLinesAreBrokenWhiteAwayFromJunctions) {
  const RoadNetwork& net = network_of("town1");
  int broken = 0;
  for (const MarkLine& m : net.marks()) {
    broken += m.type == odr::MarkType::kBroken && m.color == odr::MarkColor::kWhite;
  }
  EXPECT_GT(broken, 5);
}

TEST(TownGenerator, HasTAndFourWayJunctionsWithEveryMovement) {
  for (const std::string& name : test::builtin_names()) {
    const RoadNetwork& net = network_of(name);
    std::set<std::size_t> arm_counts;
    for (const JunctionInfo& j : net.junctions()) {
      const std::size_t arms = j.incoming.size();
      arm_counts.insert(arms);
      EXPECT_EQ(j.outgoing.size(), arms) << name << " junction " << j.id;
      // Every incoming lane reaches every other arm's outgoing lane (no U-turn).
      for (LaneId in : j.incoming) {
        std::set<LaneId> reached;
        for (LaneId first : net.lane(in).successors) {
          for (LaneId out : net.lane(first).successors) reached.insert(out);
        }
        EXPECT_EQ(reached.size(), arms - 1) << name << " junction " << j.id << " lane " << in;
      }
    }
    EXPECT_TRUE(arm_counts.count(3)) << name << " has no T junction";
    EXPECT_TRUE(arm_counts.count(4)) << name << " has no four-way junction";
  }
}

TEST(TownGenerator, StreetsBendWithArcs) {
  for (const std::string& name : test::builtin_names()) {
    const odr::Document doc = builtin_document(name);
    int arcs = 0;
    for (const odr::Road& road : doc.roads) {
      if (road.junction != "-1") continue;
      for (const odr::Geometry& g : road.plan_view) arcs += g.kind == odr::GeometryKind::kArc;
    }
    EXPECT_GE(arcs, 4) << name;
  }
}

TEST(TownGenerator, EveryIncomingLaneHasATrafficLightOfItsJunction) {
  for (const std::string& name : test::builtin_names()) {
    const RoadNetwork& net = network_of(name);
    const odr::Document& doc = net.document();
    for (std::size_t j = 0; j < net.junctions().size(); ++j) {
      const JunctionInfo& junction = net.junctions()[j];
      EXPECT_FALSE(doc.junctions[j].controllers.empty()) << name << " junction " << junction.id;
      EXPECT_EQ(junction.phases.size(), junction.incoming.size());
      for (LaneId in : junction.incoming) {
        int lights = 0;
        for (int l : junction.lights) {
          const TrafficLight& light = net.traffic_lights()[static_cast<std::size_t>(l)];
          lights += std::count(light.incoming.begin(), light.incoming.end(), in) > 0;
        }
        EXPECT_EQ(lights, 1) << name << " junction " << junction.id << " lane " << in;
      }
    }
    for (const odr::Road& road : doc.roads) {
      for (const odr::Signal& s : road.signals) {
        if (s.type != "1000001") continue;
        EXPECT_EQ(s.name, "Signal_3Light_Post01");
        EXPECT_TRUE(s.dynamic);
        ASSERT_EQ(s.validity.size(), 1u);
        // On the right of the traffic it stops: lane -1 drives along s, +1 against.
        EXPECT_EQ(s.orientation, s.validity[0].from_lane < 0 ? '+' : '-');
        EXPECT_GT(s.t * s.validity[0].from_lane, 0);
      }
    }
  }
}

TEST(TownGenerator, SpeedZonesOf30And60And90) {
  for (const std::string& name : test::builtin_names()) {
    const RoadNetwork& net = network_of(name);
    std::set<int> posted;
    for (const SpeedSign& sign : net.speed_signs()) {
      posted.insert(static_cast<int>(std::lround(sign.kmh)));
      EXPECT_FALSE(sign.is_object);
      EXPECT_FALSE(sign.lanes.empty());
    }
    EXPECT_EQ(posted, (std::set<int>{30, 60, 90})) << name;
    std::set<int> limits;
    for (const Lane& lane : net.lanes()) {
      if (!lane.drivable) continue;
      for (const SpeedZone& z : lane.speed) limits.insert(static_cast<int>(std::lround(z.kmh)));
    }
    EXPECT_EQ(limits, (std::set<int>{30, 60, 90})) << name;
  }
}

TEST(TownGenerator, SameSeedSameTownOtherSeedOtherTown) {
  EXPECT_EQ(write_opendrive(builtin_document("town1")), write_opendrive(builtin_document("town1")));
  const TownSpec spec = generated_town_spec(7);
  EXPECT_EQ(write_opendrive(generate_town(spec, 7)), write_opendrive(generate_town(spec, 7)));
  EXPECT_NE(write_opendrive(generate_town(spec, 7)), write_opendrive(generate_town(spec, 8)));
  EXPECT_NE(write_opendrive(generate_town(generated_town_spec(1), 1)),
            write_opendrive(generate_town(generated_town_spec(2), 2)));
}

TEST(TownGenerator, LaneGraphIsStronglyConnected) {
  for (const char* name : {"town1", "town2", "gen:1", "gen:2", "gen:3", "gen:4"}) {
    const Connectivity& c = network_of(name).connectivity();
    EXPECT_EQ(c.components, 1) << name;
    EXPECT_TRUE(c.outside_main.empty()) << name;
  }
}

// Each lane ends exactly where each of its successors begins, with the same heading: the
// connecting roads are built in closed form from the streets they join.
TEST(TownGenerator, GeometryIsContinuousAtEveryLink) {
  for (const char* name : {"town1", "town2", "gen:5"}) {
    const RoadNetwork& net = network_of(name);
    int links = 0;
    for (const Lane& lane : net.lanes()) {
      const LanePoint end = net.lane_point_at_s(lane.id, lane.forward ? lane.s_end : lane.s_begin);
      for (LaneId next : lane.successors) {
        const Lane& n = net.lane(next);
        const LanePoint begin = net.lane_point_at_s(next, n.forward ? n.s_begin : n.s_end);
        EXPECT_LT(test::distance(end.center, begin.center), 1e-3)
            << name << " lane " << lane.id << " -> " << next;
        EXPECT_LT(std::abs(wrap_angle(end.heading - begin.heading)), 1e-6)
            << name << " lane " << lane.id << " -> " << next;
        EXPECT_NEAR(end.width, begin.width, 1e-3) << name << " lane " << lane.id << " -> " << next;
        ++links;
      }
    }
    EXPECT_GT(links, 100) << name;
  }
}

TEST(TownGenerator, ManySeedsGiveUsableTowns) {
  for (std::uint64_t seed = 10; seed < 30; ++seed) {
    const TownSpec spec = generated_town_spec(seed);
    const RoadNetwork net(generate_town(spec, seed), spec.name);
    EXPECT_GE(net.stats().junctions, spec.min_junctions) << spec.name;
    EXPECT_EQ(net.connectivity().components, 1) << spec.name;
  }
}

TEST(TownGenerator, ImpossibleSpecIsInvalidArgument) {
  TownSpec spec;
  spec.name = "tiny";
  spec.columns = 1;
  try {
    generate_town(spec, 1);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArg);
    EXPECT_NE(std::string(e.what()).find("columns"), std::string::npos) << e.what();
  }
  spec.columns = 4;
  spec.width_m = 60;  // blocks of 20 m leave no room for junctions
  try {
    generate_town(spec, 1);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArg);
    EXPECT_NE(std::string(e.what()).find("tiny"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace e2e::map
