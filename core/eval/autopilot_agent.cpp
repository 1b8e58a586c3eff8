#include "core/eval/autopilot_agent.hpp"

namespace e2e::eval {

void AutopilotAgent::reset(const world::World& world, std::uint64_t) {
  autopilot_.reset(world);
}

world::VehicleControl AutopilotAgent::act(const world::World& world) {
  return autopilot_.control(world);
}

}  // namespace e2e::eval
