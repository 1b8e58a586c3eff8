// The expert as a labeller (e2e_world_expert_label, DAgger): its label for a state does not depend
// on who drove the car there or on how often it was asked.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "e2e/e2e.h"

namespace {

e2e_world_params_t params() {
  e2e_world_params_t p;
  EXPECT_EQ(e2e_world_default_params(&p), E2E_OK);
  p.town = "town2";
  p.vehicles = 4;
  p.seed = 3;
  p.time_limit_s = 30.0;
  return p;  // no noise: what the expert applies is its label
}

struct World {
  World() { EXPECT_EQ(e2e_world_create(&w), E2E_OK); }
  ~World() { e2e_world_destroy(w); }
  e2e_world_t* w = nullptr;
};

uint64_t hash(e2e_world_t* w) {
  uint64_t h = 0;
  EXPECT_EQ(e2e_world_state_hash(w, &h), E2E_OK);
  return h;
}

}  // namespace

TEST(ExpertLabelApi, TheLabelIsTheExpertsWhoeverDroveThere) {
  constexpr int kSteps = 200;
  const e2e_world_params_t p = params();
  // The expert drives: its labels step by step.
  World a;
  ASSERT_EQ(e2e_world_reset(a.w, &p), E2E_OK) << e2e_last_error();
  std::vector<e2e_control_t> labels(kSteps);
  for (int t = 0; t < kSteps; ++t)
    ASSERT_EQ(e2e_world_step_expert(a.w, &labels[t], nullptr), E2E_OK) << e2e_last_error();
  // The caller drives the same commands with e2e_world_step and asks the expert only every 10th
  // step: the expert still followed the car in between, so its labels are the same.
  World b;
  ASSERT_EQ(e2e_world_reset(b.w, &p), E2E_OK);
  int asked = 0;
  for (int t = 0; t < kSteps; ++t) {
    if (t % 10 == 0) {
      e2e_control_t label{}, applied{}, again{};
      int32_t noisy = -1;
      ASSERT_EQ(e2e_world_expert_label(b.w, &label, &applied, &noisy), E2E_OK) << e2e_last_error();
      ASSERT_EQ(e2e_world_expert_label(b.w, &again, nullptr, nullptr), E2E_OK);
      EXPECT_EQ(label.steer, labels[t].steer) << t;
      EXPECT_EQ(label.throttle, labels[t].throttle) << t;
      EXPECT_EQ(label.brake, labels[t].brake) << t;
      EXPECT_EQ(applied.steer, label.steer) << t;  // no noise
      EXPECT_EQ(noisy, 0);
      EXPECT_EQ(again.steer, label.steer) << "asking twice in a step changed the answer";
      EXPECT_EQ(again.throttle, label.throttle);
      ++asked;
    }
    ASSERT_EQ(e2e_world_step(b.w, &labels[t]), E2E_OK) << e2e_last_error();
  }
  EXPECT_EQ(asked, kSteps / 10);
  EXPECT_EQ(hash(a.w), hash(b.w));
  // Some label moved: the test compares driving, not a standing car.
  bool moved = false;
  for (const e2e_control_t& c : labels) moved = moved || c.throttle > 0.1;
  EXPECT_TRUE(moved);
}

TEST(ExpertLabelApi, ErrorsNameTheProblem) {
  EXPECT_EQ(e2e_world_expert_label(nullptr, nullptr, nullptr, nullptr), E2E_ERR_INVALID_ARG);
  World w;
  e2e_control_t label{};
  EXPECT_EQ(e2e_world_expert_label(w.w, &label, nullptr, nullptr), E2E_ERR_BAD_STATE);
  // Once the episode is over the expert cannot say how to rejoin the route.
  e2e_world_params_t p = params();
  p.time_limit_s = 0.2;
  ASSERT_EQ(e2e_world_reset(w.w, &p), E2E_OK);
  e2e_world_status_t s;
  s.struct_size = sizeof s;
  for (int t = 0; t < 100; ++t) {
    ASSERT_EQ(e2e_world_get_status(w.w, &s), E2E_OK);
    if (s.done) break;
    ASSERT_EQ(e2e_world_step_expert(w.w, nullptr, nullptr), E2E_OK);
  }
  ASSERT_EQ(e2e_world_get_status(w.w, &s), E2E_OK);
  ASSERT_TRUE(s.done);
  EXPECT_EQ(e2e_world_expert_label(w.w, &label, nullptr, nullptr), E2E_ERR_BAD_STATE);
  EXPECT_NE(std::string(e2e_last_error()).find("episode is over"), std::string::npos)
      << e2e_last_error();
}
