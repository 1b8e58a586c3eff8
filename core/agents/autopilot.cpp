#include "core/agents/autopilot.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/world/angle.hpp"

namespace e2e::agents {

namespace {

constexpr double kProfileStepM = 2.0;
constexpr double kGravity = 9.81;
constexpr double kFollowHorizonM = 60.0;
constexpr double kSiblingOverlapM = 8.0;
constexpr double kYieldHorizonM = 20.0;
constexpr double kNoStop = 1e9;
constexpr double kStandingMs = 0.5;        // a lead slower than this is a standing target
constexpr double kStandingLeadGapM = 3.0;  // stop this far behind a standing car
constexpr double kStandstillMs = 0.3;
constexpr double kCreepStopM = 2.5;    // a target this close stops the car whatever its speed
constexpr double kTargetMovedM = 2.0;  // a held target this much further away lets the car go

double wrap(double a) {
  return std::remainder(a, 2 * std::numbers::pi);
}

// IDM: acceleration toward v0, or to keep `gap` behind an obstacle moving at `lead`.
double idm(double v, double v0, double gap, double lead, double s0, const AutopilotParams& p) {
  double acc = p.max_accel * (1.0 - std::pow(std::max(v, 0.0) / std::max(v0, 0.1), 4));
  if (gap < 1e8) {
    const double dv = v - lead;
    const double s_star =
        s0 + std::max(0.0, v * p.time_headway_s +
                               v * dv / (2.0 * std::sqrt(p.max_accel * p.comfort_decel)));
    const double s = std::max(gap, 0.05);
    acc -= p.max_accel * (s_star / s) * (s_star / s);
  }
  return acc;
}

}  // namespace

Autopilot::Autopilot(AutopilotParams params) : params_(params) {}

void Autopilot::reset(const world::World& world) {
  const map::Route& route = world.route();
  const map::RoadNetwork& net = world.network();
  const auto& segs = route.segments();
  const std::size_t n = static_cast<std::size_t>(route.length() / kProfileStepM) + 2;
  std::vector<map::RoutePoint> pts(n);
  for (std::size_t i = 0; i < n; ++i)
    pts[i] = route.point_at(static_cast<double>(i) * kProfileStepM);
  profile_.assign(n, 0.0);
  std::size_t seg = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = std::min(static_cast<double>(i) * kProfileStepM, route.length());
    while (seg + 1 < segs.size() && route.segment_start(seg + 1) <= d) ++seg;
    const double lane_dist = segs[seg].begin + (d - route.segment_start(seg));
    const double limit = net.speed_limit_kmh(segs[seg].lane, lane_dist);
    double v = std::max((limit - params_.speed_below_limit_kmh) / 3.6, 2.0);
    const std::size_t a = i >= 2 ? i - 2 : 0, b = std::min(n - 1, i + 2);
    const double span = static_cast<double>(b - a) * kProfileStepM;
    const double curvature = std::abs(wrap(pts[b].heading - pts[a].heading)) / span;
    if (curvature > 1e-4) v = std::min(v, std::sqrt(params_.lateral_accel / curvature));
    profile_[i] = v;
  }
  // Reachable with comfortable braking: each point is at most what can be braked down from.
  for (std::size_t i = n - 1; i-- > 0;) {
    profile_[i] = std::min(profile_[i], std::sqrt(profile_[i + 1] * profile_[i + 1] +
                                                  2 * params_.comfort_decel * kProfileStepM));
  }
  integral_ = 0;
  yellow_go_light_ = yellow_stop_light_ = -1;
  stop_gap_ = stopped_gap_ = kNoStop;
  stopping_ = false;
}

double Autopilot::profile_speed(double progress_m) const {
  if (profile_.empty()) return 0;
  const std::size_t i = std::min(
      profile_.size() - 1, static_cast<std::size_t>(std::max(progress_m, 0.0) / kProfileStepM));
  return std::min(profile_[i], profile_[std::min(i + 1, profile_.size() - 1)]);
}

