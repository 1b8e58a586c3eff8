#include "core/env/observation.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/base/error.hpp"

namespace e2e::env {
namespace {

constexpr double kLightRangeM = 60.0, kJunctionRangeM = 100.0, kLeadRangeM = 50.0;
// Half the width of the corridor ahead in which a vehicle counts as the lead.
constexpr double kLeadCorridorM = 1.8;

ObservationBounds make_bounds() {
  ObservationBounds b;
  b.low.fill(0.0f);
  b.high.fill(1.0f);
  auto set = [&](int i, float lo, float hi) {
    b.low[static_cast<std::size_t>(i)] = lo;
    b.high[static_cast<std::size_t>(i)] = hi;
  };
  set(kObsSpeed, -1.0f, 2.0f);
  set(kObsSpeedLimit, 0.0f, 2.0f);
  set(kObsLaneOffset, -5.0f, 5.0f);
  set(kObsHeading, -1.0f, 1.0f);
  set(kObsHeading + 1, -1.0f, 1.0f);
  set(kObsRouteLateral, -20.0f, 20.0f);
  set(kObsYawRate, -5.0f, 5.0f);
  set(kObsControl, -1.0f, 1.0f);
  set(kObsLeadClosing, -5.0f, 5.0f);
  return b;
}

double scaled_distance(double d, double range) {
  return d < 0 ? 1.0 : std::min(1.0, d / range);
}

}  // namespace

const ObservationBounds& observation_bounds() {
  static const ObservationBounds bounds = make_bounds();
  return bounds;
}

LeadVehicle lead_vehicle(const world::World& world) {
  const world::Measurements& m = world.measurements();
  const double c = std::cos(m.pose.yaw), s = std::sin(m.pose.yaw);
  const double ego_half = 0.5 * world.config().ego.dimensions.length;
  const double ego_speed = m.speed_kmh / 3.6;
  LeadVehicle lead;
  for (const world::TrafficVehicle& v : world.traffic().vehicles()) {
    const double dx = v.x - m.pose.position.x, dy = v.y - m.pose.position.y;
    const double ahead = c * dx + s * dy, side = -s * dx + c * dy;
    if (ahead <= 0 || ahead > kLeadRangeM + ego_half + v.dims.length ||
        std::abs(side) > kLeadCorridorM)
      continue;
    const double gap = std::max(0.0, ahead - ego_half - 0.5 * v.dims.length);
    if (lead.distance_m >= 0 && gap >= lead.distance_m) continue;
    lead.distance_m = gap;
    lead.closing_mps = ego_speed - v.speed * std::cos(v.yaw - m.pose.yaw);
  }
  return lead;
}

void write_observation(const world::World& world, std::span<float> out) {
  if (out.size() < static_cast<std::size_t>(kObservationSize))
    fail(ErrorCode::kInvalidArg, "the observation needs " + std::to_string(kObservationSize) +
                                     " floats, got room for " + std::to_string(out.size()));
  const world::Measurements& m = world.measurements();
  std::array<double, kObservationSize> v{};
  v[kObsSpeed] = m.speed_kmh / 100.0;
  v[kObsSpeedLimit] = m.speed_limit_kmh / 100.0;
  v[kObsLight + static_cast<int>(m.light)] = 1.0;
  v[kObsLightDistance] = scaled_distance(m.light_distance_m, kLightRangeM);
  v[kObsCommand + static_cast<int>(m.command)] = 1.0;
  v[kObsJunctionDistance] = scaled_distance(m.distance_to_junction_m, kJunctionRangeM);
  v[kObsLaneOffset] = m.lane_offset_m / 2.0;
  v[kObsHeading] = std::sin(m.heading_error_rad);
  v[kObsHeading + 1] = std::cos(m.heading_error_rad);
  v[kObsRouteLateral] = m.route_lateral_m / 2.0;
  v[kObsRouteProgress] = m.route_progress;
  v[kObsOnLane] = m.on_lane ? 1.0 : 0.0;
  v[kObsInJunction] = m.in_junction ? 1.0 : 0.0;
  v[kObsYawRate] = m.yaw_rate;
  v[kObsControl] = m.control.steer;
  v[kObsControl + 1] = m.control.throttle;
  v[kObsControl + 2] = m.control.brake;
  const LeadVehicle lead = lead_vehicle(world);
  v[kObsLeadDistance] = scaled_distance(lead.distance_m, kLeadRangeM);
  v[kObsLeadClosing] = lead.distance_m < 0 ? 0.0 : lead.closing_mps / 10.0;
  const ObservationBounds& b = observation_bounds();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const float f = std::isfinite(v[i]) ? static_cast<float>(v[i]) : 0.0f;
    out[i] = std::clamp(f, b.low[i], b.high[i]);
  }
}

}  // namespace e2e::env
