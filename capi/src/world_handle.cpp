#include "capi/src/world_handle.hpp"

#include "capi/src/api_guard.hpp"
#include "capi/src/world_params.hpp"
#include "core/base/error.hpp"

namespace e2e::capi {
namespace {

double penalty(const RewardPenalties& p, world::Severity s) {
  switch (s) {
    case world::Severity::kMinor:
      return p.minor;
    case world::Severity::kModerate:
      return p.moderate;
    case world::Severity::kSevere:
      return p.severe;
    case world::Severity::kCatastrophic:
      return p.catastrophic;
    case world::Severity::kNone:
      break;
  }
  return 0.0;
}

void require_running(const e2e_world& w) {
  if (w.world.done()) {
    fail(ErrorCode::kBadState, std::string("the episode is over (") +
                                   world::episode_status_name(w.world.status()) +
                                   "); call e2e_world_reset");
  }
}

// After a step: progress gained minus the penalties of the events it added.
void account_step(e2e_world& w) {
  const double progress = w.world.measurements().route_progress_m;
  double r = progress - w.progress_m;
  w.progress_m = progress;
  const auto& events = w.world.events();
  for (; w.events_seen < events.size(); ++w.events_seen) {
    r -= penalty(w.penalties, events[w.events_seen].severity);
  }
  w.reward = r;
  w.episode_return += r;
}

world::VehicleControl from_c_control(const e2e_control_t& c) {
  world::VehicleControl v;
  v.steer = c.steer;
  v.throttle = c.throttle;
  v.brake = c.brake;
  v.reverse = c.reverse != 0;
  v.hand_brake = c.hand_brake != 0;
  return v;
}

}  // namespace

const e2e_world& world_with_episode(const e2e_world* w, const char* name) {
  require_arg(w, name);
  if (!w->has_episode) {
    fail(ErrorCode::kBadState, std::string(name) +
                                   " has no episode: call e2e_world_reset first (or again, after a "
                                   "failed reset)");
  }
  return *w;
}

e2e_world& world_with_episode(e2e_world* w, const char* name) {
  return const_cast<e2e_world&>(world_with_episode(static_cast<const e2e_world*>(w), name));
}

void reset_world(e2e_world& w, const e2e_world_params_t& p) {
  EpisodeSettings s = episode_settings(p);
  const CameraSettings cameras = camera_settings(p);
  w.has_episode = false;
  w.expert.reset();
  w.decision.reset();
  w.expert.emplace(agents::AutopilotParams{}, s.noise);
  w.world.reset(s.config);
  w.expert->reset(w.world, p.seed);
  w.cameras.sync(w.world, cameras);
  // From the config's copies: p's strings may be the handle's own (an auto-reset passes w.params).
  w.town = s.config.town;
  w.weather = s.config.weather;
  w.params = p;
  w.params.town = w.town.c_str();
  w.params.weather = w.weather.c_str();
  w.penalties = s.penalties;
  w.reward = 0;
  w.episode_return = 0;
  w.progress_m = w.world.measurements().route_progress_m;
  w.events_seen = w.world.events().size();
  w.has_episode = true;
}

const agents::ExpertStep& expert_decision(e2e_world& w) {
  require_running(w);
  if (!w.decision) w.decision = w.expert->decide(w.world);
  return *w.decision;
}

void step_world(e2e_world& w, const e2e_control_t& control) {
  expert_decision(w);  // the expert follows the car while the caller drives
  w.world.step(from_c_control(control));
  w.decision.reset();
  account_step(w);
}

agents::ExpertStep step_world_expert(e2e_world& w) {
  const agents::ExpertStep s = expert_decision(w);
  w.world.step(s.applied);
  w.decision.reset();
  account_step(w);
  return s;
}

e2e_control_t to_c_control(const world::VehicleControl& c) {
  e2e_control_t v{};
  v.steer = c.steer;
  v.throttle = c.throttle;
  v.brake = c.brake;
  v.reverse = c.reverse ? 1 : 0;
  v.hand_brake = c.hand_brake ? 1 : 0;
  return v;
}

}  // namespace e2e::capi