double Autopilot::steer(const world::World& world) const {
  const world::Measurements& m = world.measurements();
  const world::VehicleParams& car = world.ego().params();
  const double wheelbase = car.dimensions.wheelbase;
  const double v = std::max(m.speed_kmh / 3.6, 0.0);
  const double lookahead = params_.lookahead_m + params_.lookahead_s * v;
  const double yaw = m.pose.yaw;
  const double rx = m.pose.position.x - 0.5 * wheelbase * std::cos(yaw);
  const double ry = m.pose.position.y - 0.5 * wheelbase * std::sin(yaw);
  const map::Route& route = world.route();
  const double at = m.route_progress_m - 0.5 * wheelbase + lookahead;
  const map::RoutePoint target = route.point_at(at);
  // In tight turns the outer front corner swings wide of the path the rear axle follows; aiming
  // a little inside the curve keeps it off the next road's centre line, as drivers do.
  const double curvature_ahead =
      wrap(route.point_at(at + 1.0).heading - route.point_at(at - 1.0).heading) / 2.0;
  const double inside = std::clamp(params_.corner_cut_m2 * curvature_ahead, -0.4, 0.4);
  const double tx = target.position.x - std::sin(target.heading) * inside;
  const double ty = target.position.y + std::cos(target.heading) * inside;
  const double dx = tx - rx, dy = ty - ry;
  const double ld = std::max(std::hypot(dx, dy), 1.0);
  const double alpha = wrap(std::atan2(dy, dx) - yaw);
  const double curvature = 2.0 * std::sin(alpha) / ld;  // + left
  // The steering command sets the inner front wheel (Ackermann): turn the path's radius at the
  // rear axle into that wheel's angle.
  double wheel = 0;
  if (std::abs(curvature) > 1e-6) {
    const double radius = 1.0 / std::abs(curvature);
    const double inner = std::max(radius - 0.5 * car.dimensions.track, 0.5);
    wheel = std::copysign(std::atan(wheelbase / inner), curvature);
  }
  const double max_angle = car.max_wheel_angle_deg * std::numbers::pi / 180.0;
  return std::clamp(-wheel / max_angle, -1.0, 1.0);
}

double Autopilot::desired_accel(const world::World& world) {
  const world::Measurements& m = world.measurements();
  const map::Route& route = world.route();
  const auto& segs = route.segments();
  const double half = 0.5 * world.ego().params().dimensions.length;
  const double v = std::max(m.speed_kmh / 3.6, 0.0);
  const double progress = m.route_progress_m;
  target_speed_ = profile_speed(progress);
  double acc = idm(v, target_speed_, 1e9, 0, 0, params_);
  stop_gap_ = kNoStop;
  // A standing target `gap` metres ahead of the front bumper: a decisive stop (control()), or
  // the smooth IDM stop of old.
  auto stop_at = [&](double gap, double s0) {
    if (params_.decisive_stop)
      stop_gap_ = std::min(stop_gap_, std::max(gap - s0, 0.0));
    else
      acc = std::min(acc, idm(v, target_speed_, std::max(gap, 0.0), 0, s0, params_));
  };

  // The nearest vehicle ahead on the route's lanes.
  double gap = 1e9, lead = 0;
  for (std::size_t j = world.route_segment(); j < segs.size(); ++j) {
    const double start = route.segment_start(j);
    if (start - progress > kFollowHorizonM) break;
    const map::RouteSegment& s = segs[j];
    auto consider = [&](const world::Traffic::Occupant& o, bool sibling) {
      if (o.id == 0 || o.dist < s.begin || o.dist > s.end) return false;
      if (sibling && o.dist > kSiblingOverlapM) return false;
      const double rel = start + (o.dist - s.begin) - progress;
      if (rel <= 0.5) return false;
      const double g = rel - half - o.half_length;
      if (g < gap) gap = g, lead = o.speed;
      return true;
    };
    bool found = false;
    for (const auto& o : world.traffic().occupants(s.lane)) {
      if (consider(o, false)) {
        found = true;
        break;
      }
    }
    for (map::LaneId sib : world.lane_table()[s.lane].siblings) {
      for (const auto& o : world.traffic().occupants(sib)) {
        if (consider(o, true)) break;
      }
    }
    if (found) break;
  }
  // Vehicles in the corridor in front: going the same way (any lane geometry), or right ahead.
  const double c = std::cos(m.pose.yaw), sn = std::sin(m.pose.yaw);
  const bool relief = world.network().has_relief();
  for (const world::TrafficVehicle& o : world.traffic().vehicles()) {
    // A car on another level (under or over a bridge) is in no corridor of ours.
    if (relief && std::abs(o.z - m.pose.position.z) > map::kSameLevelM) continue;
    const double ex = o.x - m.pose.position.x, ey = o.y - m.pose.position.y;
    const double ahead = c * ex + sn * ey, side = -sn * ex + c * ey;
    const double rel_heading = std::abs(wrap(o.yaw - m.pose.yaw));
    const double lateral_room = 0.5 * (world.ego().params().dimensions.width + o.dims.width) + 0.2;
    const bool same_way = rel_heading < 0.25 * std::numbers::pi && ahead < 35.0;
    const bool right_ahead = ahead < half + 0.5 * o.dims.length + 4.0;
    if (ahead > 0 && std::abs(side) < lateral_room && (same_way || right_ahead)) {
      const double g = ahead - half - 0.5 * o.dims.length;
      const double along = same_way ? o.speed * std::cos(rel_heading) : 0.0;
      if (g < gap) gap = g, lead = along;
    }
  }
  if (gap < 1e8) {
    if (params_.decisive_stop && lead < kStandingMs)
      stop_at(gap, kStandingLeadGapM);
    else
      acc = std::min(acc, idm(v, target_speed_, gap, lead, params_.min_gap_m, params_));
  }

  // Stop line of a red or (stoppable) yellow light.
  if (m.light_index >= 0 && m.light != world::LightState::kGreen) {
    const double to_line = m.light_distance_m - half - params_.stop_margin_m;
    bool stop = m.light == world::LightState::kRed;
    if (m.light == world::LightState::kYellow) {
      const bool can_stop = to_line > 0 && v * v / (2 * to_line) <= params_.yellow_max_decel;
      // A decision to stop is kept: a car rolling towards the line would otherwise find, late,
      // that it can no longer stop comfortably and go on into the red.
      if (yellow_stop_light_ == m.light_index) {
        stop = true;
      } else if (yellow_go_light_ != m.light_index && can_stop) {
        stop = true;
        yellow_stop_light_ = m.light_index;
      }
      if (!stop) yellow_go_light_ = m.light_index;
    }
    if (m.light == world::LightState::kRed && yellow_go_light_ == m.light_index && to_line < 0) {
      stop = false;  // already over the line on yellow: clear the junction
    }
    if (stop) stop_at(to_line, 0.3);
  } else if (m.light == world::LightState::kGreen) {
    yellow_go_light_ = yellow_stop_light_ = -1;
  }

  // Yield before a junction whose conflicting paths are held by traffic.
  const map::RouteState& rs = world.route_state();
  if (rs.maneuver >= 0) {
    const map::Maneuver& man = route.maneuvers()[static_cast<std::size_t>(rs.maneuver)];
    const double to_entry = man.entry_m - progress - half;
    if (to_entry > -0.5 && to_entry < kYieldHorizonM) {
      map::LaneId lanes[8];
      int count = 0;
      for (std::size_t s = man.first_segment; s <= man.last_segment && count < 8; ++s) {
        lanes[count++] = segs[s].lane;
      }
      if (!world.traffic().junction_clear(lanes, count)) stop_at(to_entry - 1.0, 0.3);
    }
  }
  return acc;
}

