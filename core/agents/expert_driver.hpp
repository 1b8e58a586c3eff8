#pragma once
// The expert driving a World for data collection: each step the autopilot computes its clean
// command (the label), the noise injector perturbs it (when enabled), and the world is stepped
// with the perturbed one. This is what "step with the expert driving" means for the C ABI and
// Python.
#include <cstdint>

#include "core/agents/autopilot.hpp"
#include "core/agents/noise_injector.hpp"
#include "core/world/world.hpp"

namespace e2e::agents {

struct ExpertStep {
  world::VehicleControl expert;   // the autopilot's own command: the label
  world::VehicleControl applied;  // what the car got (expert plus noise)
  bool noisy = false;
};

class ExpertDriver {
 public:
  explicit ExpertDriver(AutopilotParams autopilot = {}, NoiseParams noise = {});
  // After World::reset: precomputes the route profile; the noise stream follows `seed`.
  void reset(const world::World& world, std::uint64_t seed);
  // Computes, applies and steps; kBadState as World::step when the episode is over.
  ExpertStep step(world::World& world);
  // The same command without stepping the world: the autopilot's label for the state the car is
  // in, whoever drove it there, and what the expert would apply (label plus noise). Call it once
  // per step (the autopilot and the noise keep state from step to step), then step the world with
  // whichever command drives.
  ExpertStep decide(const world::World& world);

  const Autopilot& autopilot() const { return autopilot_; }

 private:
  Autopilot autopilot_;
  NoiseInjector noise_;
};

}  // namespace e2e::agents
