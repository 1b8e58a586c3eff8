#include "core/eval/benchmark_json.hpp"

#include <gtest/gtest.h>

#include "core/data/json_text.hpp"

namespace e2e::eval {
namespace {

using data::parse_json;

BenchmarkResult two_runs() {
  BenchmarkResult b;
  for (int i = 0; i < 2; ++i) {
    RunResult r;
    r.index = i;
    r.seed = 0xFFFFFFFFFFFFFFF0ull + static_cast<std::uint64_t>(i);  // 64 bits, exactly
    r.weather = i ? "ClearSunset" : "ClearNoon";
    r.status = i ? world::EpisodeStatus::kStuck : world::EpisodeStatus::kCompleted;
    r.completed = i == 0;
    r.route_completion = i ? 0.25 : 1.0;
    r.failures.catastrophic = i;
    r.infractions[static_cast<std::size_t>(world::InfractionKind::kRedLightRun)] = i;
    r.trajectory = {-1.64f, 154.8612f, 2.0f, 3.005f};
    if (i) {
      world::InfractionEvent e;
      e.kind = world::InfractionKind::kRedLightRun;
      e.severity = world::Severity::kCatastrophic;
      e.time_s = 12.3456;
      e.ego_speed_kmh = 27.46;
      e.light_red_s = 0.3499;
      b.runs.push_back(r);
      b.runs.back().events.push_back(e);
      world::InfractionEvent touch;
      touch.kind = world::InfractionKind::kLaneLineTouch;
      touch.severity = world::Severity::kMinor;
      b.runs.back().events.push_back(touch);
      continue;
    }
    b.runs.push_back(r);
  }
  b.summary = summarize(b.runs);
  return b;
}

TEST(BenchmarkJson, HoldsTheRunsAndTheSummaryAsEvaluateWritesThem) {
  const data::JsonValue v = parse_json(benchmark_result_json(two_runs()), "json");
  ASSERT_EQ(v.at("runs", "").items.size(), 2u);
  const data::JsonValue& stuck = v.at("runs", "").items[1];
  EXPECT_EQ(stuck.at("seed", "").as_uint64(""), 0xFFFFFFFFFFFFFFF1ull);
  EXPECT_EQ(stuck.at("weather", "").as_string(""), "ClearSunset");
  EXPECT_EQ(stuck.at("status", "").as_string(""), "stuck");
  EXPECT_FALSE(stuck.at("completed", "").boolean);
  EXPECT_EQ(stuck.at("failures", "").at("catastrophic", "").as_int(""), 1);
  EXPECT_EQ(stuck.at("infractions", "").at("red_light_run", "").as_int(""), 1);
  // Positions to the centimetre, printed as the decimal (not -1.6400000000000001).
  const data::JsonValue& first = stuck.at("trajectory", "").items[0];
  EXPECT_EQ(first.items[0].text, "-1.64");
  EXPECT_EQ(first.items[1].text, "154.86");
  ASSERT_EQ(stuck.at("events", "").items.size(), 2u);
  const data::JsonValue& e = stuck.at("events", "").items[0];
  EXPECT_EQ(e.at("kind", "").as_string(""), "red_light_run");
  EXPECT_EQ(e.at("severity", "").as_string(""), "catastrophic");
  EXPECT_EQ(e.at("time_s", "").text, "12.35");
  EXPECT_EQ(e.at("ego_speed_kmh", "").text, "27.5");
  EXPECT_EQ(e.at("light_red_s", "").text, "0.35");  // red-light runs only
  EXPECT_FALSE(stuck.at("events", "").items[1].has("light_red_s"));
  const data::JsonValue& s = v.at("summary", "");
  EXPECT_EQ(s.at("runs", "").as_int(""), 2);
  EXPECT_EQ(s.at("completions", "").as_int(""), 1);
  EXPECT_EQ(s.at("route_completion_mean", "").as_double(""), 0.625);
  EXPECT_EQ(s.at("failures_per_run", "").at("catastrophic", "").as_double(""), 0.5);
  EXPECT_EQ(s.at("infractions_per_run", "").at("red_light_run", "").as_double(""), 0.5);
  EXPECT_FALSE(v.has("video_frames"));
  EXPECT_EQ(
      parse_json(benchmark_result_json(two_runs(), 7), "json").at("video_frames", "").as_int(""),
      7);
}

}  // namespace
}  // namespace e2e::eval
