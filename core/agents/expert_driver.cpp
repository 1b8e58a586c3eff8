#include "core/agents/expert_driver.hpp"

namespace e2e::agents {

ExpertDriver::ExpertDriver(AutopilotParams autopilot, NoiseParams noise)
    : autopilot_(autopilot), noise_(noise) {}

void ExpertDriver::reset(const world::World& world, std::uint64_t seed) {
  autopilot_.reset(world);
  noise_.reset(seed);
}

ExpertStep ExpertDriver::decide(const world::World& world) {
  ExpertStep out;
  out.expert = autopilot_.control(world);
  out.applied = noise_.apply(out.expert, world.measurements().speed_kmh, world.config().control_dt);
  out.noisy = noise_.noisy();
  return out;
}

ExpertStep ExpertDriver::step(world::World& world) {
  const ExpertStep out = decide(world);
  world.step(out.applied);
  return out;
}

}  // namespace e2e::agents
