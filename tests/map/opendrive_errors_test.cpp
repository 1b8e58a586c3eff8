// Every malformed input the loader refuses: the error code and a message that names the source,
// the line and the element or attribute. Each case mutates the valid mini town in one place.
// Strict loading refuses them all; the default loading repairs the faults that other loaders read
// past (kTolerated) with that message as a warning, and refuses the rest with the same error.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "core/base/error.hpp"
#include "core/map/opendrive_loader.hpp"
#include "core/map/road_network.hpp"
#include "map_test_support.hpp"

namespace e2e::map {
namespace {

struct Case {
  const char* name;
  const char* from;     // first occurrence in the mini town ...
  const char* to;       // ... replaced by this
  const char* at;       // the error's line is the line of this text in the mutated file
  const char* message;  // expected after "bad.xodr:<line>: "
};

int line_of(const std::string& text, const std::string& needle) {
  const std::size_t pos = text.find(needle);
  if (pos == std::string::npos) return -1;
  return 1 +
         static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

std::string error_of(const std::string& xml, ErrorCode* code, const LoadOptions& options = {},
                     std::vector<std::string>* warnings = nullptr) {
  try {
    RoadNetwork net(parse_opendrive(xml, "bad.xodr", options, warnings), "bad.xodr");
  } catch (const Error& e) {
    *code = e.code();
    return e.what();
  }
  return "";
}

const std::set<std::string> kTolerated = {
    "LaneLinkToMissingLaneOfLinkedRoad", "LaneLinkToMissingLaneOfNextSection",
    "LaneLinkFromMissingLane",           "LaneLinkToMissingLane",
    "RepeatedSignalIdOnOneRoad",         "RepeatedObjectIdOnOneRoad",
};

const Case kCases[] = {
    {"MissingAttribute", R"(hdg="0" length="50"><line/>)", R"(hdg="0"><line/>)",
     R"(<geometry s="0" x="0" y="0" hdg="0">)", "<geometry> is missing attribute 'length'"},
    {"NotANumber", R"(hdg="0" length="50"><line/>)", R"(hdg="0" length="abc"><line/>)",
     R"(length="abc")", "<geometry> attribute 'length' is not a number: \"abc\""},
    {"NumberWithTrailingText", R"(x="60" y="0")", R"(x="60m" y="0")", R"(x="60m")",
     "<geometry> attribute 'x' is not a number: \"60m\""},
    {"NotFinite", R"(hdg="0" length="50"><line/>)", R"(hdg="0" length="nan"><line/>)",
     R"(length="nan")", "<geometry> attribute 'length' is not finite: \"nan\""},
    {"ZeroLength", R"(hdg="0" length="50"><line/>)", R"(hdg="0" length="0"><line/>)",
     R"(length="0")", "<geometry> of road \"a\": attribute 'length' must be positive: 0"},
    {"NegativeLength", R"(hdg="0" length="50"><line/>)", R"(hdg="0" length="-5"><line/>)",
     R"(length="-5")", "<geometry> of road \"a\": attribute 'length' must be positive: -5"},
    {"GeometrySDoesNotIncrease",
     R"(<geometry s="0" x="0" y="0" hdg="0" length="50"><line/></geometry>)",
     R"(<geometry s="0" x="0" y="0" hdg="0" length="25"><line/></geometry>
      <geometry s="0" x="25" y="0" hdg="0" length="25"><line/></geometry>)",
     R"(x="25")", "<geometry> of road \"a\": attribute 's' does not increase: 0 after 0"},
    {"GeometryWithoutShape", R"(length="50"><line/></geometry>)", R"(length="50"></geometry>)",
     R"(length="50"></geometry>)",
     "<geometry> has no shape (line, arc, spiral, poly3 or paramPoly3)"},
    {"UnknownShape", R"(length="50"><line/></geometry>)", R"(length="50"><circle/></geometry>)",
     "<circle/>", "<circle> is not a geometry shape (line, arc, spiral, poly3 or paramPoly3)"},
    {"GeometryRunsPastRoadEnd", R"(hdg="0" length="50"><line/>)", R"(hdg="0" length="80"><line/>)",
     R"(length="80")",
     "<geometry> of road \"a\": attribute 'length' = 80 runs past the road's end at 50"},
    {"CurvatureOutOfRange", R"(length="50"><line/></geometry>)",
     R"(length="50"><arc curvature="100"/></geometry>)", "<arc curvature",
     "<geometry> of road \"a\": curvature 100 is beyond 10 1/m"},
    {"RoadTooLong", R"(<road name="a" length="50")", R"(<road name="a" length="1e9")",
     R"(<road name="a")", "<road> \"a\": attribute 'length' = 1000000000 is beyond 100000 m"},
    {"SectionBeyondRoadLength", R"(<laneSection s="25">)", R"(<laneSection s="60">)",
     R"(<laneSection s="60">)",
     "<laneSection> of road \"b\": attribute 's' = 60 lies beyond the road's length 50"},
    {"SectionSDoesNotIncrease", R"(<laneSection s="25">)", R"(<laneSection s="0">)",
     R"(<laneSection s="0">
        <left>
          <lane id="1" type="driving" level="false">
            <link><successor id="-1"/>)",
     "<laneSection> of road \"b\": attribute 's' does not increase: 0 after 0"},
    {"LinkToMissingRoad", R"(elementId="e" contactPoint="end")",
     R"(elementId="zz" contactPoint="end")", R"(elementId="zz")",
     "<successor> of road \"b\" attribute 'elementId' names no road: \"zz\""},
    {"LinkToMissingJunction", R"(<successor elementType="junction" elementId="j"/>)",
     R"(<successor elementType="junction" elementId="jj"/>)", R"(elementId="jj")",
     "<successor> of road \"a\" attribute 'elementId' names no junction: \"jj\""},
    {"BadElementType", R"(<successor elementType="junction" elementId="j"/>)",
     R"(<successor elementType="bridge" elementId="j"/>)", "bridge",
     "<successor> attribute 'elementType' is neither road nor junction: \"bridge\""},
    {"BadContactPoint", R"(elementId="e" contactPoint="end")",
     R"(elementId="e" contactPoint="middle")", "middle",
     "<successor> attribute 'contactPoint' is neither start nor end: \"middle\""},
    {"LaneLinkToMissingLaneOfLinkedRoad", R"(<laneSection s="25">
        <left>
          <lane id="1" type="driving" level="false">
            <link><successor id="-1"/>)",
     R"(<laneSection s="25">
        <left>
          <lane id="1" type="driving" level="false">
            <link><successor id="-7"/>)",
     R"(<lane id="1" type="driving" level="false">
            <link><successor id="-7"/>)",
     "<lane> 1 of road \"b\": its <successor> names lane -7, which road \"e\" does not have "
     "there"},
    {"LaneLinkToMissingLaneOfNextSection", R"(<link><successor id="1"/></link>)",
     R"(<link><successor id="5"/></link>)", R"(<lane id="1" type="driving" level="false">
            <link><successor id="5"/>)",
     "<lane> 1 of road \"b\": its <successor> in the next section names lane 5, which road "
     "\"b\" does not have there"},
    {"RoadInMissingJunction", R"(id="c" junction="j")", R"(id="c" junction="q")",
     R"(id="c" junction="q")", "<road> \"c\": attribute 'junction' names no junction: \"q\""},
    {"ConnectionToMissingConnectingRoad", R"(incomingRoad="a" connectingRoad="c")",
     R"(incomingRoad="a" connectingRoad="cc")", R"(connectingRoad="cc")",
     "<connection> \"0\" of junction \"j\": attribute 'connectingRoad' names no road: \"cc\""},
    {"ConnectionFromMissingIncomingRoad", R"(incomingRoad="a" connectingRoad="c")",
     R"(incomingRoad="aa" connectingRoad="c")", R"(incomingRoad="aa")",
     "<connection> \"0\" of junction \"j\": attribute 'incomingRoad' names no road: \"aa\""},
    {"LaneLinkFromMissingLane", R"(<laneLink from="-1" to="-1"/>)",
     R"(<laneLink from="-3" to="-1"/>)", R"(from="-3")",
     "<laneLink> of <connection> \"0\" of junction \"j\": attribute 'from' names lane -3, which "
     "road \"a\" does not have at the junction"},
    {"LaneLinkToMissingLane", R"(<laneLink from="-1" to="-1"/>)",
     R"(<laneLink from="-1" to="-4"/>)", R"(to="-4")",
     "<laneLink> of <connection> \"0\" of junction \"j\": attribute 'to' names lane -4, which road "
     "\"c\" does not have at its contact point"},
    {"LaneLinkNotAnInteger", R"(<laneLink from="-1" to="-1"/>)",
     R"(<laneLink from="left" to="-1"/>)", R"(from="left")",
     "<laneLink> attribute 'from' is not an integer: \"left\""},
    {"SignalReferenceToMissingSignal", R"(<road name="c" length="10" id="c" junction="j">)",
     R"(<road name="c" length="10" id="c" junction="j">
    <signals><signalReference id="nope" s="0" t="0" orientation="+"/></signals>)",
     "<signalReference",
     "<signalReference> in road \"c\": attribute 'id' names no signal: \"nope\""},
    {"ControlOfMissingSignal", R"(<control signalId="L1")", R"(<control signalId="L9")",
     R"(<control signalId="L9")",
     "<control> of controller \"ctl\": attribute 'signalId' names no signal: \"L9\""},
    {"JunctionControllerMissing", R"(<controller id="ctl" type="0")",
     R"(<controller id="nix" type="0")", R"(<controller id="nix")",
     "<controller> in junction \"j\": attribute 'id' names no controller: \"nix\""},
    {"BadOrientation", R"(orientation="+" dynamic="no")", R"(orientation="up" dynamic="no")",
     R"(orientation="up")", "<signal> attribute 'orientation' is not +, - or none: \"up\""},
    {"BadLaneNumbering", R"(<lane id="-2" type="sidewalk")", R"(<lane id="-3" type="sidewalk")",
     R"(<lane id="-3")",
     "<lane> attribute 'id' = -3 in road \"a\": lanes on the right must be numbered -1, -2, ... "
     "(expected -2)"},
    {"LaneWithoutWidth", R"(<lane id="-2" type="sidewalk" level="false">
            <width sOffset="0" a="2" b="0" c="0" d="0"/>)",
     R"(<lane id="-2" type="sidewalk" level="false">)", R"(<lane id="-2")",
     "<lane> -2 of road \"a\" has no <width>"},
    {"BadSpeedUnit", R"(unit="mph")", R"(unit="furlong/fortnight")", "furlong",
     "<speed> attribute 'unit' is not a speed unit (m/s, km/h, mph): \"furlong/fortnight\""},
    {"DuplicateRoadId", R"(<road name="e" length="50" id="e")",
     R"(<road name="e" length="50" id="a")", R"(<road name="e")",
     "<road> attribute 'id' repeats an earlier road's: \"a\""},
    {"RepeatedSignalIdOnOneRoad", R"(<signal name="Signal_3Light_Post01")",
     R"(<signal name="again" id="s50" s="20" t="-6" type="274" value="30" unit="km/h"/>
      <signal name="Signal_3Light_Post01")",
     R"(<signal name="again")",
     "<signal> of road \"a\": attribute 'id' repeats that of the signal at line 43 on the same "
     "road: \"s50\""},
    {"RepeatedSignalIdAcrossRoads", R"(<objects>
      <object id="o20")",
     R"(<signals><signal name="elsewhere" id="s50" s="5" t="-6"/></signals>
    <objects>
      <object id="o20")",
     R"(<signal name="elsewhere")", "<signal> attribute 'id' repeats an earlier signal's: \"s50\""},
    {"RepeatedObjectIdOnOneRoad", R"(<object id="o20" name="Speed_20")",
     R"(<object id="o20" name="Pole" s="20" t="5"/>
      <object id="o20" name="Speed_20")",
     R"(name="Speed_20")",
     "<object> of road \"b\": attribute 'id' repeats that of the object at line 114 on the same "
     "road: \"o20\""},
};

