#pragma once
// The simulation of one episode at a time: the town, the ego on Bullet, the traffic, the lights,
// the route follower, the measurements and the infraction monitor, stepped at a fixed control
// rate with fixed physics substeps. Nothing reads a clock: the same EpisodeConfig and the same
// controls give a bit-identical episode (state_hash() to check), a different seed a different one.
//
//   World world;
//   world.reset(config);                 // town, route, weather, traffic, recovery start, seed
//   while (!world.done()) world.step(control);
//   world.measurements(); world.events(); world.counters(); world.route_score();
//
// The expert autopilot (core/agents) reads this API and produces the control; the world never
// drives itself. A World may be reset any number of times; towns already loaded are kept.
// Distinct Worlds may be used from distinct threads; one World from one thread at a time.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/map/route.hpp"
#include "core/map/route_follower.hpp"
#include "core/world/ego_vehicle.hpp"
#include "core/world/episode_config.hpp"
#include "core/world/infraction_monitor.hpp"
#include "core/world/measurements.hpp"
#include "core/world/physics_world.hpp"
#include "core/world/town_assets.hpp"
#include "core/world/traffic.hpp"
#include "core/world/traffic_bodies.hpp"
#include "core/world/traffic_light_controller.hpp"
#include "core/world/weather.hpp"
#include "core/world/world_snapshot.hpp"

namespace e2e::world {

enum class EpisodeStatus { kRunning, kCompleted, kOffRoute, kStuck, kCollision, kTimeLimit };
const char* episode_status_name(EpisodeStatus status);

class World {
 public:
  World();
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Starts an episode. Errors (kInvalidArg unless said): unknown town (as map::open_town, also
  // kIo / kFormat for files), unknown weather, a bad route (kGiven segments that are no path),
  // vehicles < -1 or > 300, a non-positive or non-finite control_dt, physics substeps longer than
  // 0.01 s, negative time limit, non-positive stuck_after_s, bad light timing.
  void reset(const EpisodeConfig& config);
  // One control step with the driver's command (sanitize_control: NaN is kInvalidArg, out-of-range
  // values are clamped). kBadState before the first reset or once the episode is over.
  void step(const VehicleControl& control);

  bool ready() const { return ego_ != nullptr; }
  bool done() const { return status_ != EpisodeStatus::kRunning; }
  EpisodeStatus status() const { return status_; }
  const EpisodeConfig& config() const { return config_; }
  const WeatherPreset& weather() const { return *weather_; }
  double time_limit_s() const { return time_limit_s_; }

  const map::RoadNetwork& network() const { return assets_->network; }
  const StaticScene& scene() const { return assets_->scene; }
  const LaneTable& lane_table() const { return assets_->lanes; }
  const JunctionConflicts& conflicts() const { return assets_->conflicts; }
  const map::Route& route() const { return follower_->route(); }
  const map::RouteState& route_state() const { return follower_->state(); }
  const Traffic& traffic() const { return *traffic_; }
  const TrafficLightController& lights() const { return *lights_; }
  const EgoVehicle& ego() const { return *ego_; }
  const Measurements& measurements() const { return measurements_; }
  const std::vector<InfractionEvent>& events() const { return monitor_->events(); }
  const InfractionCounters& counters() const { return monitor_->counters(); }
  // Route completion (1 once completed) times the leaderboard penalty.
  double route_score() const;
  // The route segment the ego is on (by route progress).
  std::size_t route_segment() const { return segment_; }

  // Poses, sizes, colours of all vehicles and every light's state; `out` keeps its capacity.
  void snapshot(WorldSnapshot& out) const;
  // A hash of the dynamic state (ego body and wheels, traffic, lights, time).
  std::uint64_t state_hash() const;

 private:
  void validate(const EpisodeConfig& config) const;
  void load_town(const EpisodeConfig& config);
  map::Route make_route(const EpisodeConfig& config) const;
  void place_ego(std::uint64_t seed);
  EgoPresence presence() const;
  EgoSample sample() const;
  void update_measurements();
  void update_status(std::size_t events_before);

  EpisodeConfig config_;
  const WeatherPreset* weather_ = nullptr;
  std::vector<std::unique_ptr<TownAssets>> towns_;
  TownAssets* assets_ = nullptr;
  std::optional<map::RouteFollower> follower_;
  std::unique_ptr<TrafficLightController> lights_;
  std::unique_ptr<Traffic> traffic_;
  std::unique_ptr<InfractionMonitor> monitor_;
  // Destroyed in reverse: bodies, then the ego, then the Bullet world they live in.
  std::unique_ptr<PhysicsWorld> physics_;
  std::unique_ptr<EgoVehicle> ego_;
  std::unique_ptr<TrafficBodies> bodies_;
  std::vector<EgoContact> contacts_, substep_contacts_;
  Measurements measurements_;
  map::Location location_;  // of the ego's centre, from the last update_measurements
  EpisodeStatus status_ = EpisodeStatus::kRunning;
  double time_ = 0, time_limit_s_ = 0;
  std::uint64_t step_ = 0;
  std::size_t segment_ = 0;
  double prev_x_ = 0, prev_y_ = 0;
};

}  // namespace e2e::world
