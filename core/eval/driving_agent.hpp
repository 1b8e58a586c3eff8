#pragma once
// What the route benchmark drives with: anything that turns a World's current state into a
// command. The autopilot is one (autopilot_agent.hpp); a trained model driver, which sees camera
// frames, will be another.
#include <cstdint>
#include <memory>
#include <string>

#include "core/world/vehicle_control.hpp"
#include "core/world/world.hpp"

namespace e2e::eval {

class DrivingAgent {
 public:
  virtual ~DrivingAgent() = default;
  // Called after every World::reset, before the first act(); seed is the episode's.
  virtual void reset(const world::World& world, std::uint64_t seed) = 0;
  // The command for the world's current state.
  virtual world::VehicleControl act(const world::World& world) = 0;
};

// An agent by name: "autopilot". Error(kInvalidArg) for anything else, saying what is available.
std::unique_ptr<DrivingAgent> make_agent(const std::string& name);

}  // namespace e2e::eval
