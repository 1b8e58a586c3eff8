#include "core/data/log_row.hpp"

#include <gtest/gtest.h>

#include "core/base/error.hpp"
#include "core/data/json_text.hpp"

namespace e2e::data {
namespace {

TEST(LogRow, HeaderHasTheIssuesColumnsInOrder) {
  EXPECT_EQ(log_header(),
            "frame,time_s,town,weather,steer,throttle,brake,speed_kmh,speed_limit_kmh,"
            "traffic_light,hlc,noise_active,recovery,x,y,yaw,lane_offset_m,route_progress,"
            "light_distance_m");
}

TEST(LogRow, RoundTripsExactly) {
  LogRow r;
  r.frame = 42;
  r.time_s = 2.1;
  r.town = "town1";
  r.weather = "ClearSunset";
  r.steer = -0.123456789012345;
  r.throttle = 0.7;
  r.brake = 0.1;
  r.speed_kmh = 27.3;
  r.speed_limit_kmh = 40;
  r.traffic_light = 3;
  r.hlc = 2;
  r.noise_active = true;
  r.recovery = true;
  r.x = 101.5;
  r.y = -3.25;
  r.yaw = 1.5707963267948966;
  r.lane_offset_m = 0.31;
  r.route_progress = 0.5;
  r.light_distance_m = 11.75;
  const LogRow back = parse_log_row(format_log_row(r), "log.csv", 2);
  EXPECT_EQ(format_log_row(back), format_log_row(r));
  EXPECT_EQ(back.steer, r.steer);
  EXPECT_EQ(back.hlc, 2);
  EXPECT_TRUE(back.noise_active);
  EXPECT_EQ(back.light_distance_m, 11.75);
}

TEST(LogRow, ReadsLogsRecordedBeforeTheLightDistance) {
  EXPECT_EQ(log_header_before_light_distance(),
            "frame,time_s,town,weather,steer,throttle,brake,speed_kmh,speed_limit_kmh,"
            "traffic_light,hlc,noise_active,recovery,x,y,yaw,lane_offset_m,route_progress");
  const LogRow old =
      parse_log_row("3,0.15,town1,ClearNoon,0.1,0.5,0,20,30,3,0,0,0,1,2,0.3,0.1,0.2", "f", 2);
  EXPECT_EQ(old.traffic_light, 3);
  EXPECT_EQ(old.light_distance_m, -1);  // unknown
}

TEST(LogRow, NegativeZeroIsWrittenAsZero) {
  LogRow r;
  r.steer = -0.0;
  r.town = r.weather = "x";
  EXPECT_EQ(format_log_row(r).substr(0, 12), "0,0,x,x,0,0,");
}

void expect_format_error(const std::string& line, const std::string& part) {
  try {
    parse_log_row(line, "rec/ep00001/log.csv", 17);
    FAIL() << "no error for " << line;
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kFormat);
    EXPECT_NE(std::string(e.what()).find("rec/ep00001/log.csv:17: "), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(LogRow, MalformedRowsNameFileLineAndColumn) {
  const std::string good = "3,0.15,town1,ClearNoon,0.1,0.5,0,20,30,1,0,0,0,1,2,0.3,0.1,0.2";
  EXPECT_NO_THROW(parse_log_row(good, "f", 1));
  expect_format_error("3,0.15,town1", "has 3 fields");
  expect_format_error("3,0.15,town1,ClearNoon,abc,0.5,0,20,30,1,0,0,0,1,2,0.3,0.1,0.2", "steer");
  expect_format_error("3,0.15,town1,ClearNoon,0.1,0.5,0,20,30,7,0,0,0,1,2,0.3,0.1,0.2",
                      "traffic_light");
  expect_format_error("3,0.15,town1,ClearNoon,1.5,0.5,0,20,30,1,0,0,0,1,2,0.3,0.1,0.2", "outside");
  expect_format_error("3,0.15,,ClearNoon,0.1,0.5,0,20,30,1,0,0,0,1,2,0.3,0.1,0.2", "town is empty");
  expect_format_error("3,0.15,town1,ClearNoon,nan,0.5,0,20,30,1,0,0,0,1,2,0.3,0.1,0.2", "steer");
}

TEST(JsonText, ParsesWhatItWritesWith64BitSeeds) {
  const std::string text = JsonObject()
                               .add("seed", std::uint64_t{18446744073709551557ull})
                               .add("name", "a \"quoted\"\nname")
                               .add("x", 0.1)
                               .add("flag", true)
                               .add_raw("list", "[1, 2, 3]")
                               .str();
  const JsonValue v = parse_json(text, "t.json");
  EXPECT_EQ(v.at("seed", "t").as_uint64("t"), 18446744073709551557ull);
  EXPECT_EQ(v.at("name", "t").as_string("t"), "a \"quoted\"\nname");
  EXPECT_EQ(v.at("x", "t").as_double("t"), 0.1);
  EXPECT_TRUE(v.at("flag", "t").boolean);
  EXPECT_EQ(v.at("list", "t").items.size(), 3u);
}

// \u escapes as Python's json.dumps writes them (ensure_ascii): a character beyond the basic
// plane is a surrogate pair and becomes one four-byte UTF-8 sequence; a lone half is an error.
TEST(JsonText, UnicodeEscapesIncludingSurrogatePairs) {
  const JsonValue v = parse_json(R"({"a": "\u00e9\u20ac\ud83d\ude97"})", "u.json");
  EXPECT_EQ(v.at("a", "u").as_string("u"), "\xC3\xA9\xE2\x82\xAC\xF0\x9F\x9A\x97");
  for (const char* bad : {R"({"a": "\ud83d"})", R"({"a": "\ud83dx"})", R"({"a": "\ude97"})",
                          R"({"a": "\ud83d\u0041"})"}) {
    try {
      parse_json(bad, "u.json");
      ADD_FAILURE() << bad;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("surrogate"), std::string::npos) << e.what();
    }
  }
}

TEST(JsonText, ErrorsNameTheSourceAndLine) {
  try {
    parse_json("{\n\"a\": 1,\n\"b\": }", "dir/meta.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kFormat);
    EXPECT_NE(std::string(e.what()).find("dir/meta.json:3:"), std::string::npos) << e.what();
  }
  try {
    parse_json("{\"a\": 1}", "m.json").at("b", "m.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing field 'b'"), std::string::npos);
  }
}

}  // namespace
}  // namespace e2e::data
