// The world ABI as a user sees it, through libe2edrive.so: every error path of the issue, the
// clamp rule, determinism by state hash, the size-query conventions, step_many and auto-reset.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "e2e/e2e.h"

namespace {

// A small, short episode: town2 with a few vehicles and a time limit.
e2e_world_params_t small_params(uint64_t seed = 1, double time_limit_s = 10.0) {
  e2e_world_params_t p;
  EXPECT_EQ(e2e_world_default_params(&p), E2E_OK);
  p.town = "town2";
  p.vehicles = 4;
  p.seed = seed;
  p.time_limit_s = time_limit_s;
  return p;
}

class WorldApi : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_EQ(e2e_world_create(&world_), E2E_OK); }
  void TearDown() override { EXPECT_EQ(e2e_world_destroy(world_), E2E_OK); }
  void reset(const e2e_world_params_t& p) {
    ASSERT_EQ(e2e_world_reset(world_, &p), E2E_OK) << e2e_last_error();
  }
  e2e_measurements_t measurements() {
    e2e_measurements_t m;
    m.struct_size = sizeof m;
    EXPECT_EQ(e2e_world_get_measurements(world_, &m), E2E_OK) << e2e_last_error();
    return m;
  }
  e2e_world_status_t status() {
    e2e_world_status_t s;
    s.struct_size = sizeof s;
    EXPECT_EQ(e2e_world_get_status(world_, &s), E2E_OK) << e2e_last_error();
    return s;
  }
  e2e_world_t* world_ = nullptr;
};

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

TEST(WorldApiHandles, DestroyNullIsANoOp) {
  EXPECT_EQ(e2e_world_destroy(nullptr), E2E_OK);
}

TEST(WorldApiHandles, NullHandleIsInvalidArgument) {
  e2e_world_params_t p = small_params();
  e2e_control_t c{};
  e2e_measurements_t m;
  m.struct_size = sizeof m;
  uint64_t h = 0;
  EXPECT_EQ(e2e_world_reset(nullptr, &p), E2E_ERR_INVALID_ARG);
  EXPECT_TRUE(contains(e2e_last_error(), "world is NULL")) << e2e_last_error();
  EXPECT_EQ(e2e_world_step(nullptr, &c), E2E_ERR_INVALID_ARG);
  EXPECT_EQ(e2e_world_step_expert(nullptr, nullptr, nullptr), E2E_ERR_INVALID_ARG);
  EXPECT_EQ(e2e_world_get_measurements(nullptr, &m), E2E_ERR_INVALID_ARG);
  EXPECT_EQ(e2e_world_state_hash(nullptr, &h), E2E_ERR_INVALID_ARG);
  EXPECT_EQ(e2e_world_create(nullptr), E2E_ERR_INVALID_ARG);
}

TEST_F(WorldApi, EverythingBeforeResetIsBadState) {
  e2e_control_t c{};
  uint64_t h = 0;
  float obs[E2E_OBS_SIZE];
  EXPECT_EQ(e2e_world_step(world_, &c), E2E_ERR_BAD_STATE);
  EXPECT_TRUE(contains(e2e_last_error(), "e2e_world_reset first")) << e2e_last_error();
  EXPECT_EQ(e2e_world_step_expert(world_, nullptr, nullptr), E2E_ERR_BAD_STATE);
  EXPECT_EQ(e2e_world_state_hash(world_, &h), E2E_ERR_BAD_STATE);
  EXPECT_EQ(e2e_world_observation(world_, obs, E2E_OBS_SIZE, nullptr), E2E_ERR_BAD_STATE);
  size_t n = 0;
  EXPECT_EQ(e2e_world_vehicles(world_, nullptr, 0, &n), E2E_ERR_BAD_STATE);
}

