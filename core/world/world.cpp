#include "core/world/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>

#include "core/base/error.hpp"
#include "core/base/seeded_random.hpp"
#include "core/map/default_route.hpp"
#include "core/map/random_route.hpp"
#include "core/map/town_catalog.hpp"
#include "core/world/leaderboard_score.hpp"
#include "core/world/static_scene_parts.hpp"

namespace e2e::world {

namespace {

constexpr double kMaxSubstepS = 0.01 + 1e-12;
constexpr double kLightHorizonM = 60.0;
constexpr int kMaxVehicles = 300;
constexpr double kDeg = std::numbers::pi / 180.0;

class Fnv {
 public:
  void add(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h_ = (h_ ^ p[i]) * 1099511628211ull;
  }
  void add(double v) { add(&v, sizeof v); }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 1469598103934665603ull;
};

}  // namespace

const char* episode_status_name(EpisodeStatus status) {
  switch (status) {
    case EpisodeStatus::kRunning:
      return "running";
    case EpisodeStatus::kCompleted:
      return "completed";
    case EpisodeStatus::kOffRoute:
      return "off_route";
    case EpisodeStatus::kStuck:
      return "stuck";
    case EpisodeStatus::kCollision:
      return "collision";
    case EpisodeStatus::kTimeLimit:
      return "time_limit";
  }
  return "running";
}

World::World() = default;

World::~World() {
  bodies_.reset();
  ego_.reset();
  physics_.reset();
}

void World::validate(const EpisodeConfig& c) const {
  weather_by_name(c.weather);
  require(c.vehicles >= -1 && c.vehicles <= kMaxVehicles,
          "episode: vehicles must be -1 (town default) or 0.." + std::to_string(kMaxVehicles) +
              ", got " + std::to_string(c.vehicles));
  require(std::isfinite(c.control_dt) && c.control_dt > 0 && c.control_dt <= 1.0,
          "episode: control_dt must be in (0, 1] s, got " + std::to_string(c.control_dt));
  require(c.physics_substeps >= 1 && c.control_dt / c.physics_substeps <= kMaxSubstepS,
          "episode: physics substeps must be at least 100 Hz (control_dt / physics_substeps <= "
          "0.01 s), got " +
              std::to_string(c.physics_substeps) + " substeps of " + std::to_string(c.control_dt) +
              " s");
  require(std::isfinite(c.time_limit_s) && c.time_limit_s >= 0,
          "episode: time_limit_s must be 0 (automatic) or positive");
  require(std::isfinite(c.stuck_after_s) && c.stuck_after_s > 0,
          "episode: stuck_after_s must be positive");
  require(c.route != RouteChoice::kRandom ||
              (std::isfinite(c.random_route_length_m) && c.random_route_length_m > 0),
          "episode: random_route_length_m must be positive");
  require(c.route != RouteChoice::kGiven || !c.route_segments.empty(),
          "episode: route kGiven needs route_segments");
}

void World::load_town(const EpisodeConfig& config) {
  for (auto& t : towns_) {
    if (t->name == config.town && t->scene_seed == config.scene_seed) {
      assets_ = t.get();
      return;
    }
  }
  towns_.push_back(
      std::make_unique<TownAssets>(map::open_town(config.town), config.town, config.scene_seed));
  assets_ = towns_.back().get();
}

map::Route World::make_route(const EpisodeConfig& config) const {
  switch (config.route) {
    case RouteChoice::kDefault:
      return map::default_route(assets_->network);
    case RouteChoice::kRandom:
      return map::random_route(assets_->network, config.seed, config.random_route_length_m);
    case RouteChoice::kGiven:
      return map::Route(assets_->network, config.route_segments);
  }
  return map::default_route(assets_->network);
}

void World::place_ego(std::uint64_t seed) {
  SeededRandom random(seed ^ 0x2EC0FE7ull);
  const map::RoutePoint start = route().start();
  const map::RouteSegment& first = route().segments().front();
  const double width = network().lane_point(first.lane, first.begin).width;
  const double car_half = 0.5 * config_.ego.dimensions.width;
  RecoveryStart kind = config_.recovery;
  if (kind == RecoveryStart::kRandom) {
    kind = static_cast<RecoveryStart>(1 + random.index(4));
  }
  const double side = random.chance(0.5) ? 1.0 : -1.0;
  double lateral = 0, heading = 0;
  switch (kind) {
    case RecoveryStart::kOffCentre:
      lateral = side * random.uniform(0.6, 1.1);
      break;
    case RecoveryStart::kHeadingError:
      heading = side * random.uniform(12.0, 25.0) * kDeg;
      break;
    case RecoveryStart::kAcrossCentreLine:
      lateral = 0.5 * width + random.uniform(0.4, 0.8);
      heading = random.uniform(5.0, 12.0) * kDeg;
      break;
    case RecoveryStart::kAtCurb:
      lateral = -(0.5 * width - car_half - random.uniform(0.1, 0.3));
      break;
    case RecoveryStart::kNone:
    case RecoveryStart::kRandom:
      break;
  }
  const double x = start.position.x - std::sin(start.heading) * lateral;
  const double y = start.position.y + std::cos(start.heading) * lateral;
  const double yaw = start.heading + heading;
  if (network().has_relief()) {
    // On a road with height the car stands on its start lane's surface, pitched with it.
    const map::LanePoint p = network().lane_point(first.lane, first.begin);
    const double lean = p.width > 1e-9 ? (p.z_left - p.z_right) / p.width : 0.0;
    ego_ = std::make_unique<EgoVehicle>(physics_->bullet(), config_.ego, x, y, yaw,
                                        p.z + lateral * lean, std::atan(p.grade));
    return;
  }
  ego_ = std::make_unique<EgoVehicle>(physics_->bullet(), config_.ego, x, y, yaw,
                                      surface_z(network(), x, y));
}

void World::reset(const EpisodeConfig& config) {
  validate(config);
  const WeatherPreset& weather = weather_by_name(config.weather);
  load_town(config);
  map::Route route = make_route(config);

  bodies_.reset();
  ego_.reset();
  physics_.reset();
  config_ = config;
  weather_ = &weather;
  follower_.emplace(std::move(route));
  lights_ = std::make_unique<TrafficLightController>(network(), assets_->conflicts, config.lights);
  lights_->reset(config.seed);
  physics_ = std::make_unique<PhysicsWorld>(assets_->colliders);
  place_ego(config.seed);

  time_ = 0;
  step_ = 0;
  segment_ = 0;
  status_ = EpisodeStatus::kRunning;
  prev_x_ = ego_->pose().position.x;
  prev_y_ = ego_->pose().position.y;
  measurements_ = {};
  update_measurements();

  traffic_ = std::make_unique<Traffic>(network(), assets_->conflicts, assets_->lanes);
  TrafficOptions traffic;
  traffic.vehicles = config.vehicles < 0 ? default_vehicle_count(config.town) : config.vehicles;
  traffic_->reset(config.seed, traffic, presence());
  bodies_ = std::make_unique<TrafficBodies>(physics_->bullet(), traffic_->vehicles());

  int lit = 0;
  for (const map::Maneuver& m : this->route().maneuvers()) {
    lit += network().junctions()[m.junction].lights.empty() ? 0 : 1;
  }
  time_limit_s_ = config.time_limit_s > 0
                      ? config.time_limit_s
                      : this->route().length() / (10.0 / 3.6) + 10.0 + 30.0 * lit;
  monitor_ = std::make_unique<InfractionMonitor>(network(), assets_->lines, config.stuck_after_s);
  monitor_->reset(sample());
  contacts_.reserve(16);
  substep_contacts_.reserve(16);
}

EgoPresence World::presence() const {
  EgoPresence p;
  const Pose pose = ego_->pose();
  p.x = pose.position.x;
  p.y = pose.position.y;
  p.yaw = pose.yaw;
  p.z = pose.position.z;
  p.speed = ego_->speed_mps();
  p.length = config_.ego.dimensions.length;
  p.width = config_.ego.dimensions.width;
  if (measurements_.on_lane) {
    p.lane = measurements_.lane;
    p.dist = location_.dist;
  }
  const map::RouteState& rs = route_state();
  if (rs.maneuver < 0) return p;
  const map::Maneuver& m = route().maneuvers()[static_cast<std::size_t>(rs.maneuver)];
  const double to_entry = m.entry_m - rs.progress_m;
  const double braking = p.speed * p.speed / (2 * 3.0) + 5.0;
  const bool inside = rs.progress_m >= m.entry_m && rs.progress_m <= m.exit_m;
  if (inside || (to_entry < braking && p.speed > 1.0)) {
    for (std::size_t s = m.first_segment; s <= m.last_segment && p.junction_lane_count < 4; ++s) {
      p.junction_lanes[p.junction_lane_count++] = route().segments()[s].lane;
    }
  }
  return p;
}

EgoSample World::sample() const {
  EgoSample s;
  s.time_s = time_;
  s.step = step_;
  const Pose pose = ego_->pose();
  s.x = pose.position.x;
  s.y = pose.position.y;
  s.yaw = pose.yaw;
  s.z = pose.position.z;
  s.has_relief = network().has_relief();
  s.speed_kmh = 3.6 * ego_->speed_mps();
  s.prev_x = prev_x_;
  s.prev_y = prev_y_;
  ego_->footprint(s.footprint);
  s.location = location_;
  return s;
}

void World::update_measurements() {
  Measurements& m = measurements_;
  const Pose pose = ego_->pose();
  // On a network with height the ego is localised in 3D (on a bridge, not on the road below).
  const bool relief = network().has_relief();
  const map::RouteState& rs =
      relief ? follower_->update(pose.position.x, pose.position.y, pose.yaw, pose.position.z)
             : follower_->update(pose.position.x, pose.position.y, pose.yaw);
  m.time_s = time_;
  m.step = step_;
  m.pose = pose;
  m.speed_kmh = 3.6 * ego_->speed_mps();
  m.yaw_rate = ego_->yaw_rate();
  m.control = ego_->control();
  location_ = relief
                  ? network().locate_3d(pose.position.x, pose.position.y, pose.position.z, pose.yaw)
                  : network().locate(pose.position.x, pose.position.y, pose.yaw);
  const map::Location& loc = location_;
  m.lane = loc.lane;
  m.lane_offset_m = loc.offset;
  m.heading_error_rad = loc.heading_error;
  m.on_lane = loc.on_lane;
  m.in_junction = loc.in_junction;
  if (loc.lane != map::kNoLane) m.speed_limit_kmh = loc.speed_limit_kmh;

  const map::Route& r = route();
  m.command = rs.command;
  m.route_progress = rs.progress;
  m.route_progress_m = rs.progress_m;
  m.route_length_m = r.length();
  m.distance_to_junction_m = rs.distance_to_junction_m;
  const auto& segs = r.segments();
  while (segment_ + 1 < segs.size() && r.segment_start(segment_ + 1) <= rs.progress_m) ++segment_;
  const map::RouteProjection proj =
      r.project(pose.position.x, pose.position.y, std::max(0.0, rs.progress_m - 5.0),
                std::min(r.length(), rs.progress_m + 5.0));
  m.route_lateral_m = proj.lateral;

  m.light = LightState::kNone;
  m.light_index = -1;
  m.light_distance_m = -1;
  for (std::size_t j = segment_; j + 1 < segs.size(); ++j) {
    const double line = r.segment_start(j) + (segs[j].end - segs[j].begin);
    const double d = line - rs.progress_m;
    if (d > kLightHorizonM) break;
    const int light = lights_->light_of_lane(segs[j].lane);
    if (light < 0 || d < 0 || network().lane(segs[j + 1].lane).junction < 0) continue;
    m.light = lights_->state(light);
    m.light_index = light;
    m.light_distance_m = d;
    break;
  }
}

void World::step(const VehicleControl& control) {
  if (!ready()) fail(ErrorCode::kBadState, "world.step: call reset() first");
  if (done()) {
    fail(ErrorCode::kBadState, std::string("world.step: the episode is over (") +
                                   episode_status_name(status_) + "); call reset()");
  }
  const VehicleControl applied = sanitize_control(control);
  ego_->set_control(applied);
  const double dt = config_.control_dt;
  const double sub = dt / config_.physics_substeps;
  lights_->advance(dt);
  traffic_->step(dt, *lights_, presence());
  const Pose before = ego_->pose();
  prev_x_ = before.position.x;
  prev_y_ = before.position.y;
  contacts_.clear();
  for (int k = 0; k < config_.physics_substeps; ++k) {
    bodies_->move(traffic_->vehicles(), static_cast<double>(k + 1) / config_.physics_substeps);
    ego_->apply(sub);
    physics_->step(sub);
    physics_->ego_contacts(ego_->body(), substep_contacts_);
    for (const EgoContact& c : substep_contacts_) {
      auto it = std::find_if(contacts_.begin(), contacts_.end(), [&](const EgoContact& o) {
        return o.kind == c.kind && o.index == c.index;
      });
      if (it == contacts_.end()) {
        contacts_.push_back(c);
      } else if (c.impulse > it->impulse) {
        *it = c;
      }
    }
  }
  time_ += dt;
  ++step_;
  update_measurements();
  const std::size_t before_events = monitor_->events().size();
  monitor_->update(sample(), contacts_, *traffic_, *lights_, route_state());
  update_status(before_events);
}

void World::update_status(std::size_t events_before) {
  const map::RouteState& rs = route_state();
  if (rs.completed) {
    status_ = EpisodeStatus::kCompleted;
  } else if (rs.off_route) {
    status_ = EpisodeStatus::kOffRoute;
  } else if (monitor_->stuck()) {
    status_ = EpisodeStatus::kStuck;
  } else if (time_ >= time_limit_s_ - 1e-9) {
    status_ = EpisodeStatus::kTimeLimit;
  }
  if (config_.end_on_collision && status_ == EpisodeStatus::kRunning) {
    const auto& ev = monitor_->events();
    for (std::size_t i = events_before; i < ev.size(); ++i) {
      if (ev[i].kind == InfractionKind::kVehicleCollision ||
          ev[i].kind == InfractionKind::kStaticCollision) {
        status_ = EpisodeStatus::kCollision;
      }
    }
  }
}

double World::route_score() const {
  const double completion = route_state().completed ? 1.0 : route_state().progress;
  return world::route_score(completion, counters());
}

void World::snapshot(WorldSnapshot& out) const {
  out.time_s = time_;
  out.step = step_;
  out.vehicles.clear();
  VehicleSnapshot ego;
  ego_->fill_snapshot(ego);
  ego.color = {20, 90, 200};
  out.vehicles.push_back(ego);
  traffic_->fill_snapshot(out.vehicles);
  out.lights.assign(lights_->states().begin(), lights_->states().end());
}

std::uint64_t World::state_hash() const {
  Fnv h;
  const Pose p = ego_->pose();
  h.add(time_);
  h.add(p.position.x);
  h.add(p.position.y);
  h.add(p.position.z);
  for (double q : p.rotation) h.add(q);
  h.add(ego_->speed_mps());
  h.add(ego_->yaw_rate());
  h.add(ego_->front_wheel_angle());
  for (const TrafficVehicle& v : traffic_->vehicles()) {
    h.add(v.x);
    h.add(v.y);
    h.add(v.yaw);
    h.add(v.speed);
  }
  for (LightState s : lights_->states()) h.add(&s, sizeof s);
  return h.value();
}

}  // namespace e2e::world
