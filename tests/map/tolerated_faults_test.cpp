// Real maps that libOpenDRIVE and esmini load carry faults the loader now repairs with a warning
// (tests/data/map/dangling_lane_links.xodr, repeated_signal_ids.xodr, repeated_object_ids.xodr,
// each the mini town with one kind of fault): they load, localise and route as the mini town does,
// each fault is one warning naming the file, line, road, lane or id, and strict loading refuses the
// first one with that same message.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <numbers>
#include <string>
#include <vector>

#include "core/base/error.hpp"
#include "core/map/odr_writer.hpp"
#include "core/map/route_planner.hpp"
#include "map_test_support.hpp"

namespace e2e::map {
namespace {

std::string data_path(const std::string& file) {
  return std::string(E2E_TEST_DATA_DIR) + "/map/" + file;
}

// The line of the n-th (from 0) occurrence of `needle` in a data file.
int line_in(const std::string& file, const std::string& needle, int n = 0) {
  const std::string text = read_file(data_path(file));
  std::size_t pos = text.find(needle);
  for (; n > 0 && pos != std::string::npos; --n) pos = text.find(needle, pos + 1);
  EXPECT_NE(pos, std::string::npos) << needle;
  if (pos == std::string::npos) return -1;
  return 1 +
         static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

std::string at(const std::string& file, int line) {
  return file + ":" + std::to_string(line) + ": ";
}

// The error strict loading gives, "" if it loads.
std::string strict_error(const std::string& file) {
  try {
    RoadNetwork::load(data_path(file), LoadOptions{.strict = true});
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kFormat);
    return e.what();
  }
  return "";
}

// The repaired network still drives like the mini town: along a, through the junction, along b
// and across the reversed link into e's left lane, and back the other way.
void expect_localises_and_routes(const RoadNetwork& net) {
  const Location start = net.locate(5, -1.75, 0.0);
  ASSERT_NE(start.lane, kNoLane);
  EXPECT_EQ(start.road_id, "a");
  EXPECT_EQ(start.odr_lane, -1);
  const Location goal = net.locate(150, -1.75, 0.0);
  EXPECT_EQ(goal.road_id, "e");
  EXPECT_EQ(goal.odr_lane, 1);
  const Route there = plan_route(net, 5, -1.75, 0, 150, -1.75);
  EXPECT_NEAR(there.length(), 145, 1e-6);
  ASSERT_EQ(there.maneuvers().size(), 1u);
  const Route back = plan_route(net, 150, 1.75, std::numbers::pi, 5, 1.75);
  EXPECT_NEAR(back.length(), 145, 1e-6);
}

TEST(ToleratedFaults, CleanMapsHaveNoWarnings) {
  EXPECT_TRUE(RoadNetwork::load(data_path("mini_town.xodr")).warnings().empty());
  for (const char* name : {"Town01", "Town02"}) {
    E2E_REQUIRE_TOWN(name);
    EXPECT_TRUE(test::town(name).warnings().empty()) << test::town(name).warnings().front();
  }
}

TEST(ToleratedFaults, DanglingLaneLinksAreDroppedWithAWarningEach) {
  const std::string file = "dangling_lane_links.xodr";
  const RoadNetwork net = RoadNetwork::load(data_path(file));
  const int lane_line = line_in(file, R"(<lane id="-2" type="driving")");
  const int link_line = line_in(file, R"(<laneLink from="-2" to="-2"/>)");
  const std::vector<std::string> expected = {
      at(file, lane_line) +
          "<lane> -2 of road \"b\": its <successor> names lane 2, which road \"e\" does not have "
          "there; the link is dropped",
      at(file, lane_line) +
          "<lane> -2 of road \"b\": its <predecessor> in the previous section names lane -2, "
          "which road \"b\" does not have there; the link is dropped",
      at(file, link_line) +
          "<laneLink> of <connection> \"0\" of junction \"j\": attribute 'to' names lane -2, "
          "which road \"c\" does not have at its contact point; the link is dropped",
  };
  EXPECT_EQ(net.warnings(), expected);
  // The extra lane is there, a dead end both ways; the rest of the graph is the mini town's.
  const LaneId extra = net.find_lane(net.road_index("b"), -2, 40);
  ASSERT_NE(extra, kNoLane);
  EXPECT_TRUE(net.lane(extra).drivable);
  EXPECT_TRUE(net.lane(extra).successors.empty());
  EXPECT_TRUE(net.lane(extra).predecessors.empty());
  EXPECT_EQ(net.locate(100, -5.25, 0.0).lane, extra);
  const auto& c_links = net.document().junctions[0].connections[0].lane_links;
  EXPECT_EQ(c_links.size(), 2u);
  expect_localises_and_routes(net);
  // What is exported is the repaired map: it reads back without a warning.
  std::vector<std::string> again;
  parse_opendrive(write_opendrive(net.document()), "exported.xodr", {}, &again);
  EXPECT_TRUE(again.empty());

  EXPECT_EQ(strict_error(file), expected[0].substr(0, expected[0].rfind("; ")));
}

TEST(ToleratedFaults, RepeatedSignalIdsOnARoadKeepTheFirstSignal) {
  const std::string file = "repeated_signal_ids.xodr";
  const RoadNetwork net = RoadNetwork::load(data_path(file));
  const int light = line_in(file, R"(id="L1")"), light_again = line_in(file, R"(id="L1")", 1);
  const int sign = line_in(file, R"(id="s50")"), sign_again = line_in(file, R"(id="s50")", 1);
  const std::vector<std::string> expected = {
      at(file, light_again) + "<signal> of road \"a\": attribute 'id' repeats that of the signal " +
          "at line " + std::to_string(light) + " on the same road: \"L1\"; this signal is " +
          "dropped, the first one with the id is kept",
      at(file, sign_again) + "<signal> of road \"a\": attribute 'id' repeats that of the signal " +
          "at line " + std::to_string(sign) + " on the same road: \"s50\"; this signal is " +
          "dropped, the first one with the id is kept",
  };
  EXPECT_EQ(net.warnings(), expected);
  EXPECT_EQ(net.document().roads[0].signals.size(), 2u);
  ASSERT_EQ(net.traffic_lights().size(), 1u);
  EXPECT_EQ(net.traffic_lights()[0].incoming,
            std::vector<LaneId>{net.find_lane(net.road_index("a"), -1, 0)});
  EXPECT_EQ(net.stats().speed_signs, 2);
  // The dropped 70 km/h sign at s = 30 rules nothing: the 50 of s = 10 holds on.
  EXPECT_DOUBLE_EQ(net.locate(35, -1.75, 0.0).speed_limit_kmh, 50);
  expect_localises_and_routes(net);

  EXPECT_EQ(strict_error(file), expected[0].substr(0, expected[0].rfind("; ")));
}

TEST(ToleratedFaults, RepeatedObjectIdsOnARoadKeepTheFirstObject) {
  const std::string file = "repeated_object_ids.xodr";
  const RoadNetwork net = RoadNetwork::load(data_path(file));
  const int first = line_in(file, R"(id="o20")"), again = line_in(file, R"(id="o20")", 1);
  const std::string expected =
      at(file, again) + "<object> of road \"b\": attribute 'id' repeats that of the " +
      "object at line " + std::to_string(first) +
      " on the same road: \"o20\"; this object is dropped, the first " + "one with the id is kept";
  // Road e's pole has the id too, on another road: no fault.
  EXPECT_EQ(net.warnings(), std::vector<std::string>{expected});
  EXPECT_EQ(net.document().roads[net.road_index("b")].objects.size(), 1u);
  EXPECT_EQ(net.document().roads[net.road_index("e")].objects.size(), 1u);
  EXPECT_EQ(net.stats().speed_signs, 2);
  // b's left lane runs from s = 50 down: the dropped Speed_40 at s = 40 (10 m in) rules nothing,
  // the kept Speed_20 at s = 30 does from 20 m in.
  const LaneId b_left = net.find_lane(net.road_index("b"), 1, 40);
  EXPECT_DOUBLE_EQ(net.speed_limit_kmh(b_left, 15), kDefaultSpeedLimitKmh);
  EXPECT_DOUBLE_EQ(net.speed_limit_kmh(b_left, 21), 20);
  expect_localises_and_routes(net);

  EXPECT_EQ(strict_error(file), expected.substr(0, expected.rfind("; ")));
}

// Every `<prefix><integer><suffix>` in xml with the integer replaced by `value` (std::regex would
// do, but GCC 12 warns inside <regex> in the sanitizer build, and warnings are errors there).
std::string replace_integers(std::string xml, const std::string& prefix, const std::string& suffix,
                             const std::string& value) {
  for (std::size_t at = xml.find(prefix); at != std::string::npos; at = xml.find(prefix, at + 1)) {
    const std::size_t begin = at + prefix.size();
    std::size_t end = begin;
    if (end < xml.size() && xml[end] == '-') ++end;
    while (end < xml.size() && std::isdigit(static_cast<unsigned char>(xml[end]))) ++end;
    if (end == begin || xml.compare(end, suffix.size(), suffix) != 0) continue;
    xml.replace(begin, end - begin, value);
  }
  return xml;
}

TEST(ToleratedFaults, NothingDrivableIsStillAnError) {
  // Every lane link of the mini town pointed at a lane 9 that no road has: dropping them all
  // would leave every driving lane a dead end on its own.
  std::string xml = test::mini_town_xml();
  xml = replace_integers(xml, R"(<predecessor id=")", R"("/>)", "9");
  xml = replace_integers(xml, R"(<successor id=")", R"("/>)", "9");
  xml = replace_integers(xml, R"(to=")", R"("/>)", "9");
  try {
    RoadNetwork net(parse_opendrive(xml, "bad.xodr"), "bad.xodr");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kFormat);
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("bad.xodr: nothing is drivable: every lane link of the driving lanes "
                            "names a lane that does not exist (14 such links, the first: bad.xodr:",
                            0),
              0u)
        << message;
  }
}

TEST(ToleratedFaults, KeptLinksAreEnoughToLoad) {
  // Every lane link of the junction dangles, but the connecting road's own lane links still join
  // it to the roads on either side: the map loads, and drives as before.
  std::string xml = test::mini_town_xml();
  xml = replace_integers(xml, R"(to=")", R"("/>)", "9");
  std::vector<std::string> warnings;
  odr::Document doc = parse_opendrive(xml, "sparse.xodr", {}, &warnings);
  const RoadNetwork net(std::move(doc), "sparse.xodr", std::move(warnings));
  EXPECT_EQ(net.warnings().size(), 4u);
  EXPECT_TRUE(net.document().junctions[0].connections[0].lane_links.empty());
  expect_localises_and_routes(net);
}

}  // namespace
}  // namespace e2e::map