TEST_F(WorldApi, UnknownTownAndWeatherListTheValidNames) {
  e2e_world_params_t p = small_params();
  p.town = "town9";
  EXPECT_EQ(e2e_world_reset(world_, &p), E2E_ERR_INVALID_ARG);
  EXPECT_TRUE(contains(e2e_last_error(), "town1, town2")) << e2e_last_error();
  p = small_params();
  p.weather = "Sunny";
  EXPECT_EQ(e2e_world_reset(world_, &p), E2E_ERR_INVALID_ARG);
  EXPECT_TRUE(contains(e2e_last_error(), "ClearNoon")) << e2e_last_error();
  // A failed reset leaves no episode behind.
  EXPECT_EQ(e2e_world_step_expert(world_, nullptr, nullptr), E2E_ERR_BAD_STATE);
  p = small_params();
  p.route = 7;
  EXPECT_EQ(e2e_world_reset(world_, &p), E2E_ERR_INVALID_ARG);
  EXPECT_TRUE(contains(e2e_last_error(), "params.route")) << e2e_last_error();
  p = small_params();
  p.noise_max_steer = -1;
  EXPECT_EQ(e2e_world_reset(world_, &p), E2E_ERR_INVALID_ARG);
}

TEST_F(WorldApi, ParamsStructSizeRules) {
  e2e_world_params_t p = small_params();
  p.struct_size = sizeof p + 8;
  EXPECT_EQ(e2e_world_reset(world_, &p), E2E_ERR_ABI_MISMATCH);
  p.struct_size = 0;
  EXPECT_EQ(e2e_world_reset(world_, &p), E2E_ERR_INVALID_ARG);
  // An older, shorter struct keeps the defaults of what it lacks (here: the reward penalties).
  p = small_params();
  p.struct_size = offsetof(e2e_world_params_t, penalty_minor);
  reset(p);
}

TEST_F(WorldApi, NanControlNamesTheFieldAndRangeIsClamped) {
  reset(small_params());
  e2e_control_t c{0.0, NAN, 0.0, 0, 0};
  EXPECT_EQ(e2e_world_step(world_, &c), E2E_ERR_INVALID_ARG);
  EXPECT_TRUE(contains(e2e_last_error(), "control.throttle")) << e2e_last_error();
  c = {0.0, 0.0, INFINITY, 0, 0};
  EXPECT_EQ(e2e_world_step(world_, &c), E2E_ERR_INVALID_ARG);
  EXPECT_TRUE(contains(e2e_last_error(), "control.brake")) << e2e_last_error();
  EXPECT_EQ(measurements().step, 0u);  // rejected commands do not step
  c = {-3.0, 2.0, -1.0, 0, 0};
  ASSERT_EQ(e2e_world_step(world_, &c), E2E_OK) << e2e_last_error();
  const e2e_measurements_t m = measurements();
  EXPECT_EQ(m.step, 1u);
  EXPECT_EQ(m.control.steer, -1.0);
  EXPECT_EQ(m.control.throttle, 1.0);
  EXPECT_EQ(m.control.brake, 0.0);
  EXPECT_EQ(e2e_world_step(world_, nullptr), E2E_ERR_INVALID_ARG);
}