class OpenDriveErrors : public ::testing::TestWithParam<Case> {};

std::string mutated(const Case& c) {
  std::string xml = test::mini_town_xml();
  const std::size_t pos = xml.find(c.from);
  EXPECT_NE(pos, std::string::npos) << c.from;
  if (pos != std::string::npos) xml.replace(pos, std::string(c.from).size(), c.to);
  return xml;
}

TEST_P(OpenDriveErrors, NamesLineAndElement) {
  const Case& c = GetParam();
  const std::string xml = mutated(c);
  const int line = line_of(xml, c.at);
  ASSERT_GT(line, 0) << c.at;
  ErrorCode code = ErrorCode::kInternal;
  const std::string message = error_of(xml, &code, LoadOptions{.strict = true});
  EXPECT_EQ(code, ErrorCode::kFormat) << message;
  EXPECT_EQ(message, "bad.xodr:" + std::to_string(line) + ": " + c.message);
}

TEST_P(OpenDriveErrors, ToleratedFaultsAreWarningsOfTheSameMessage) {
  const Case& c = GetParam();
  const std::string xml = mutated(c);
  const std::string expected = "bad.xodr:" + std::to_string(line_of(xml, c.at)) + ": " + c.message;
  ErrorCode code = ErrorCode::kInternal;
  std::vector<std::string> warnings;
  const std::string message = error_of(xml, &code, {}, &warnings);
  if (!kTolerated.count(c.name)) {
    EXPECT_EQ(message, expected);
    return;
  }
  EXPECT_EQ(message, "");
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].rfind(expected + "; ", 0), 0u) << warnings[0];
}

