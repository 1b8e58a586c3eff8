#include "capi/src/world_handle.hpp"

#include "capi/src/api_guard.hpp"
#include "capi/src/handle_registry.hpp"
#include "capi/src/world_params.hpp"
#include "core/base/error.hpp"

namespace e2e::capi {

const e2e_world& world_with_episode(const e2e_world* w, const char* name) {
  require_handle(w, name);
  if (!w->env.has_episode()) {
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
  const env::EnvConfig config = env_config(p);
  w.env.reset(config);
  // From the config's copies: p's strings may be the handle's own (an auto-reset passes w.params).
  w.town = config.episode.town;
  w.weather = config.episode.weather;
  w.params = p;
  w.params.town = w.town.c_str();
  w.params.weather = w.weather.c_str();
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