TEST_F(WorldApi, ExpertEpisodeEndsOnTheTimeLimitThenStepIsBadState) {
  reset(small_params(2, 5.0));
  e2e_control_t label{};
  int32_t noisy = -1;
  int steps = 0;
  while (!status().done) {
    ASSERT_EQ(e2e_world_step_expert(world_, &label, &noisy), E2E_OK) << e2e_last_error();
    ++steps;
  }
  EXPECT_EQ(steps, 100);  // 5 s at 20 Hz
  EXPECT_EQ(noisy, 0);
  const e2e_world_status_t s = status();
  EXPECT_EQ(s.status, E2E_EPISODE_TIME_LIMIT);
  EXPECT_TRUE(s.truncated);
  EXPECT_FALSE(s.terminated);
  EXPECT_STREQ(e2e_episode_status_name(s.status), "time_limit");
  const e2e_measurements_t m = measurements();
  EXPECT_GT(m.speed_kmh, 5.0);
  EXPECT_GT(m.route_progress_m, 5.0);
  // The reward of the episode is its progress when nothing went wrong.
  EXPECT_NEAR(s.episode_return, m.route_progress_m, 1e-6);
  e2e_world_score_t score;
  score.struct_size = sizeof score;
  ASSERT_EQ(e2e_world_get_score(world_, &score), E2E_OK);
  EXPECT_FALSE(score.completed);
  EXPECT_NEAR(score.route_completion, m.route_progress, 1e-9);
  EXPECT_EQ(score.penalty, 1.0);
  EXPECT_EQ(e2e_world_step_expert(world_, nullptr, nullptr), E2E_ERR_BAD_STATE);
  EXPECT_TRUE(contains(e2e_last_error(), "episode is over (time_limit)")) << e2e_last_error();
}

TEST_F(WorldApi, SameSeedSameHashesOtherSeedDiffers) {
  e2e_world_t* other = nullptr;
  ASSERT_EQ(e2e_world_create(&other), E2E_OK);
  auto hashes = [](e2e_world_t* w, uint64_t seed) {
    e2e_world_params_t p = small_params(seed, 30.0);
    EXPECT_EQ(e2e_world_reset(w, &p), E2E_OK);
    std::vector<uint64_t> out;
    for (int i = 0; i < 60; ++i) {
      EXPECT_EQ(e2e_world_step_expert(w, nullptr, nullptr), E2E_OK);
      uint64_t h = 0;
      EXPECT_EQ(e2e_world_state_hash(w, &h), E2E_OK);
      out.push_back(h);
    }
    return out;
  };
  const auto a = hashes(world_, 5);
  EXPECT_EQ(a, hashes(other, 5));
  EXPECT_NE(a, hashes(other, 6));
  EXPECT_EQ(e2e_world_destroy(other), E2E_OK);
}

TEST_F(WorldApi, ObservationSizeQueryBoundsAndLayout) {
  reset(small_params());
  size_t needed = 0;
  ASSERT_EQ(e2e_world_observation(world_, nullptr, 0, &needed), E2E_OK);
  EXPECT_EQ(needed, static_cast<size_t>(E2E_OBS_SIZE));
  std::vector<float> obs(E2E_OBS_SIZE), low(E2E_OBS_SIZE), high(E2E_OBS_SIZE);
  EXPECT_EQ(e2e_world_observation(world_, obs.data(), 3, &needed), E2E_ERR_BUFFER_TOO_SMALL);
  ASSERT_EQ(e2e_world_observation_bounds(low.data(), high.data(), low.size(), nullptr), E2E_OK);
  for (int i = 0; i < 40; ++i) {
    ASSERT_EQ(e2e_world_step_expert(world_, nullptr, nullptr), E2E_OK);
    ASSERT_EQ(e2e_world_observation(world_, obs.data(), obs.size(), nullptr), E2E_OK);
    for (int k = 0; k < E2E_OBS_SIZE; ++k) {
      EXPECT_GE(obs[k], low[k]) << k;
      EXPECT_LE(obs[k], high[k]) << k;
    }
  }
  const e2e_measurements_t m = measurements();
  EXPECT_FLOAT_EQ(obs[E2E_OBS_SPEED], static_cast<float>(m.speed_kmh / 100.0));
  float hot = 0;
  for (int k = 0; k < 4; ++k) hot += obs[E2E_OBS_COMMAND + k];
  EXPECT_EQ(hot, 1.0f);
  EXPECT_EQ(obs[E2E_OBS_COMMAND + m.command], 1.0f);
  EXPECT_EQ(obs[E2E_OBS_LIGHT + m.light_state], 1.0f);
}

