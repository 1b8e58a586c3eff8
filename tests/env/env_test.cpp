// env::Env: an episode as a learner sees it. The reward is progress minus the penalties of new
// infractions; the expert's decision is asked once per step whoever drives; the episode's end is
// split into terminated and truncated; a failed reset leaves no episode; seeds follow one rule.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <optional>
#include <string>

#include "core/base/error.hpp"
#include "core/env/env.hpp"
#include "tests/env/code_of.hpp"

namespace e2e::env {
namespace {

using testing::code_of;

EnvConfig town2(std::uint64_t seed = 3) {
  EnvConfig c;
  c.episode.town = "town2";
  c.episode.seed = seed;
  c.episode.vehicles = 0;
  return c;
}

TEST(Env, HasNoEpisodeBeforeAReset) {
  Env env;
  EXPECT_FALSE(env.has_episode());
  EXPECT_FALSE(env.done());
  std::array<float, kObservationSize> obs{};
  std::string message;
  EXPECT_EQ(code_of([&] { env.observe(obs); }, &message), ErrorCode::kBadState);
  EXPECT_NE(message.find("no episode"), std::string::npos) << message;
  EXPECT_EQ(code_of([&] { env.step({}); }), ErrorCode::kBadState);
  EXPECT_EQ(code_of([&] { env.step_expert(); }), ErrorCode::kBadState);
}

TEST(Env, RewardIsProgressMinusPenaltiesAndSumsToTheReturn) {
  Env env;
  env.reset(town2());
  double sum = 0;
  const double start = env.world().measurements().route_progress_m;
  for (int i = 0; i < 200 && !env.done(); ++i) {
    env.step_expert();
    sum += env.reward();
  }
  EXPECT_NEAR(env.episode_return(), sum, 1e-9);
  // Every metre of progress is reward; each infraction costs its default penalty.
  const RewardPenalties p;
  double penalties = 0;
  for (const world::InfractionEvent& e : env.world().events())
    penalties += e.severity == world::Severity::kMinor          ? p.minor
                 : e.severity == world::Severity::kModerate     ? p.moderate
                 : e.severity == world::Severity::kSevere       ? p.severe
                 : e.severity == world::Severity::kCatastrophic ? p.catastrophic
                                                                : 0.0;
  EXPECT_NEAR(sum, env.world().measurements().route_progress_m - start - penalties, 1e-9);
  EXPECT_GT(sum, 1.0);
}

TEST(Env, AnInfractionCostsItsSeverityPenalty) {
  EnvConfig c = town2();
  c.penalties = {100, 1000, 10000, 100000};
  Env env;
  env.reset(c);
  world::VehicleControl hard_left;
  hard_left.steer = -1;
  hard_left.throttle = 1;
  double worst = 0;
  for (int i = 0; i < 400 && !env.done() && env.world().events().empty(); ++i) {
    env.step(hard_left);
    worst = std::min(worst, env.reward());
  }
  ASSERT_FALSE(env.world().events().empty()) << "full lock left never left the lane";
  const world::Severity s = env.world().events().front().severity;
  const double want = s == world::Severity::kMinor      ? 100
                      : s == world::Severity::kModerate ? 1000
                      : s == world::Severity::kSevere   ? 10000
                                                        : 100000;
  EXPECT_LT(worst, -want + 5.0);  // one step's progress is a few metres at most
}

TEST(Env, TheExpertIsAskedOncePerStepWhoeverDrives) {
  Env a, b;
  a.reset(town2(11));
  b.reset(town2(11));
  for (int i = 0; i < 150; ++i) {
    const agents::ExpertStep& label = a.expert_decision();
    EXPECT_EQ(&label, &a.expert_decision()) << "asked twice for one state";
    const world::VehicleControl applied = label.applied;
    a.step(applied);  // the caller drives what the expert would have
    b.step_expert();
  }
  EXPECT_EQ(a.world().state_hash(), b.world().state_hash());
}

TEST(Env, TheTimeLimitTruncatesAndAnythingElseTerminates) {
  EnvConfig c = town2();
  c.episode.time_limit_s = 1.0;
  Env env;
  env.reset(c);
  while (!env.done()) env.step_expert();
  EXPECT_TRUE(env.truncated());
  EXPECT_FALSE(env.terminated());
  std::string message;
  EXPECT_EQ(code_of([&] { env.step({}); }, &message), ErrorCode::kBadState);
  EXPECT_NE(message.find("episode is over (time_limit)"), std::string::npos) << message;
  EXPECT_EQ(code_of([&] { env.expert_decision(); }), ErrorCode::kBadState);

  EnvConfig crash = town2();
  crash.episode.end_on_collision = true;
  env.reset(crash);
  world::VehicleControl into_the_curb;
  into_the_curb.steer = 1;
  into_the_curb.throttle = 1;
  for (int i = 0; i < 2000 && !env.done(); ++i) env.step(into_the_curb);
  ASSERT_TRUE(env.done());
  EXPECT_FALSE(env.truncated());
  EXPECT_TRUE(env.terminated());
}

TEST(Env, AFailedResetLeavesNoEpisode) {
  Env env;
  env.reset(town2());
  EnvConfig bad = town2();
  bad.episode.town = "no-such-town";
  EXPECT_TRUE(code_of([&] { env.reset(bad); }).has_value());
  EXPECT_FALSE(env.has_episode());
  EXPECT_EQ(code_of([&] { env.step_expert(); }), ErrorCode::kBadState);
  EnvConfig negative = town2();
  negative.penalties.severe = -1;
  std::string message;
  EXPECT_EQ(code_of([&] { env.reset(negative); }, &message), ErrorCode::kInvalidArg);
  EXPECT_NE(message.find("severe penalty"), std::string::npos) << message;
  env.reset(town2());
  EXPECT_TRUE(env.has_episode());
}

TEST(Env, TheObservationIsTheWorldsStateInItsBounds) {
  Env env;
  env.reset(town2());
  for (int i = 0; i < 100; ++i) env.step_expert();
  std::array<float, kObservationSize> obs{};
  env.observe(obs);
  const world::Measurements& m = env.world().measurements();
  EXPECT_FLOAT_EQ(obs[kObsSpeed], static_cast<float>(m.speed_kmh / 100.0));
  EXPECT_FLOAT_EQ(obs[kObsSpeedLimit], static_cast<float>(m.speed_limit_kmh / 100.0));
  EXPECT_FLOAT_EQ(obs[kObsCommand + static_cast<int>(m.command)], 1.0f);
  EXPECT_FLOAT_EQ(obs[kObsRouteProgress], static_cast<float>(m.route_progress));
  EXPECT_FLOAT_EQ(obs[kObsLeadDistance], 1.0f);  // no traffic
  const ObservationBounds& b = observation_bounds();
  for (int i = 0; i < kObservationSize; ++i) {
    EXPECT_GE(obs[static_cast<std::size_t>(i)], b.low[static_cast<std::size_t>(i)]) << i;
    EXPECT_LE(obs[static_cast<std::size_t>(i)], b.high[static_cast<std::size_t>(i)]) << i;
  }
  std::array<float, kObservationSize - 1> short_buffer{};
  EXPECT_EQ(code_of([&] { env.observe(short_buffer); }), ErrorCode::kInvalidArg);
}

TEST(Env, ALeadVehicleIsTheNearestAheadInTheLane) {
  EnvConfig c = town2(5);
  c.episode.vehicles = 40;
  Env env;
  env.reset(c);
  bool seen = false;
  for (int i = 0; i < 3000 && !env.done() && !seen; ++i) {
    env.step_expert();
    const LeadVehicle lead = lead_vehicle(env.world());
    if (lead.distance_m < 0) continue;
    seen = true;
    EXPECT_LE(lead.distance_m, 50.0);
    std::array<float, kObservationSize> obs{};
    env.observe(obs);
    EXPECT_NEAR(obs[kObsLeadDistance], lead.distance_m / 50.0, 1e-6);
  }
  EXPECT_TRUE(seen) << "no vehicle came within 50 m ahead in 150 s of town2 with 40 vehicles";
}

TEST(Env, NextEpisodeSeedIsFixedAndMoves) {
  EXPECT_EQ(next_episode_seed(7), next_episode_seed(7));
  EXPECT_NE(next_episode_seed(7), 7u);
  EXPECT_NE(next_episode_seed(7), next_episode_seed(8));
}

}  // namespace
}  // namespace e2e::env
