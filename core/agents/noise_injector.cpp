#include "core/agents/noise_injector.hpp"

#include <algorithm>
#include <cmath>

#include "core/base/error.hpp"

namespace e2e::agents {

namespace {

void check_range(double lo, double hi, const char* what) {
  require(std::isfinite(lo) && std::isfinite(hi) && lo >= 0 && lo <= hi,
          std::string("noise: ") + what + " must be finite, non-negative and min <= max");
}

}  // namespace

NoiseInjector::NoiseInjector(NoiseParams params) : params_(params) {
  check_range(0, params.max_steer, "max_steer");
  check_range(0, params.max_throttle, "max_throttle");
  check_range(params.min_gap_s, params.max_gap_s, "gap");
  check_range(params.min_burst_s, params.max_burst_s, "burst");
  check_range(0, params.ramp_s, "ramp_s");
  require(params.max_burst_s > 0 || !params.enabled, "noise: bursts must last more than 0 s");
  reset(0);
}

void NoiseInjector::reset(std::uint64_t seed) {
  random_ = SeededRandom(seed ^ 0x0150ull);
  until_next_ = random_.uniform(params_.min_gap_s, params_.max_gap_s);
  burst_left_ = 0;
  noisy_ = false;
}

world::VehicleControl NoiseInjector::apply(const world::VehicleControl& clean, double speed_kmh,
                                           double dt) {
  noisy_ = false;
  if (!params_.enabled) return clean;
  if (burst_left_ <= 0) {
    until_next_ -= dt;
    if (until_next_ > 0) return clean;
    burst_length_ = burst_left_ = random_.uniform(params_.min_burst_s, params_.max_burst_s);
    steer_ = random_.uniform(-params_.max_steer, params_.max_steer);
    throttle_ = random_.uniform(-params_.max_throttle, params_.max_throttle);
    until_next_ = random_.uniform(params_.min_gap_s, params_.max_gap_s);
  }
  const double elapsed = burst_length_ - burst_left_;
  burst_left_ -= dt;
  const double ramp =
      params_.ramp_s > 0
          ? std::clamp(std::min(elapsed, burst_left_ + dt) / params_.ramp_s, 0.0, 1.0)
          : 1.0;
  world::VehicleControl out = clean;
  out.steer = std::clamp(clean.steer + ramp * steer_, -1.0, 1.0);
  if (speed_kmh > params_.throttle_min_speed_kmh && clean.brake == 0) {
    out.throttle = std::clamp(clean.throttle + ramp * throttle_, 0.0, 1.0);
  }
  noisy_ = out.steer != clean.steer || out.throttle != clean.throttle;
  return out;
}

}  // namespace e2e::agents
