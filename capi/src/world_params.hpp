#pragma once
// e2e_world_params_t <-> the engine's episode, noise and reward settings.
#include "capi/src/world_handle.hpp"
#include "core/agents/noise_injector.hpp"
#include "core/world/episode_config.hpp"
#include "e2e/e2e_world.h"

namespace e2e::capi {

e2e_world_params_t default_world_params();
// The caller's parameters over the defaults: a smaller (older) struct_size keeps the defaults of
// the fields it lacks; a larger one is kAbiMismatch.
e2e_world_params_t read_world_params(const e2e_world_params_t* params, const char* name);

struct EpisodeSettings {
  world::EpisodeConfig config;
  agents::NoiseParams noise;
  RewardPenalties penalties;
};

// Checks what the engine does not (enums, strings, penalties) and converts; kInvalidArg naming
// the field.
EpisodeSettings episode_settings(const e2e_world_params_t& p);
// The camera fields, checked (kInvalidArg naming the field).
CameraSettings camera_settings(const e2e_world_params_t& p);

}  // namespace e2e::capi
