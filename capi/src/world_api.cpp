// e2e_world_*: episodes, stepping, measurements, observations, status, infractions and scores.
#include <algorithm>
#include <cstring>
#include <memory>
#include <string>

#include "capi/src/api_guard.hpp"
#include "capi/src/handle_registry.hpp"
#include "capi/src/infraction_events.hpp"
#include "capi/src/world_handle.hpp"
#include "capi/src/world_params.hpp"
#include "core/world/infraction.hpp"
#include "core/world/leaderboard_score.hpp"
#include "e2e/e2e.h"

using e2e::ErrorCode;
using e2e::fail;
using e2e::capi::api_call;
using e2e::capi::require_arg;
using e2e::capi::require_handle;
using e2e::capi::require_params;
using e2e::capi::world_with_episode;
using e2e::capi::write_sized;

static_assert(static_cast<int>(e2e::world::EpisodeStatus::kTimeLimit) == E2E_EPISODE_TIME_LIMIT);
static_assert(static_cast<int>(e2e::world::EpisodeStatus::kCollision) == E2E_EPISODE_COLLISION);
static_assert(e2e::world::kInfractionKinds == E2E_INFRACTION_KINDS);
static_assert(e2e::world::kInfractionKinds <= E2E_INFRACTION_KIND_CAPACITY);
static_assert(static_cast<int>(e2e::world::InfractionKind::kRouteCompleted) ==
              E2E_INFRACTION_ROUTE_COMPLETED);
static_assert(static_cast<int>(e2e::world::Severity::kCatastrophic) == E2E_SEVERITY_CATASTROPHIC);
static_assert(static_cast<int>(e2e::world::LightState::kRed) == E2E_LIGHT_RED);
// The observation layout is core/env's; the ABI's constants must be its numbers.
static_assert(e2e::env::kObservationSize == E2E_OBS_SIZE);
static_assert(e2e::env::kObsSpeed == E2E_OBS_SPEED &&
              e2e::env::kObsSpeedLimit == E2E_OBS_SPEED_LIMIT);
static_assert(e2e::env::kObsLight == E2E_OBS_LIGHT &&
              e2e::env::kObsLightDistance == E2E_OBS_LIGHT_DISTANCE);
static_assert(e2e::env::kObsCommand == E2E_OBS_COMMAND &&
              e2e::env::kObsJunctionDistance == E2E_OBS_JUNCTION_DISTANCE);
static_assert(e2e::env::kObsLaneOffset == E2E_OBS_LANE_OFFSET &&
              e2e::env::kObsHeading == E2E_OBS_HEADING);
static_assert(e2e::env::kObsRouteLateral == E2E_OBS_ROUTE_LATERAL &&
              e2e::env::kObsRouteProgress == E2E_OBS_ROUTE_PROGRESS);
static_assert(e2e::env::kObsOnLane == E2E_OBS_ON_LANE &&
              e2e::env::kObsInJunction == E2E_OBS_IN_JUNCTION);
static_assert(e2e::env::kObsYawRate == E2E_OBS_YAW_RATE &&
              e2e::env::kObsControl == E2E_OBS_CONTROL);
static_assert(e2e::env::kObsLeadDistance == E2E_OBS_LEAD_DISTANCE &&
              e2e::env::kObsLeadClosing == E2E_OBS_LEAD_CLOSING);

namespace {

// Writes a full struct into a caller's one of possibly smaller (older) struct_size.

}  // namespace

