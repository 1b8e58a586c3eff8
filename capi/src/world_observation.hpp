#pragma once
// The flat observation vector of e2e_world_observation (layout: E2E_OBS_* in e2e_world.h) and
// its bounds; every entry is clipped to its bounds so that it always lies in the declared space.
#include <array>

#include "core/world/world.hpp"
#include "e2e/e2e_world.h"

namespace e2e::capi {

struct ObservationBounds {
  std::array<float, E2E_OBS_SIZE> low, high;
};
const ObservationBounds& observation_bounds();

void write_observation(const world::World& world, float* out);

}  // namespace e2e::capi