INSTANTIATE_TEST_SUITE_P(Map, OpenDriveErrors, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& p) {
                           return std::string(p.param.name);
                         });

TEST(OpenDriveErrorsMisc, NotXml) {
  ErrorCode code = ErrorCode::kInternal;
  const std::string message = error_of("<OpenDRIVE>\n  <road id=\"1\"", &code);
  EXPECT_EQ(code, ErrorCode::kFormat);
  EXPECT_EQ(message.rfind("bad.xodr:2: not valid XML: ", 0), 0u) << message;
}

TEST(OpenDriveErrorsMisc, WrongRoot) {
  ErrorCode code = ErrorCode::kInternal;
  const std::string message = error_of("<?xml version=\"1.0\"?>\n<OpenSCENARIO/>\n", &code);
  EXPECT_EQ(code, ErrorCode::kFormat);
  EXPECT_EQ(message,
            "bad.xodr:2: <OpenSCENARIO> is the root element; an OpenDRIVE file has <OpenDRIVE>");
}

TEST(OpenDriveErrorsMisc, EmptyInput) {
  ErrorCode code = ErrorCode::kInternal;
  const std::string message = error_of("", &code);
  EXPECT_EQ(code, ErrorCode::kFormat);
  EXPECT_EQ(message.rfind("bad.xodr:1: not valid XML: ", 0), 0u) << message;
}

