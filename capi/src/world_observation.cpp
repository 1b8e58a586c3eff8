#include "capi/src/world_observation.hpp"

#include <algorithm>
#include <cmath>

namespace e2e::capi {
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
  set(E2E_OBS_SPEED, -1.0f, 2.0f);
  set(E2E_OBS_SPEED_LIMIT, 0.0f, 2.0f);
  set(E2E_OBS_LANE_OFFSET, -5.0f, 5.0f);
  set(E2E_OBS_HEADING, -1.0f, 1.0f);
  set(E2E_OBS_HEADING + 1, -1.0f, 1.0f);
  set(E2E_OBS_ROUTE_LATERAL, -20.0f, 20.0f);
  set(E2E_OBS_YAW_RATE, -5.0f, 5.0f);
  set(E2E_OBS_CONTROL, -1.0f, 1.0f);
  set(E2E_OBS_LEAD_CLOSING, -5.0f, 5.0f);
  return b;
}

struct Lead {
  double distance_m = -1, closing_mps = 0;
};

// The nearest traffic vehicle whose centre is ahead of the ego inside a straight corridor, by the
// gap between the two bumpers.
Lead lead_vehicle(const world::World& world) {
  const world::Measurements& m = world.measurements();
  const double c = std::cos(m.pose.yaw), s = std::sin(m.pose.yaw);
  const double ego_half = 0.5 * world.config().ego.dimensions.length;
  const double ego_speed = m.speed_kmh / 3.6;
  Lead lead;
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

double scaled_distance(double d, double range) {
  return d < 0 ? 1.0 : std::min(1.0, d / range);
}

}  // namespace

const ObservationBounds& observation_bounds() {
  static const ObservationBounds bounds = make_bounds();
  return bounds;
}

void write_observation(const world::World& world, float* out) {
  const world::Measurements& m = world.measurements();
  std::array<double, E2E_OBS_SIZE> v{};
  v[E2E_OBS_SPEED] = m.speed_kmh / 100.0;
  v[E2E_OBS_SPEED_LIMIT] = m.speed_limit_kmh / 100.0;
  v[E2E_OBS_LIGHT + static_cast<int>(m.light)] = 1.0;
  v[E2E_OBS_LIGHT_DISTANCE] = scaled_distance(m.light_distance_m, kLightRangeM);
  v[E2E_OBS_COMMAND + static_cast<int>(m.command)] = 1.0;
  v[E2E_OBS_JUNCTION_DISTANCE] = scaled_distance(m.distance_to_junction_m, kJunctionRangeM);
  v[E2E_OBS_LANE_OFFSET] = m.lane_offset_m / 2.0;
  v[E2E_OBS_HEADING] = std::sin(m.heading_error_rad);
  v[E2E_OBS_HEADING + 1] = std::cos(m.heading_error_rad);
  v[E2E_OBS_ROUTE_LATERAL] = m.route_lateral_m / 2.0;
  v[E2E_OBS_ROUTE_PROGRESS] = m.route_progress;
  v[E2E_OBS_ON_LANE] = m.on_lane ? 1.0 : 0.0;
  v[E2E_OBS_IN_JUNCTION] = m.in_junction ? 1.0 : 0.0;
  v[E2E_OBS_YAW_RATE] = m.yaw_rate;
  v[E2E_OBS_CONTROL] = m.control.steer;
  v[E2E_OBS_CONTROL + 1] = m.control.throttle;
  v[E2E_OBS_CONTROL + 2] = m.control.brake;
  const Lead lead = lead_vehicle(world);
  v[E2E_OBS_LEAD_DISTANCE] = scaled_distance(lead.distance_m, kLeadRangeM);
  v[E2E_OBS_LEAD_CLOSING] = lead.distance_m < 0 ? 0.0 : lead.closing_mps / 10.0;
  const ObservationBounds& b = observation_bounds();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const float f = std::isfinite(v[i]) ? static_cast<float>(v[i]) : 0.0f;
    out[i] = std::clamp(f, b.low[i], b.high[i]);
  }
}

}  // namespace e2e::capi
