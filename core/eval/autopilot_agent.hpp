#pragma once
// The expert autopilot as a benchmark agent (noise-free: the benchmark judges clean driving).
#include "core/agents/autopilot.hpp"
#include "core/eval/driving_agent.hpp"

namespace e2e::eval {

class AutopilotAgent final : public DrivingAgent {
 public:
  explicit AutopilotAgent(agents::AutopilotParams params = {}) : autopilot_(params) {}
  void reset(const world::World& world, std::uint64_t seed) override;
  world::VehicleControl act(const world::World& world) override;

 private:
  agents::Autopilot autopilot_;
};

}  // namespace e2e::eval
