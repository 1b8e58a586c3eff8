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
  const env::RewardPenalties r;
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
  const render::CameraSpec cam;  // the paper's camera
  p.cameras = 0;
  p.camera_width = cam.width;
  p.camera_height = cam.height;
  p.camera_fov_deg = cam.fov_deg;
  p.egl_device = -1;
  return p;
}

e2e_world_params_t read_world_params(const e2e_world_params_t* params, const char* name) {
  e2e_world_params_t p = e2e::capi::read_params(params, default_world_params(), name);
  p.struct_size = sizeof(e2e_world_params_t);
  return p;
}

namespace {

env::CameraSettings camera_settings(const e2e_world_params_t& p) {
  require(p.cameras == 0 || p.cameras == 1 || p.cameras == 3,
          "params.cameras must be 0 (none), 1 (centre) or 3 (left, centre, right), got " +
              std::to_string(p.cameras));
  env::CameraSettings c;
  if (p.cameras == 0) return c;
  require(p.camera_width >= 1 && p.camera_width <= 4096 && p.camera_height >= 1 &&
              p.camera_height <= 4096,
          "params.camera_width and camera_height must be in 1..4096, got " +
              std::to_string(p.camera_width) + " x " + std::to_string(p.camera_height));
  require(std::isfinite(p.camera_fov_deg) && p.camera_fov_deg > 1 && p.camera_fov_deg < 170,
          "params.camera_fov_deg must be in (1, 170), got " + std::to_string(p.camera_fov_deg));
  require(p.egl_device >= -1, "params.egl_device must be -1 (automatic) or a device index, got " +
                                  std::to_string(p.egl_device));
  c = env::paper_cameras(p.cameras, p.camera_width, p.camera_height, p.camera_fov_deg);
  c.egl_device = p.egl_device;
  return c;
}

}  // namespace

env::EnvConfig env_config(const e2e_world_params_t& p) {
  env::EnvConfig s;
  require_arg(p.town, "params.town");
  require_arg(p.weather, "params.weather");
  require(p.route == E2E_ROUTE_DEFAULT || p.route == E2E_ROUTE_RANDOM,
          "params.route must be E2E_ROUTE_DEFAULT (0) or E2E_ROUTE_RANDOM (1), got " +
              std::to_string(p.route));
  require(
      p.recovery >= E2E_RECOVERY_NONE && p.recovery <= E2E_RECOVERY_RANDOM,
      "params.recovery must be an e2e_recovery_start_t (0..5), got " + std::to_string(p.recovery));
  world::EpisodeConfig& c = s.episode;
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
  s.cameras = camera_settings(p);
  return s;
}

}  // namespace e2e::capi
