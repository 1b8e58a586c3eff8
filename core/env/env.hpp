#pragma once
// An episode as a learner sees it: the world, the expert that can drive it or label its states, the
// cameras, the observation vector, the reward and the episode's end (terminated or truncated).
// The C ABI's e2e_world_t and Python's Env are this object; a C++ user drives it directly
// (examples/cpp/drive_env.cpp). One thread at a time, like the world.
#include <cstdint>
#include <optional>
#include <span>

#include "core/agents/expert_driver.hpp"
#include "core/agents/noise_injector.hpp"
#include "core/env/cameras.hpp"
#include "core/env/observation.hpp"
#include "core/world/episode_config.hpp"
#include "core/world/world.hpp"

namespace e2e::env {

// Reward of a step: route progress in metres minus a penalty per new infraction by severity.
struct RewardPenalties {
  double minor = 1, moderate = 10, severe = 25, catastrophic = 50;
};

struct EnvConfig {
  world::EpisodeConfig episode;  // town, route, weather, traffic, seed, limits
  agents::AutopilotParams autopilot;
  agents::NoiseParams noise;  // the expert's noise injection (off by default)
  // The expert's own seed (its noise stream); the episode's seed when unset.
  std::optional<std::uint64_t> expert_seed;
  RewardPenalties penalties;
  CameraSettings cameras;  // none by default
};

// The seed of the episode after one of `seed` (an auto-reset's, Python's reset() without a seed).
std::uint64_t next_episode_seed(std::uint64_t seed);

class Env {
 public:
  // Starts an episode (kInvalidArg naming a bad setting; kRender without EGL when cameras are
  // asked for). On failure the env has no episode until the next successful reset.
  void reset(const EnvConfig& config);
  bool has_episode() const { return has_episode_; }
  // The last successful reset's settings.
  const EnvConfig& config() const { return config_; }

  // A step with the caller's command, or with the expert's (its noise applied when the config
  // turns noise on; the returned step says what it labelled and applied). The expert follows the
  // car whoever drives, so its label for a state does not depend on who drove there. kBadState
  // without an episode or once it is over.
  void step(const world::VehicleControl& control);
  agents::ExpertStep step_expert();
  // The expert's decision for the state the car is in now, without stepping (DAgger's labels).
  const agents::ExpertStep& expert_decision();

  // kObservationSize floats (observation.hpp); kInvalidArg for a shorter span.
  void observe(std::span<float> out) const;
  // The last step's reward and the sum since the reset.
  double reward() const { return reward_; }
  double episode_return() const { return episode_return_; }
  // Gymnasium's split of an ended episode: truncated at the time limit, terminated otherwise.
  bool done() const;
  bool truncated() const;
  bool terminated() const { return done() && !truncated(); }

  world::World& world() { return world_; }
  const world::World& world() const { return world_; }
  Cameras& cameras() { return cameras_; }
  const Cameras& cameras() const { return cameras_; }

 private:
  void require_episode() const;
  void require_running() const;
  void account_step();

  world::World world_;
  std::optional<agents::ExpertDriver> expert_;
  // Asked once per step whoever drives (so that its state, a speed integral and its stop and
  // yellow-light decisions, follows the car); cleared by every step.
  std::optional<agents::ExpertStep> decision_;
  Cameras cameras_;
  EnvConfig config_;
  bool has_episode_ = false;
  double reward_ = 0, episode_return_ = 0, progress_m_ = 0;
  std::size_t events_seen_ = 0;
};

}  // namespace e2e::env
