#include "core/world/light_state.hpp"

namespace e2e::world {

const char* light_state_name(LightState state) {
  switch (state) {
    case LightState::kNone:
      return "none";
    case LightState::kGreen:
      return "green";
    case LightState::kYellow:
      return "yellow";
    case LightState::kRed:
      return "red";
  }
  return "none";
}

}  // namespace e2e::world
