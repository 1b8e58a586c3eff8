#include "core/world/infraction_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/world/angle.hpp"
#include "core/world/collision_groups.hpp"

namespace e2e::world {

namespace {

bool painted(map::odr::MarkType t) {
  using map::odr::MarkType;
  return t != MarkType::kNone && t != MarkType::kGrass && t != MarkType::kCurb;
}

double wrap(double a) {
  return wrap_angle(a);
}

double cross(double ax, double ay, double bx, double by, double cx, double cy) {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

bool segments_cross(double ax, double ay, double bx, double by, double cx, double cy, double dx,
                    double dy) {
  const double d1 = cross(cx, cy, dx, dy, ax, ay), d2 = cross(cx, cy, dx, dy, bx, by);
  const double d3 = cross(ax, ay, bx, by, cx, cy), d4 = cross(ax, ay, bx, by, dx, dy);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

}  // namespace

RoadLines::RoadLines(const map::RoadNetwork& network) {
  const auto& marks_in = network.marks();
  const auto& roads = network.document().roads;
  for (std::size_t i = 0; i < marks_in.size(); ++i) {
    // Inside junctions every path crosses other paths' lines; only lines of ordinary roads count.
    const bool junction_road = roads[static_cast<std::size_t>(marks_in[i].road)].junction != "-1";
    if (painted(marks_in[i].type) && !junction_road) {
      marks.add(marks_in[i].points, static_cast<int>(i), &marks_in[i].z);
    }
  }
  marks.build();
  const auto& curbs_in = network.curbs();
  for (std::size_t i = 0; i < curbs_in.size(); ++i) {
    curbs.add(curbs_in[i].points, static_cast<int>(i));
  }
  curbs.build();
}

InfractionMonitor::InfractionMonitor(const map::RoadNetwork& network, const RoadLines& lines,
                                     double stuck_after_s)
    : network_(network), lines_(lines), stuck_after_s_(stuck_after_s) {}

void InfractionMonitor::reset(const EgoSample& start) {
  events_.clear();
  counters_ = {};
  mark_touch_ = curb_touch_ = -1e9;
  touching_.reserve(16);
  contacts_seen_.clear();
  pending_recovery_.clear();
  red_since_.clear();
  opposite_ = offroad_ = false;
  opposite_since_ = opposite_off_since_ = offroad_off_since_ = -1e9;
  best_progress_ = 0;
  progress_time_ = start.time_s;
  stuck_reported_ = deviation_reported_ = completed_reported_ = false;
  touch_lines(start, true);
  lane_states(start, true);
}

InfractionEvent InfractionMonitor::base(const EgoSample& ego, InfractionKind kind,
                                        Severity severity) const {
  InfractionEvent e;
  e.kind = kind;
  e.severity = severity;
  e.time_s = ego.time_s;
  e.step = ego.step;
  e.x = ego.x;
  e.y = ego.y;
  e.ego_speed_kmh = ego.speed_kmh;
  e.lane = ego.location.lane;
  return e;
}

void InfractionMonitor::emit(InfractionEvent e) {
  ++counters_.by_kind[static_cast<int>(e.kind)];
  FailureCounts& f = counters_.failures;
  switch (e.severity) {
    case Severity::kMinor:
      ++f.minor;
      break;
    case Severity::kModerate:
      ++f.moderate;
      break;
    case Severity::kSevere:
      ++f.severe;
      break;
    case Severity::kCatastrophic:
      ++f.catastrophic;
      break;
    case Severity::kNone:
      break;
  }
  if (e.kind == InfractionKind::kStaticNoRecovery) --f.moderate;  // the collision, now severe
  events_.push_back(e);
}

void InfractionMonitor::touch_lines(const EgoSample& ego, bool prime) {
  const double* level = ego.has_relief ? &ego.z : nullptr;
  lines_.marks.touching(ego.footprint, touching_, level);
  if (!touching_.empty()) {
    if (!prime && ego.time_s - mark_touch_ > kRetouchGapS) {
      const map::MarkLine& mark = network_.marks()[static_cast<std::size_t>(touching_.front())];
      InfractionEvent e = base(ego, InfractionKind::kLaneLineTouch, Severity::kMinor);
      e.mark_type = mark.type;
      e.mark_color = mark.color;
      e.other = touching_.front();
      emit(e);
    }
    mark_touch_ = ego.time_s;
  }
  lines_.curbs.touching(ego.footprint, touching_);
  if (!touching_.empty()) {
    if (!prime && ego.time_s - curb_touch_ > kRetouchGapS) {
      InfractionEvent e = base(ego, InfractionKind::kCurbTouch, Severity::kMinor);
      e.other = touching_.front();
      emit(e);
    }
    curb_touch_ = ego.time_s;
  }
}

void InfractionMonitor::lane_states(const EgoSample& ego, bool prime) {
  const map::Location& loc = ego.location;
  const bool opposite = loc.lane != map::kNoLane && loc.on_lane && !loc.in_junction &&
                        std::abs(loc.heading_error) > 0.5 * std::numbers::pi;
  if (opposite && !opposite_ && (prime || ego.time_s - opposite_off_since_ > kRetouchGapS)) {
    if (!prime) emit(base(ego, InfractionKind::kOppositeLane, Severity::kCatastrophic));
    opposite_ = true;
  } else if (!opposite && opposite_) {
    opposite_ = false;
  }
  if (!opposite) opposite_off_since_ = ego.time_s;

  const bool offroad = loc.lane == map::kNoLane || !loc.on_lane;
  if (offroad && !offroad_ && (prime || ego.time_s - offroad_off_since_ > kRetouchGapS)) {
    if (!prime) emit(base(ego, InfractionKind::kOffRoad, Severity::kSevere));
    offroad_ = true;
  } else if (!offroad && offroad_) {
    offroad_ = false;
  }
  if (!offroad) offroad_off_since_ = ego.time_s;
}

void InfractionMonitor::collisions(const EgoSample& ego, const std::vector<EgoContact>& contacts,
                                   const Traffic& traffic) {
  bool static_contact = false;
  for (const EgoContact& c : contacts) {
    const auto kind = static_cast<BodyKind>(c.kind);
    const bool vehicle = kind == BodyKind::kTraffic;
    const bool solid =
        kind == BodyKind::kExtrusion || kind == BodyKind::kBox || kind == BodyKind::kCylinder;
    if (!vehicle && !solid) continue;
    static_contact = static_contact || solid;
    auto it = std::find_if(contacts_seen_.begin(), contacts_seen_.end(), [&](const Contact& s) {
      return s.kind == c.kind && s.index == c.index;
    });
    const bool fresh = it == contacts_seen_.end() || ego.time_s - it->last > kRetouchGapS;
    if (it == contacts_seen_.end()) {
      contacts_seen_.push_back({c.kind, c.index, ego.time_s});
    } else {
      it->last = ego.time_s;
    }
    if (!fresh) continue;
    InfractionEvent e =
        base(ego, vehicle ? InfractionKind::kVehicleCollision : InfractionKind::kStaticCollision,
             Severity::kModerate);
    e.x = c.x;
    e.y = c.y;
    e.other = c.index;
    e.impulse = c.impulse;
    if (vehicle) {
      const auto& vs = traffic.vehicles();
      const std::size_t i = static_cast<std::size_t>(c.index - 1);
      const double other_yaw = i < vs.size() ? vs[i].yaw : ego.yaw;
      e.relative_heading = wrap(other_yaw - ego.yaw);
      e.collision = classify_vehicle_collision(ego.x, ego.y, ego.yaw, c.x, c.y, other_yaw);
      e.severity = vehicle_collision_severity(e.collision, ego.speed_kmh);
    } else {
      e.static_kind = c.kind;
      pending_recovery_.push_back({events_.size(), ego.time_s, ego.x, ego.y});
    }
    emit(e);
  }
  for (std::size_t i = 0; i < pending_recovery_.size();) {
    const Pending& p = pending_recovery_[i];
    const bool recovered =
        !static_contact && std::hypot(ego.x - p.x, ego.y - p.y) >= kRecoverDistanceM;
    if (recovered) {
      pending_recovery_.erase(pending_recovery_.begin() + static_cast<std::ptrdiff_t>(i));
      continue;
    }
    if (ego.time_s - p.time >= kRecoverTimeS) {
      InfractionEvent e = base(ego, InfractionKind::kStaticNoRecovery, Severity::kSevere);
      e.other = static_cast<int>(p.event);
      emit(e);
      pending_recovery_.erase(pending_recovery_.begin() + static_cast<std::ptrdiff_t>(i));
      continue;
    }
    ++i;
  }
}

void InfractionMonitor::red_lights(const EgoSample& ego, const TrafficLightController& lights) {
  const auto& all = network_.traffic_lights();
  const bool first = red_since_.size() != all.size();
  if (first) red_since_.assign(all.size(), kNotRed);
  for (std::size_t li = 0; li < all.size(); ++li) {
    if (lights.state(static_cast<int>(li)) != LightState::kRed) {
      red_since_[li] = kNotRed;
      continue;
    }
    if (red_since_[li] == kNotRed) red_since_[li] = first ? kRedBeforeStart : ego.time_s;
    for (const map::StopLine& line : all[li].stop_lines) {
      if (std::abs(line.center.x - ego.x) > 20 || std::abs(line.center.y - ego.y) > 20) continue;
      // A stop line on a road below (or above) the ego's is not the ego's to cross.
      if (ego.has_relief &&
          std::abs(network_.lane(line.lane).samples.back().z - ego.z) > map::kSameLevelM) {
        continue;
      }
      if (!segments_cross(ego.prev_x, ego.prev_y, ego.x, ego.y, line.left.x, line.left.y,
                          line.right.x, line.right.y)) {
        continue;
      }
      const double along = (ego.x - ego.prev_x) * std::cos(line.heading) +
                           (ego.y - ego.prev_y) * std::sin(line.heading);
      if (along <= 0) continue;
      InfractionEvent e = base(ego, InfractionKind::kRedLightRun, Severity::kCatastrophic);
      e.other = static_cast<int>(li);
      e.lane = line.lane;
      e.light_red_s = red_since_[li] == kRedBeforeStart ? -1 : ego.time_s - red_since_[li];
      emit(e);
    }
  }
}

void InfractionMonitor::route_events(const EgoSample& ego, const map::RouteState& route) {
  if (route.progress_m > best_progress_ + kProgressEpsM) {
    best_progress_ = route.progress_m;
    progress_time_ = ego.time_s;
  }
  if (!stuck_reported_ && !route.completed && ego.time_s - progress_time_ >= stuck_after_s_) {
    stuck_reported_ = true;
    emit(base(ego, InfractionKind::kStuck, Severity::kNone));
  }
  if (!deviation_reported_ && route.off_route) {
    deviation_reported_ = true;
    emit(base(ego,
              route.wrong_turn ? InfractionKind::kIgnoredCommand : InfractionKind::kRouteDeviation,
              Severity::kSevere));
  }
  if (!completed_reported_ && route.completed) {
    completed_reported_ = true;
    emit(base(ego, InfractionKind::kRouteCompleted, Severity::kNone));
  }
}

void InfractionMonitor::update(const EgoSample& ego, const std::vector<EgoContact>& contacts,
                               const Traffic& traffic, const TrafficLightController& lights,
                               const map::RouteState& route) {
  touch_lines(ego, false);
  lane_states(ego, false);
  collisions(ego, contacts, traffic);
  red_lights(ego, lights);
  route_events(ego, route);
}

}  // namespace e2e::world
