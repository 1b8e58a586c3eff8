#pragma once
// The object behind e2e_world_t: an env::Env (the world, its expert, cameras, observation and
// reward), the parameters of the last reset (for auto-reset) and the scratch the per-step queries
// reuse so that stepping allocates nothing. Translation only: what an episode does is core/env's.
#include <memory>
#include <string>

#include "core/env/env.hpp"
#include "core/eval/topdown_view.hpp"
#include "core/world/world_snapshot.hpp"
#include "e2e/e2e_world.h"

struct e2e_world {
  e2e::env::Env env;
  // The last reset's parameters, with their strings owned here (params.town / .weather point
  // into these).
  e2e_world_params_t params{};
  std::string town, weather;
  e2e::world::WorldSnapshot snapshot;  // scratch for vehicle queries
  std::unique_ptr<e2e::eval::TopdownView> view;
  cv::Mat frame;
};

namespace e2e::capi {

// The world of a handle that has an episode; kInvalidArg for NULL, kBadState before a reset.
const e2e_world& world_with_episode(const e2e_world* w, const char* name = "world");
e2e_world& world_with_episode(e2e_world* w, const char* name = "world");

// Resets the handle's env with `p` (validated and converted); on failure the handle has no
// episode.
void reset_world(e2e_world& w, const e2e_world_params_t& p);

world::VehicleControl from_c_control(const e2e_control_t& c);
e2e_control_t to_c_control(const world::VehicleControl& c);

}  // namespace e2e::capi