TEST_F(WorldApi, SizeQueriesOfVehiclesLightsEventsAndPicture) {
  reset(small_params());
  size_t n = 0;
  ASSERT_EQ(e2e_world_vehicles(world_, nullptr, 0, &n), E2E_OK);
  EXPECT_EQ(n, 5u);  // the ego and 4 vehicles
  std::vector<e2e_vehicle_pose_t> vs(n);
  EXPECT_EQ(e2e_world_vehicles(world_, vs.data(), 2, &n), E2E_ERR_BUFFER_TOO_SMALL);
  ASSERT_EQ(e2e_world_vehicles(world_, vs.data(), vs.size(), &n), E2E_OK);
  EXPECT_TRUE(vs[0].ego);
  EXPECT_EQ(vs[0].id, 0);
  EXPECT_NEAR(vs[0].x, measurements().x, 1e-9);

  ASSERT_EQ(e2e_world_lights(world_, nullptr, 0, &n), E2E_OK);
  ASSERT_GT(n, 0u);
  std::vector<e2e_light_t> lights(n);
  ASSERT_EQ(e2e_world_lights(world_, lights.data(), n, &n), E2E_OK);
  // A short buffer gets nothing (the ABI's one rule), for vehicles and lights alike.
  lights[0].state = -7;
  EXPECT_EQ(e2e_world_lights(world_, lights.data(), n - 1, &n), E2E_ERR_BUFFER_TOO_SMALL);
  EXPECT_EQ(lights[0].state, -7);
  ASSERT_EQ(e2e_world_lights(world_, lights.data(), n, &n), E2E_OK);
  vs[0].id = -7;
  EXPECT_EQ(e2e_world_vehicles(world_, vs.data(), vs.size() - 1, &n), E2E_ERR_BUFFER_TOO_SMALL);
  EXPECT_EQ(vs[0].id, -7);
  ASSERT_EQ(e2e_world_lights(world_, nullptr, 0, &n), E2E_OK);
  for (const auto& l : lights) EXPECT_TRUE(l.state >= E2E_LIGHT_GREEN && l.state <= E2E_LIGHT_RED);

  ASSERT_EQ(e2e_world_events(world_, 0, nullptr, 0, &n), E2E_OK);
  EXPECT_EQ(n, 0u);
  EXPECT_EQ(e2e_world_events(world_, 0, nullptr, 0, nullptr), E2E_ERR_INVALID_ARG);
  // Driven off the road there are events; a short buffer gets none of them (the ABI's one rule).
  e2e_control_t hard_right{};
  hard_right.steer = 1.0;
  hard_right.throttle = 1.0;
  for (int t = 0; t < 400 && n < 2; ++t) {
    e2e_world_status_t st;
    st.struct_size = sizeof st;
    ASSERT_EQ(e2e_world_get_status(world_, &st), E2E_OK);
    if (st.done) break;
    ASSERT_EQ(e2e_world_step(world_, &hard_right), E2E_OK) << e2e_last_error();
    ASSERT_EQ(e2e_world_events(world_, 0, nullptr, 0, &n), E2E_OK);
  }
  ASSERT_GE(n, 2u);
  std::vector<e2e_infraction_event_t> events(n);
  events[0].kind = -7;
  EXPECT_EQ(e2e_world_events(world_, 0, events.data(), n - 1, &n), E2E_ERR_BUFFER_TOO_SMALL);
  EXPECT_EQ(events[0].kind, -7);
  ASSERT_EQ(e2e_world_events(world_, 0, events.data(), n, &n), E2E_OK);
  EXPECT_NE(events[0].kind, -7);

  size_t bytes = 0;
  int32_t w = 0, h = 0;
  ASSERT_EQ(e2e_world_draw_topdown(world_, 1.0, nullptr, 0, &bytes, &w, &h), E2E_OK);
  EXPECT_EQ(bytes, static_cast<size_t>(w) * static_cast<size_t>(h) * 3);
  std::vector<uint8_t> pixels(bytes);
  EXPECT_EQ(
      e2e_world_draw_topdown(world_, 1.0, pixels.data(), bytes - 1, nullptr, nullptr, nullptr),
      E2E_ERR_BUFFER_TOO_SMALL);
  ASSERT_EQ(e2e_world_draw_topdown(world_, 1.0, pixels.data(), bytes, nullptr, nullptr, nullptr),
            E2E_OK);
  EXPECT_EQ(e2e_world_draw_topdown(world_, NAN, nullptr, 0, &bytes, &w, &h), E2E_ERR_INVALID_ARG);
  EXPECT_EQ(e2e_world_draw_topdown(world_, 50.0, nullptr, 0, &bytes, &w, &h), E2E_ERR_INVALID_ARG);
}

