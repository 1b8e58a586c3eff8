#pragma once
// The state of a traffic light as vehicles and cameras see it. kNone is for "no light governs this
// lane" in measurements; a light itself is always green, yellow or red.
#include <cstdint>

namespace e2e::world {

enum class LightState : std::uint8_t { kNone = 0, kGreen = 1, kYellow = 2, kRed = 3 };

// "none", "green", "yellow", "red".
const char* light_state_name(LightState state);

}  // namespace e2e::world
