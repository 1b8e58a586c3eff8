#include "capi/src/world_params.hpp"

#include <cmath>
#include <cstring>
#include <string>

#include "capi/src/api_guard.hpp"
#include "core/base/error.hpp"

namespace e2e::capi {
namespace {

void require_finite_nonneg(double v, const char* field) {
  require(
      std::isfinite(v) && v >= 0,
      std::string("params.") + field + " must be a finite number >= 0, got " + std::to_string(v));
}

}  // namespace

e2e_world_params_t default_world_params() {
  const world::EpisodeConfig c;
  const agents::NoiseParams n;
  const RewardPenalties r;
  e2e_world_params_t p{};
  p.struct_size = sizeof(e2e_world_params_t);
  p.seed = c.seed;
  p.town = "town1";
  p.route = E2E_ROUTE_DEFAULT;
  p.random_route_length_m = c.random_route_length_m;
  p.weather = "ClearNoon";
  p.vehicles = c.vehicles;
  p.recovery = E2E_RECOVERY_NONE;
  p.noise = 0;
  p.noise_max_steer = n.max_steer;
  p.noise_max_throttle = n.max_throttle;
  p.noise_min_gap_s = n.min_gap_s;
  p.noise_max_gap_s = n.max_gap_s;
  p.noise_min_burst_s = n.min_burst_s;
  p.noise_max_burst_s = n.max_burst_s;
  p.time_limit_s = c.time_limit_s;
  p.stuck_after_s = c.stuck_after_s;
  p.end_on_collision = c.end_on_collision;
  p.control_dt = c.control_dt;
  p.physics_substeps = c.physics_substeps;
  p.penalty_minor = r.minor;
  p.penalty_moderate = r.moderate;
  p.penalty_severe = r.severe;
  p.penalty_catastrophic = r.catastrophic;
  const CameraSettings cam;
  p.cameras = cam.count;
  p.camera_width = cam.width;
  p.camera_height = cam.height;
  p.camera_fov_deg = cam.fov_deg;
  p.egl_device = cam.egl_device;
  return p;
}

e2e_world_params_t read_world_params(const e2e_world_params_t* params, const char* name) {
  require_params(params, name);
  e2e_world_params_t p = default_world_params();
  std::memcpy(&p, params, params->struct_size);
  p.struct_size = sizeof(e2e_world_params_t);
  return p;
}

EpisodeSettings episode_settings(const e2e_world_params_t& p) {
  EpisodeSettings s;
  require_arg(p.town, "params.town");
  require_arg(p.weather, "params.weather");
  require(p.route == E2E_ROUTE_DEFAULT || p.route == E2E_ROUTE_RANDOM,
          "params.route must be E2E_ROUTE_DEFAULT (0) or E2E_ROUTE_RANDOM (1), got " +
              std::to_string(p.route));
  require(
      p.recovery >= E2E_RECOVERY_NONE && p.recovery <= E2E_RECOVERY_RANDOM,
      "params.recovery must be an e2e_recovery_start_t (0..5), got " + std::to_string(p.recovery));
  world::EpisodeConfig& c = s.config;
  c.seed = p.seed;
  c.town = p.town;
  c.route =
      p.route == E2E_ROUTE_RANDOM ? world::RouteChoice::kRandom : world::RouteChoice::kDefault;
  c.random_route_length_m = p.random_route_length_m;
  c.weather = p.weather;
  c.vehicles = p.vehicles;
  c.recovery = static_cast<world::RecoveryStart>(p.recovery);
  c.time_limit_s = p.time_limit_s;
  c.stuck_after_s = p.stuck_after_s;
  c.end_on_collision = p.end_on_collision != 0;
  c.control_dt = p.control_dt;
  c.physics_substeps = p.physics_substeps;

  agents::NoiseParams& n = s.noise;
  n.enabled = p.noise != 0;
  n.max_steer = p.noise_max_steer;
  n.max_throttle = p.noise_max_throttle;
  n.min_gap_s = p.noise_min_gap_s;
  n.max_gap_s = p.noise_max_gap_s;
  n.min_burst_s = p.noise_min_burst_s;
  n.max_burst_s = p.noise_max_burst_s;

  require_finite_nonneg(p.penalty_minor, "penalty_minor");
  require_finite_nonneg(p.penalty_moderate, "penalty_moderate");
  require_finite_nonneg(p.penalty_severe, "penalty_severe");
  require_finite_nonneg(p.penalty_catastrophic, "penalty_catastrophic");
  s.penalties = {p.penalty_minor, p.penalty_moderate, p.penalty_severe, p.penalty_catastrophic};
  return s;
}

CameraSettings camera_settings(const e2e_world_params_t& p) {
  CameraSettings c{p.cameras, p.camera_width, p.camera_height, p.camera_fov_deg, p.egl_device};
  check_camera_settings(c);
  return c;
}

}  // namespace e2e::capi
