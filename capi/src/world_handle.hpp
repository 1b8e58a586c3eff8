#pragma once
// The object behind e2e_world_t: a World, the expert that can drive it, the parameters of the last
// reset (for auto-reset), the reward bookkeeping and the scratch the per-step queries reuse so that
// stepping allocates nothing.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "capi/src/world_cameras.hpp"
#include "core/agents/expert_driver.hpp"
#include "core/eval/topdown_view.hpp"
#include "core/world/world.hpp"
#include "core/world/world_snapshot.hpp"
#include "e2e/e2e_world.h"

namespace e2e::capi {

// Reward of a step: route progress in metres minus a penalty per new infraction by severity.
struct RewardPenalties {
  double minor = 1, moderate = 10, severe = 25, catastrophic = 50;
};

}  // namespace e2e::capi

struct e2e_world {
  e2e::world::World world;
  std::optional<e2e::agents::ExpertDriver> expert;
  // The expert's decision for the current state, asked once per step whoever drives (so that its
  // state, a speed integral and its stop and yellow-light decisions, follows the car and its
  // label for a state does not depend on who drove there; DAgger's labeller).
  std::optional<e2e::agents::ExpertStep> decision;
  // The last reset's parameters, with their strings owned here (params.town / .weather point
  // into these).
  e2e_world_params_t params{};
  std::string town, weather;
  bool has_episode = false;  // false before the first reset and after a failed one
  e2e::capi::RewardPenalties penalties;
  double reward = 0, episode_return = 0, progress_m = 0;
  std::size_t events_seen = 0;
  e2e::world::WorldSnapshot snapshot;  // scratch for observations and vehicle queries
  std::unique_ptr<e2e::eval::TopdownView> view;
  cv::Mat frame;
  e2e::capi::WorldCameras cameras;
};

namespace e2e::capi {

// The world of a handle that has an episode; kInvalidArg for NULL, kBadState before a reset.
const e2e_world& world_with_episode(const e2e_world* w, const char* name = "world");
e2e_world& world_with_episode(e2e_world* w, const char* name = "world");

// Resets the handle's world with `p` (validated and converted); on failure the handle has no
// episode.
void reset_world(e2e_world& w, const e2e_world_params_t& p);
// A step with the caller's command / with the expert; then the reward bookkeeping.
void step_world(e2e_world& w, const e2e_control_t& control);
agents::ExpertStep step_world_expert(e2e_world& w);
// The expert's label (and what it would apply) for the state the car is in now, without stepping;
// kBadState once the episode is over.
const agents::ExpertStep& expert_decision(e2e_world& w);

e2e_control_t to_c_control(const world::VehicleControl& c);

}  // namespace e2e::capi