TEST(OpenDriveErrorsMisc, MissingFileIsIo) {
  try {
    load_opendrive_file("/nonexistent/dir/Town99.xodr");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kIo);
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/Town99.xodr"), std::string::npos);
  }
}

TEST(OpenDriveErrorsMisc, DocumentBuiltInCodeIsCheckedToo) {
  // Without source lines, the message still names the source and the element.
  odr::Document doc = parse_opendrive(test::mini_town_xml(), "mini_town.xodr");
  for (odr::Road& r : doc.roads) r.source_line = 0;
  doc.roads[0].length = -1;
  try {
    RoadNetwork net(doc, "generated");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kFormat);
    EXPECT_EQ(std::string(e.what()),
              "generated: <road> \"a\": attribute 'length' must be positive: -1");
  }
}

// Straight roads of 90 km each with `lanes` driving lanes on the right.
std::string long_roads(int roads, int lanes) {
  std::string xml = "<OpenDRIVE>\n";
  for (int i = 0; i < roads; ++i) {
    xml += "<road id=\"r" + std::to_string(i) +
           "\" length=\"90000\"><planView><geometry s=\"0\" x=\"0\" y=\"0\" hdg=\"0\" "
           "length=\"90000\"><line/></geometry></planView><lanes><laneSection s=\"0\"><center>"
           "<lane id=\"0\" type=\"none\"/></center><right>";
    for (int k = 1; k <= lanes; ++k)
      xml += "<lane id=\"-" + std::to_string(k) +
             "\" type=\"driving\"><width sOffset=\"0\" a=\"3\" b=\"0\" c=\"0\" d=\"0\"/></lane>";
    xml += "</right></laneSection></lanes></road>\n";
  }
  return xml + "</OpenDRIVE>\n";
}

TEST(OpenDriveErrorsMisc, TooManyLaneMetres) {
  // Each road is within its own limit, but together they describe too much to sample.
  ErrorCode code = ErrorCode::kInternal;
  const std::string message = error_of(long_roads(2, 3), &code);
  EXPECT_EQ(code, ErrorCode::kFormat);
  EXPECT_EQ(message, "bad.xodr: the network is too large: 540000 m of lanes (at most 500000)");
}

TEST(OpenDriveErrorsMisc, TooManyRoadMetres) {
  ErrorCode code = ErrorCode::kInternal;
  const std::string message = error_of(long_roads(3, 0), &code);
  EXPECT_EQ(code, ErrorCode::kFormat);
  EXPECT_EQ(message, "bad.xodr: the network is too large: 270000 m of roads (at most 200000)");
}

}  // namespace
}  // namespace e2e::map
