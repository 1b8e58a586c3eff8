#pragma once
// What the route benchmark drives with: anything that turns a World's current state into a
// command. The autopilot is one (autopilot_agent.hpp); a trained model driving from the centre
// camera is another (model_agent.hpp).
#include <cstdint>
#include <memory>
#include <string>

#include "core/agents/model_driver.hpp"
#include "core/world/vehicle_control.hpp"
#include "core/world/world.hpp"

namespace e2e::eval {

// An RGB image an agent sees (height x width x 3, row 0 at the top); rgb is null before the first
// act() of an episode, width and height are known from the start.
struct CameraFrame {
  const std::uint8_t* rgb = nullptr;
  int width = 0, height = 0;
};

class DrivingAgent {
 public:
  virtual ~DrivingAgent() = default;
  // Called after every World::reset, before the first act(); seed is the episode's.
  virtual void reset(const world::World& world, std::uint64_t seed) = 0;
  // The command for the world's current state.
  virtual world::VehicleControl act(const world::World& world) = 0;
  // The camera image of the last act() (a video shows it beside the top-down view); an agent
  // without a camera has none (width 0).
  virtual CameraFrame camera() const { return {}; }
};

// True when `name` means a model checkpoint rather than a built-in agent: it ends in ".e2e" or
// names an existing file.
bool is_checkpoint_agent(const std::string& name);

// An agent by name: "autopilot", or a model checkpoint path (see is_checkpoint_agent) driven by a
// ModelAgent with `driver` options. Error(kInvalidArg) for an unknown name, saying what is
// available; a checkpoint's errors name its path (kIo missing, kFormat corrupt or not a
// checkpoint, kInvalidArg a model that does not fit the camera).
std::unique_ptr<DrivingAgent> make_agent(const std::string& name,
                                         const agents::ModelDriverOptions& driver = {});

}  // namespace e2e::eval