TEST_F(WorldApi, CountersStartAtZeroAndNamesAreStable) {
  reset(small_params());
  e2e_world_counters_t c;
  c.struct_size = sizeof c;
  ASSERT_EQ(e2e_world_get_counters(world_, &c), E2E_OK);
  for (int k = 0; k < E2E_INFRACTION_KIND_CAPACITY; ++k) EXPECT_EQ(c.by_kind[k], 0);
  EXPECT_EQ(c.minor + c.moderate + c.severe + c.catastrophic, 0);
  EXPECT_STREQ(e2e_infraction_name(E2E_INFRACTION_RED_LIGHT_RUN), "red_light_run");
  EXPECT_STREQ(e2e_infraction_name(99), "unknown");
  EXPECT_STREQ(e2e_severity_name(E2E_SEVERITY_CATASTROPHIC), "catastrophic");
}

TEST(WorldApiStepMany, AutoResetAndErrorsNameTheWorld) {
  constexpr size_t kN = 3;
  e2e_world_t* worlds[kN];
  for (auto& w : worlds) {
    ASSERT_EQ(e2e_world_create(&w), E2E_OK);
    const e2e_world_params_t p = small_params(7, 1.0);  // 20 steps
    ASSERT_EQ(e2e_world_reset(w, &p), E2E_OK);
  }
  std::vector<float> obs(kN * E2E_OBS_SIZE), final_obs(kN * E2E_OBS_SIZE);
  double rewards[kN];
  uint8_t term[kN], trunc[kN], ended[kN];
  e2e_step_many_params_t sp;
  ASSERT_EQ(e2e_step_many_default_params(&sp), E2E_OK);
  sp.threads = 2;
  sp.auto_reset = 1;
  sp.observations = obs.data();
  sp.final_observations = final_obs.data();
  sp.rewards = rewards;
  sp.terminated = term;
  sp.truncated = trunc;
  sp.ended = ended;
  for (int step = 1; step <= 20; ++step) {
    ASSERT_EQ(e2e_world_step_many(worlds, nullptr, kN, &sp), E2E_OK) << e2e_last_error();
    for (size_t i = 0; i < kN; ++i) {
      EXPECT_EQ(ended[i], step == 20 ? 1 : 0);
      EXPECT_EQ(trunc[i], step == 20 ? 1 : 0);
      EXPECT_EQ(term[i], 0);
    }
  }
  // Reset with the successor seed: a fresh episode at step 0.
  uint64_t next = 0;
  ASSERT_EQ(e2e_world_next_seed(7, &next), E2E_OK);
  EXPECT_NE(next, 7u);
  e2e_measurements_t m;
  m.struct_size = sizeof m;
  ASSERT_EQ(e2e_world_get_measurements(worlds[1], &m), E2E_OK);
  EXPECT_EQ(m.step, 0u);
  EXPECT_EQ(obs[E2E_OBS_SIZE + E2E_OBS_SPEED], 0.0f);
  EXPECT_GT(final_obs[E2E_OBS_SIZE + E2E_OBS_SPEED], 0.0f);

  e2e_control_t controls[kN] = {{0, 0.5, 0, 0, 0}, {0, 0.5, 0, 0, 0}, {NAN, 0, 0, 0, 0}};
  EXPECT_EQ(e2e_world_step_many(worlds, controls, kN, &sp), E2E_ERR_INVALID_ARG);
  EXPECT_TRUE(contains(e2e_last_error(), "worlds[2]: control.steer")) << e2e_last_error();
  sp.threads = -1;
  EXPECT_EQ(e2e_world_step_many(worlds, controls, kN, &sp), E2E_ERR_INVALID_ARG);
  // One world twice (two threads would step it at once) or a NULL one: refused before any step.
  sp.threads = 2;
  ASSERT_EQ(e2e_world_get_measurements(worlds[0], &m), E2E_OK);
  const uint64_t before = m.step;
  e2e_world_t* twice[kN] = {worlds[0], worlds[1], worlds[0]};
  EXPECT_EQ(e2e_world_step_many(twice, nullptr, kN, &sp), E2E_ERR_INVALID_ARG);
  EXPECT_TRUE(contains(e2e_last_error(), "worlds[0] and worlds[2] are the same world"))
      << e2e_last_error();
  ASSERT_EQ(e2e_world_get_measurements(worlds[0], &m), E2E_OK);
  EXPECT_EQ(m.step, before);
  e2e_world_t* with_null[kN] = {worlds[0], nullptr, worlds[2]};
  EXPECT_EQ(e2e_world_step_many(with_null, nullptr, kN, &sp), E2E_ERR_INVALID_ARG);
  EXPECT_TRUE(contains(e2e_last_error(), "worlds[1]")) << e2e_last_error();
  for (auto* w : worlds) EXPECT_EQ(e2e_world_destroy(w), E2E_OK);
}

