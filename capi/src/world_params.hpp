#pragma once
// e2e_world_params_t <-> the env's episode, noise, reward and camera settings.
#include "core/env/env.hpp"
#include "e2e/e2e_world.h"

namespace e2e::capi {

e2e_world_params_t default_world_params();
// The caller's parameters over the defaults: a smaller (older) struct_size keeps the defaults of
// the fields it lacks; a larger one is kAbiMismatch.
e2e_world_params_t read_world_params(const e2e_world_params_t* params, const char* name);

// Checks what the engine does not (enums, strings, penalties, camera fields) and converts;
// kInvalidArg naming the params field.
env::EnvConfig env_config(const e2e_world_params_t& p);

}  // namespace e2e::capi
