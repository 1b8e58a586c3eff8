#include "core/world/idm.hpp"

#include <algorithm>
#include <cmath>

namespace e2e::world {

double idm_acceleration(const IdmParams& p, double v, double gap, double leader_speed) {
  const double v0 = std::max(p.desired_speed, 0.1);
  double acc = p.max_accel * (1.0 - std::pow(std::max(v, 0.0) / v0, p.exponent));
  if (gap >= 0 && gap < 1e9) {
    const double dv = v - leader_speed;
    const double s_star =
        p.min_gap + std::max(0.0, v * p.time_headway +
                                      v * dv / (2.0 * std::sqrt(p.max_accel * p.comfort_decel)));
    const double s = std::max(gap, 0.05);
    acc -= p.max_accel * (s_star / s) * (s_star / s);
  }
  return std::clamp(acc, -p.max_decel, p.max_accel);
}

}  // namespace e2e::world