extern "C" {

E2E_DEFINE_DEFAULT_PARAMS(e2e_world_default_params, e2e_world_params_t,
                          e2e::capi::default_world_params())

E2E_API e2e_status_t e2e_world_create(e2e_world_t** out) {
  return api_call("e2e_world_create", [&] {
    require_arg(out, "out");
    *out = nullptr;
    *out = e2e::capi::adopt_handle(std::make_unique<e2e_world>());
  });
}

E2E_API e2e_status_t e2e_world_destroy(e2e_world_t* world) {
  return api_call("e2e_world_destroy", [&] { e2e::capi::destroy_handle(world, "world"); });
}

E2E_API e2e_status_t e2e_world_reset(e2e_world_t* world, const e2e_world_params_t* params) {
  return api_call("e2e_world_reset", [&] {
    require_handle(world, "world");
    e2e::capi::reset_world(*world, e2e::capi::read_world_params(params, "params"));
  });
}

E2E_API e2e_status_t e2e_world_step(e2e_world_t* world, const e2e_control_t* control) {
  return api_call("e2e_world_step", [&] {
    e2e_world& w = world_with_episode(world);
    require_arg(control, "control");
    w.env.step(e2e::capi::from_c_control(*control));
  });
}

E2E_API e2e_status_t e2e_world_step_expert(e2e_world_t* world, e2e_control_t* expert_label_out,
                                           int32_t* noisy_out) {
  return api_call("e2e_world_step_expert", [&] {
    e2e_world& w = world_with_episode(world);
    const e2e::agents::ExpertStep s = w.env.step_expert();
    if (expert_label_out) *expert_label_out = e2e::capi::to_c_control(s.expert);
    if (noisy_out) *noisy_out = s.noisy ? 1 : 0;
  });
}

E2E_API e2e_status_t e2e_world_expert_label(e2e_world_t* world, e2e_control_t* label_out,
                                            e2e_control_t* applied_out, int32_t* noisy_out) {
  return api_call("e2e_world_expert_label", [&] {
    e2e_world& w = world_with_episode(world);
    const e2e::agents::ExpertStep& s = w.env.expert_decision();
    if (label_out) *label_out = e2e::capi::to_c_control(s.expert);
    if (applied_out) *applied_out = e2e::capi::to_c_control(s.applied);
    if (noisy_out) *noisy_out = s.noisy ? 1 : 0;
  });
}

E2E_API e2e_status_t e2e_world_get_measurements(const e2e_world_t* world, e2e_measurements_t* out) {
  return api_call("e2e_world_get_measurements", [&] {
    const e2e_world& w = world_with_episode(world);
    require_params(out, "out");
    const e2e::world::Measurements& m = w.env.world().measurements();
    e2e_measurements_t v{};
    v.struct_size = out->struct_size;
    v.time_s = m.time_s;
    v.step = m.step;
    v.x = m.pose.position.x;
    v.y = m.pose.position.y;
    v.z = m.pose.position.z;
    v.yaw = m.pose.yaw;
    v.speed_kmh = m.speed_kmh;
    v.speed_limit_kmh = m.speed_limit_kmh;
    v.light_state = static_cast<int32_t>(m.light);
    v.light_index = m.light_index;
    v.light_distance_m = m.light_distance_m;
    v.command = static_cast<int32_t>(m.command);
    v.route_progress = m.route_progress;
    v.route_progress_m = m.route_progress_m;
    v.route_length_m = m.route_length_m;
    v.distance_to_junction_m = m.distance_to_junction_m;
    v.route_lateral_m = m.route_lateral_m;
    v.lane_offset_m = m.lane_offset_m;
    v.heading_error_rad = m.heading_error_rad;
    v.on_lane = m.on_lane;
    v.in_junction = m.in_junction;
    v.yaw_rate = m.yaw_rate;
    v.control = e2e::capi::to_c_control(m.control);
    write_sized(v, out);
  });
}

E2E_API e2e_status_t e2e_world_observation(const e2e_world_t* world, float* buf, size_t cap,
                                           size_t* needed) {
  return api_call("e2e_world_observation", [&] {
    // Checked before the size query too: a dead handle is refused whatever is asked of it.
    require_handle(world, "world");
    if (needed) *needed = E2E_OBS_SIZE;
    if (buf == nullptr) {
      if (needed == nullptr) fail(ErrorCode::kInvalidArg, "both buf and needed are NULL");
      return;
    }
    if (cap < E2E_OBS_SIZE) {
      fail(ErrorCode::kBufferTooSmall,
           "buf holds " + std::to_string(cap) + " floats, need " + std::to_string(E2E_OBS_SIZE));
    }
    world_with_episode(world).env.observe(std::span(buf, cap));
  });
}

E2E_API e2e_status_t e2e_observation_bounds(float* low, float* high, size_t cap,
                                            size_t* needed) {  // the ABI 1 name
  return e2e_world_observation_bounds(low, high, cap, needed);
}

E2E_API e2e_status_t e2e_world_observation_bounds(float* low, float* high, size_t cap,
                                                  size_t* needed) {
  return api_call("e2e_world_observation_bounds", [&] {
    if (needed) *needed = E2E_OBS_SIZE;
    if (low == nullptr && high == nullptr) {
      if (needed == nullptr) fail(ErrorCode::kInvalidArg, "low, high and needed are all NULL");
      return;
    }
    require_arg(low, "low");
    require_arg(high, "high");
    if (cap < E2E_OBS_SIZE) {
      fail(ErrorCode::kBufferTooSmall,
           "buffers hold " + std::to_string(cap) + " floats, need " + std::to_string(E2E_OBS_SIZE));
    }
    const auto& b = e2e::env::observation_bounds();
    std::copy(b.low.begin(), b.low.end(), low);
    std::copy(b.high.begin(), b.high.end(), high);
  });
}

E2E_API const char* e2e_episode_status_name(int32_t status) {
  if (status < E2E_EPISODE_RUNNING || status > E2E_EPISODE_TIME_LIMIT) return "unknown";
  return e2e::world::episode_status_name(static_cast<e2e::world::EpisodeStatus>(status));
}

E2E_API e2e_status_t e2e_world_get_status(const e2e_world_t* world, e2e_world_status_t* out) {
  return api_call("e2e_world_get_status", [&] {
    const e2e_world& w = world_with_episode(world);
    require_params(out, "out");
    const auto status = w.env.world().status();
    e2e_world_status_t v{};
    v.struct_size = out->struct_size;
    v.status = static_cast<int32_t>(status);
    v.done = w.env.done();
    v.truncated = w.env.truncated();
    v.terminated = w.env.terminated();
    v.reward = w.env.reward();
    v.episode_return = w.env.episode_return();
    v.time_limit_s = w.env.world().time_limit_s();
    v.events = w.env.world().events().size();
    write_sized(v, out);
  });
}

E2E_API const char* e2e_infraction_name(int32_t kind) {
  if (kind < 0 || kind >= E2E_INFRACTION_KINDS) return "unknown";
  return e2e::world::infraction_name(static_cast<e2e::world::InfractionKind>(kind));
}

E2E_API const char* e2e_severity_name(int32_t severity) {
  if (severity < E2E_SEVERITY_NONE || severity > E2E_SEVERITY_CATASTROPHIC) return "unknown";
  return e2e::world::severity_name(static_cast<e2e::world::Severity>(severity));
}

E2E_API e2e_status_t e2e_world_get_counters(const e2e_world_t* world, e2e_world_counters_t* out) {
  return api_call("e2e_world_get_counters", [&] {
    const e2e_world& w = world_with_episode(world);
    require_params(out, "out");
    const e2e::world::InfractionCounters& c = w.env.world().counters();
    e2e_world_counters_t v{};
    v.struct_size = out->struct_size;
    std::copy(c.by_kind.begin(), c.by_kind.end(), v.by_kind);
    v.minor = c.failures.minor;
    v.moderate = c.failures.moderate;
    v.severe = c.failures.severe;
    v.catastrophic = c.failures.catastrophic;
    write_sized(v, out);
  });
}

E2E_API e2e_status_t e2e_world_events(const e2e_world_t* world, size_t first,
                                      e2e_infraction_event_t* buf, size_t cap, size_t* n_out) {
  return api_call("e2e_world_events", [&] {
    const e2e_world& w = world_with_episode(world);
    e2e::capi::copy_events_out(w.env.world().events(), first, buf, cap, n_out);
  });
}

E2E_API e2e_status_t e2e_world_get_score(const e2e_world_t* world, e2e_world_score_t* out) {
  return api_call("e2e_world_get_score", [&] {
    const e2e_world& w = world_with_episode(world);
    require_params(out, "out");
    const bool completed = w.env.world().route_state().completed;
    e2e_world_score_t v{};
    v.struct_size = out->struct_size;
    v.completed = completed;
    v.route_completion = completed ? 1.0 : w.env.world().route_state().progress;
    v.penalty = e2e::world::infraction_penalty(w.env.world().counters());
    v.route_score = w.env.world().route_score();
    write_sized(v, out);
  });
}

E2E_API e2e_status_t e2e_world_state_hash(const e2e_world_t* world, uint64_t* out) {
  return api_call("e2e_world_state_hash", [&] {
    const e2e_world& w = world_with_episode(world);
    require_arg(out, "out");
    *out = w.env.world().state_hash();
  });
}

E2E_API e2e_status_t e2e_seed_next(uint64_t seed, uint64_t* out) {  // the ABI 1 name
  return e2e_world_next_seed(seed, out);
}

E2E_API e2e_status_t e2e_world_next_seed(uint64_t seed, uint64_t* out) {
  return api_call("e2e_world_next_seed", [&] {
    require_arg(out, "out");
    *out = e2e::env::next_episode_seed(seed);
  });
}

}  // extern "C"