TEST(EvalApi, OneShortRunAndItsErrors) {
  e2e_eval_params_t p;
  ASSERT_EQ(e2e_eval_default_params(&p), E2E_OK);
  p.town = "town2";
  p.runs = 2;
  p.vehicles = 2;
  p.time_limit_s = 5.0;
  p.weathers = "CloudyNoon, ClearSunset";
  e2e_eval_t* eval = nullptr;
  ASSERT_EQ(e2e_eval_run(&p, &eval), E2E_OK) << e2e_last_error();
  e2e_eval_summary_t s;
  s.struct_size = sizeof s;
  ASSERT_EQ(e2e_eval_get_summary(eval, &s), E2E_OK);
  EXPECT_EQ(s.runs, 2);
  EXPECT_EQ(s.completions, 0);
  EXPECT_GT(s.route_completion_mean, 0.0);
  e2e_eval_run_result_t r;
  r.struct_size = sizeof r;
  ASSERT_EQ(e2e_eval_get_run(eval, 1, &r), E2E_OK);
  EXPECT_STREQ(r.weather, "ClearSunset");
  EXPECT_EQ(r.status, E2E_EPISODE_TIME_LIMIT);
  EXPECT_NEAR(r.driving_score, r.route_completion * r.penalty, 1e-12);
  EXPECT_EQ(e2e_eval_get_run(eval, 2, &r), E2E_ERR_INVALID_ARG);
  EXPECT_EQ(e2e_eval_destroy(eval), E2E_OK);
  EXPECT_EQ(e2e_eval_destroy(nullptr), E2E_OK);

  p.agent = "runs/best.e2e";  // a checkpoint path that is not there (eval_api_test.cpp: more)
  EXPECT_EQ(e2e_eval_run(&p, &eval), E2E_ERR_IO);
  EXPECT_TRUE(contains(e2e_last_error(), "runs/best.e2e")) << e2e_last_error();
  p.agent = "autopilot";
  p.weathers = "ClearNoon,Foggy";
  EXPECT_EQ(e2e_eval_run(&p, &eval), E2E_ERR_INVALID_ARG);
  EXPECT_TRUE(contains(e2e_last_error(), "Foggy")) << e2e_last_error();
}