void Autopilot::stop_control(double v, world::VehicleControl& out,
                             const world::VehicleParams& car) {
  if (stop_gap_ >= kNoStop) {
    stopping_ = false;
    stopped_gap_ = kNoStop;
    return;
  }
  const double d = stop_gap_;
  if (stopping_ && v < kStandstillMs) {
    if (stopped_gap_ >= kNoStop) stopped_gap_ = d;
    if (d > stopped_gap_ + kTargetMovedM) {  // the car ahead drove off: approach again
      stopping_ = false;
      stopped_gap_ = kNoStop;
      return;
    }
    out.throttle = 0;
    out.brake = params_.hold_brake;
    return;
  }
  const double need = v * v / (2.0 * std::max(d, 0.05));
  if (!stopping_ && (need >= params_.stop_start_decel || d < kCreepStopM)) {
    stopping_ = true;
    stopped_gap_ = kNoStop;
  }
  if (stopping_) {
    integral_ = 0;
    out.throttle = 0;
    out.brake = std::clamp(std::max(need, params_.stop_decel) * car.mass_kg / car.brake_force_n,
                           out.brake, 1.0);
  } else if (need >= params_.coast_decel) {  // roll towards it (braking for a curve stays)
    integral_ = 0;
    out.throttle = 0;
  }
}

world::VehicleControl Autopilot::control(const world::World& world) {
  const world::Measurements& m = world.measurements();
  const world::VehicleParams& car = world.ego().params();
  const double v = m.speed_kmh / 3.6;
  const double dt = world.config().control_dt;
  const double acc = std::clamp(desired_accel(world), -9.0, params_.max_accel);

  world::VehicleControl out;
  out.steer = steer(world);
  if (acc > -0.2) {
    // Feed-forward of the drive force that gives `acc` against drag and rolling resistance.
    const double resist =
        0.5 * 1.2 * car.drag_area_m2 * v * v + car.rolling_resistance * car.mass_kg * kGravity;
    const double max_force =
        std::min(car.max_drive_force_n, car.max_power_w / std::max(std::abs(v), 1.0));
    const double error = target_speed_ - v;
    if (std::abs(acc) < 0.5) integral_ = std::clamp(integral_ + error * dt, -5.0, 5.0);
    const double ff = (car.mass_kg * std::max(acc, 0.0) + resist) / max_force;
    out.throttle = std::clamp(ff + params_.speed_ki * integral_, 0.0, 1.0);
    if (acc < 0 && v < 0.3) {
      out.throttle = 0;
      out.brake = 0.3;  // hold at standstill
    }
  } else {
    integral_ = 0;
    out.brake = std::clamp(-acc * car.mass_kg / car.brake_force_n, 0.0, 1.0);
    if (v < 0.5) out.brake = std::max(out.brake, 0.3);
  }
  stop_control(v, out, car);  // a standing target ahead overrides the throttle
  return out;
}

}  // namespace e2e::agents
