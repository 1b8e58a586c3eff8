#include "core/world/traffic.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/world/angle.hpp"
#include "core/world/oriented_box.hpp"

namespace e2e::world {

namespace {

constexpr double kLookaheadM = 80.0;      // leaders and stop points are searched this far
constexpr double kPlanAheadM = 100.0;     // paths are planned at least this far
constexpr double kSiblingOverlapM = 8.0;  // junction lanes of one entry overlap this far
constexpr double kStopBeforeLineM = 1.0;
constexpr double kYellowStopDecel = 3.0;  // stop on yellow only if this suffices
constexpr double kCurveDecel = 1.5;       // for slowing ahead of curves
constexpr double kMinSafetyGapM = 0.3;

const Rgb kPalette[] = {{200, 30, 30},   {30, 60, 160},  {230, 230, 230}, {25, 25, 25},
                        {120, 120, 125}, {200, 170, 40}, {40, 120, 60},   {160, 160, 170},
                        {90, 40, 20},    {240, 120, 20}};

}  // namespace

Traffic::Traffic(const map::RoadNetwork& network, const JunctionConflicts& conflicts,
                 const LaneTable& lanes)
    : network_(network),
      conflicts_(conflicts),
      lanes_(lanes),
      occupancy_(network.lanes().size()),
      holders_(network.lanes().size(), 0) {}

void Traffic::reset(std::uint64_t seed, const TrafficOptions& options, const EgoPresence& ego) {
  random_ = SeededRandom(seed ^ 0x7AFF1C0000000001ull);
  options_ = options;
  vehicles_.clear();
  vehicles_.reserve(static_cast<std::size_t>(std::max(options.vehicles, 0)));
  for (int i = 0; i < options.vehicles; ++i) {
    TrafficVehicle v;
    v.id = i + 1;
    v.margin_kmh = random_.uniform(5.0, 15.0);
    v.idm.time_headway = random_.uniform(1.2, 1.8);
    v.idm.min_gap = random_.uniform(2.0, 3.0);
    v.idm.max_accel = random_.uniform(1.2, 2.0);
    v.dims.length = random_.uniform(4.2, 5.0);
    v.dims.width = random_.uniform(1.75, 2.0);
    v.dims.height = random_.uniform(1.4, 1.7);
    v.dims.wheelbase = 0.6 * v.dims.length;
    v.dims.track = v.dims.width - 0.3;
    v.color = kPalette[random_.index(std::size(kPalette))];
    vehicles_.push_back(v);
    if (!spawn(vehicles_.back(), ego, options.start_ego_distance_m)) {
      vehicles_.pop_back();
      break;
    }
  }
  for (auto& list : occupancy_) list.reserve(8);
  rebuild_occupancy(ego);
}

bool Traffic::spawn(TrafficVehicle& v, const EgoPresence& ego, double ego_distance) {
  const auto& spawns = lanes_.spawn_lanes();
  if (spawns.empty()) return false;
  const double half = 0.5 * v.dims.length;
  for (int attempt = 0; attempt < 200; ++attempt) {
    const map::LaneId lane = spawns[random_.index(spawns.size())];
    const double len = lanes_[lane].length;
    const double dist = random_.uniform(half + 1.0, len - half - 1.0);
    const map::LanePoint p = network_.lane_point(lane, dist);
    if (std::hypot(p.center.x - ego.x, p.center.y - ego.y) < ego_distance) continue;
    const bool crowded = std::any_of(vehicles_.begin(), vehicles_.end(), [&](const auto& o) {
      return o.id != v.id && o.lane != map::kNoLane &&
             std::hypot(o.x - p.center.x, o.y - p.center.y) < options_.spawn_clearance_m;
    });
    if (crowded) continue;
    v.lane = lane;
    v.dist = dist;
    v.speed = 0;
    v.accel = 0;
    v.path[0] = lane;
    v.path_len = 1;
    v.committed = false;
    v.stuck_s = 0;
    v.waiting_red = false;
    extend_path(v);
    place(v);
    v.prev_x = v.x;
    v.prev_y = v.y;
    v.prev_yaw = v.yaw;
    v.prev_z = v.z;
    v.prev_pitch = v.pitch;
    return true;
  }
  return false;
}

void Traffic::extend_path(TrafficVehicle& v) {
  double ahead = -v.dist;
  for (int k = 0; k < v.path_len; ++k) ahead += lanes_[v.path[k]].length;
  while (ahead < kPlanAheadM && v.path_len < kTrafficPathCapacity) {
    const auto& next = lanes_[v.path[v.path_len - 1]].next;
    if (next.empty()) break;
    const map::LaneId chosen = next[random_.index(next.size())];
    v.path[v.path_len++] = chosen;
    ahead += lanes_[chosen].length;
  }
}

void Traffic::place(TrafficVehicle& v) {
  const map::LanePoint p =
      network_.lane_point(v.lane, std::clamp(v.dist, 0.0, lanes_[v.lane].length));
  v.prev_x = v.x;
  v.prev_y = v.y;
  v.prev_yaw = v.yaw;
  v.prev_z = v.z;
  v.prev_pitch = v.pitch;
  const double moved = distance(p.center.x, p.center.y, v.x, v.y);
  if (moved > 1e-3 && moved < 5.0) {
    v.wheel_steer = std::atan(v.dims.wheelbase * wrap_angle(p.heading - v.yaw) / moved);
  }
  v.wheel_spin += moved / v.dims.wheel_radius;
  v.x = p.center.x;
  v.y = p.center.y;
  v.yaw = p.heading;
  v.z = p.z;
  v.pitch = p.grade != 0 ? std::atan(p.grade) : 0.0;
}

void Traffic::rebuild_occupancy(const EgoPresence& ego) {
  for (auto& list : occupancy_) list.clear();
  std::fill(holders_.begin(), holders_.end(), 0);
  for (const TrafficVehicle& v : vehicles_) {
    occupancy_[v.lane].push_back({v.id, v.dist, v.speed, 0.5 * v.dims.length});
    if (lanes_[v.lane].in_junction || v.committed) hold_path_junction(v, +1);
  }
  if (ego.lane != map::kNoLane) {
    occupancy_[ego.lane].push_back({0, ego.dist, ego.speed, 0.5 * ego.length});
  }
  for (int i = 0; i < ego.junction_lane_count; ++i) ++holders_[ego.junction_lanes[i]];
  for (auto& list : occupancy_) {
    if (list.size() > 1) {
      std::sort(list.begin(), list.end(),
                [](const Occupant& a, const Occupant& b) { return a.dist < b.dist; });
    }
  }
}

// The junction lanes of the vehicle's current junction, or of the next one it has claimed.
void Traffic::hold_path_junction(const TrafficVehicle& v, int delta) {
  int k = 0;
  if (!lanes_[v.path[0]].in_junction) {
    while (k < v.path_len && !lanes_[v.path[k]].in_junction) ++k;
  }
  for (; k < v.path_len && lanes_[v.path[k]].in_junction; ++k) holders_[v.path[k]] += delta;
}

bool Traffic::junction_clear(const map::LaneId* lanes, int count) const {
  for (int i = 0; i < count; ++i) {
    for (map::LaneId c : conflicts_.conflicts(lanes[i])) {
      if (holders_[c] > 0) return false;
    }
  }
  return true;
}

Traffic::Constraint Traffic::leader(const TrafficVehicle& v, const EgoPresence& ego) const {
  Constraint best;
  const double half = 0.5 * v.dims.length;
  double start = -v.dist;  // from the vehicle's centre to the entry of path[k]
  for (int k = 0; k < v.path_len && start < kLookaheadM; ++k) {
    const map::LaneId lane = v.path[k];
    bool found = false;
    for (const Occupant& o : occupancy_[lane]) {
      const double rel = start + o.dist;
      if (o.id == v.id || rel <= 0.01) continue;
      const double gap = rel - half - o.half_length;
      if (gap < best.gap) best = {gap, o.speed, false, o.id};
      found = true;
      break;
    }
    if (lanes_[lane].in_junction) {
      for (map::LaneId sib : lanes_[lane].siblings) {
        for (const Occupant& o : occupancy_[sib]) {
          if (o.dist > kSiblingOverlapM) break;
          const double rel = start + o.dist;
          if (o.id == v.id || rel <= 0.01) continue;
          const double gap = rel - half - o.half_length;
          if (gap < best.gap) best = {gap, o.speed, false, o.id};
          found = true;
          break;
        }
      }
    }
    if (found) break;
    start += lanes_[lane].length;
  }
  if (best.leader > 0) {
    const TrafficVehicle& l = vehicles_[static_cast<std::size_t>(best.leader - 1)];
    best.red = l.waiting_red;
  }
  // The ego anywhere in the corridor ahead, on the lane graph or not.
  const double c = std::cos(v.yaw), s = std::sin(v.yaw);
  const double ex = ego.x - v.x, ey = ego.y - v.y;
  const double ahead = c * ex + s * ey, side = -s * ex + c * ey;
  const bool same_level = std::abs(ego.z - v.z) <= map::kSameLevelM;
  if (same_level && ahead > 0 && ahead < 30.0 &&
      std::abs(side) < 0.5 * (v.dims.width + ego.width) + 0.3) {
    const double gap = ahead - half - 0.5 * ego.length;
    if (gap < best.gap) {
      best = {gap, std::max(0.0, ego.speed * std::cos(wrap_angle(ego.yaw - v.yaw))), false, 0};
    }
  }
  return best;
}

Traffic::Constraint Traffic::junction_rules(TrafficVehicle& v,
                                            const TrafficLightController& lights) {
  Constraint none;
  if (lanes_[v.lane].in_junction || v.committed) return none;
  double start = -v.dist;
  int k = 0;
  for (; k + 1 < v.path_len; ++k) {
    start += lanes_[v.path[k]].length;
    if (start > kLookaheadM) return none;
    if (lanes_[v.path[k + 1]].in_junction) break;
  }
  if (k + 1 >= v.path_len) return none;
  const double to_line = start - 0.5 * v.dims.length;  // front bumper to the stop line
  const Constraint stop{to_line - kStopBeforeLineM, 0.0, false, -1};

  const int light = lights.light_of_lane(v.path[k]);
  if (light >= 0) {
    const LightState state = lights.state(light);
    if (state == LightState::kRed) return {stop.gap, 0.0, true, -1};
    if (state == LightState::kYellow && to_line > v.speed * v.speed / (2 * kYellowStopDecel)) {
      return {stop.gap, 0.0, true, -1};
    }
  }
  int first = k + 1, last = first;
  while (last < v.path_len && lanes_[v.path[last]].in_junction) ++last;
  if (!junction_clear(&v.path[first], last - first)) return stop;
  if (last < v.path_len) {
    // Do not enter unless the exit lane has room: a car stuck in the junction blocks everyone.
    for (const Occupant& o : occupancy_[v.path[last]]) {
      if (o.dist - o.half_length < v.dims.length + 2.0 && o.speed < 2.0) return stop;
      break;
    }
  }
  const double commit = v.speed * v.speed / (2 * v.idm.comfort_decel) + 4.0;
  if (to_line < commit) {
    v.committed = true;
    hold_path_junction(v, +1);
  }
  return none;
}

double Traffic::desired_speed(const TrafficVehicle& v) const {
  const double limit = network_.speed_limit_kmh(v.lane, v.dist);
  double target = std::max((limit - v.margin_kmh) / 3.6, 3.0);
  double start = -v.dist;
  for (int k = 0; k < v.path_len && start < 40.0; ++k) {
    const double d = std::max(0.0, start - 0.5 * v.dims.length);
    const double curve = lanes_[v.path[k]].curve_speed;
    target = std::min(target, std::sqrt(curve * curve + 2 * kCurveDecel * d));
    start += lanes_[v.path[k]].length;
  }
  return target;
}

void Traffic::advance(TrafficVehicle& v, double ds) {
  v.dist += ds;
  while (v.dist > lanes_[v.lane].length && v.path_len > 1) {
    const bool was_junction = lanes_[v.lane].in_junction;
    v.dist -= lanes_[v.lane].length;
    std::copy(v.path.begin() + 1, v.path.begin() + v.path_len, v.path.begin());
    --v.path_len;
    v.lane = v.path[0];
    if (was_junction && !lanes_[v.lane].in_junction) v.committed = false;
  }
  extend_path(v);
}

void Traffic::step(double dt, const TrafficLightController& lights, const EgoPresence& ego) {
  rebuild_occupancy(ego);
  for (TrafficVehicle& v : vehicles_) {
    Constraint c = leader(v, ego);
    const Constraint j = junction_rules(v, lights);
    if (j.gap < c.gap) c = j;
    IdmParams idm = v.idm;
    idm.desired_speed = desired_speed(v);
    const double acc = idm_acceleration(idm, v.speed, c.gap < 1e8 ? c.gap : -1.0, c.speed);
    double speed = std::max(0.0, v.speed + acc * dt);
    double ds = 0.5 * (v.speed + speed) * dt;
    if (c.gap < 1e8) {
      // The model keeps its gaps; this only guards against a leader that appeared too close.
      const double room = std::max(0.0, c.gap - kMinSafetyGapM);
      if (ds > room) {
        ds = room;
        speed = std::min(speed, room / dt);
      }
    }
    v.speed = speed;
    v.accel = acc;
    advance(v, ds);
    place(v);
    v.waiting_red = c.red && v.speed < 1.0;
    if (v.speed < 0.3 && !v.waiting_red) {
      v.stuck_s += dt;
    } else if (v.speed > 1.0 || v.waiting_red) {
      v.stuck_s = 0;
    }
    if (v.stuck_s > options_.respawn_after_s) {
      if (v.committed || lanes_[v.lane].in_junction) hold_path_junction(v, -1);
      TrafficVehicle saved = v;
      if (spawn(v, ego, options_.respawn_ego_distance_m)) {
        ++v.respawns;
      } else {
        v = saved;
        v.stuck_s = 0;
        if (v.committed || lanes_[v.lane].in_junction) hold_path_junction(v, +1);
      }
    }
  }
}

int Traffic::overlapping_pairs() const {
  int pairs = 0;
  for (std::size_t i = 0; i < vehicles_.size(); ++i) {
    for (std::size_t k = i + 1; k < vehicles_.size(); ++k) {
      const TrafficVehicle& a = vehicles_[i];
      const TrafficVehicle& b = vehicles_[k];
      const OrientedBox ba{a.x, a.y, a.yaw, 0.5 * a.dims.length, 0.5 * a.dims.width};
      const OrientedBox bb{b.x, b.y, b.yaw, 0.5 * b.dims.length, 0.5 * b.dims.width};
      if (boxes_overlap(ba, bb)) ++pairs;
    }
  }
  return pairs;
}

void Traffic::fill_snapshot(std::vector<VehicleSnapshot>& out) const {
  for (const TrafficVehicle& v : vehicles_) {
    VehicleSnapshot s;
    s.id = v.id;
    s.ego = false;
    s.pose.position = {v.x, v.y, v.z};
    s.pose.rotation = {std::cos(0.5 * v.yaw), 0.0, 0.0, std::sin(0.5 * v.yaw)};
    if (v.pitch != 0) {
      // Yaw about z, then nose up about the body's left axis (y): q = q_z(yaw) q_y(-pitch).
      const double cz = std::cos(0.5 * v.yaw), sz = std::sin(0.5 * v.yaw);
      const double cy = std::cos(-0.5 * v.pitch), sy = std::sin(-0.5 * v.pitch);
      s.pose.rotation = {cz * cy, -sz * sy, cz * sy, sz * cy};
    }
    s.pose.yaw = v.yaw;
    s.dimensions = v.dims;
    s.color = v.color;
    s.speed_mps = v.speed;
    s.wheel_steer_rad = v.wheel_steer;
    s.wheel_spin_rad = v.wheel_spin;
    s.braking = v.accel < -0.5 || (v.speed < 0.1 && v.waiting_red);
    out.push_back(s);
  }
}

}  // namespace e2e::world
