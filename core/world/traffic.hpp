#pragma once
// The other vehicles: each drives along the lane graph on its lane's centre line (a perfect
// lane-keeping follower, since traffic is kinematic), picks a random successor at every fork,
// follows the vehicle ahead on its own path with the IDM (through junctions, and the ego counts as
// a leader), stops at the stop line for red and for yellow when it can stop comfortably, slows for
// curves, and yields inside junctions: it only enters a junction when none of the junction lanes it
// will use conflicts with a lane held by another vehicle (one inside the junction or committed to
// enter it) and its exit lane has room for it. Each drives at its lane's limit minus its own random
// margin. A vehicle that has not moved for `respawn_after_s` (other than waiting at a red light)
// is moved to a free spot away from the ego.
//
// The hot loop allocates nothing: per-lane occupancy lists and paths are fixed buffers that keep
// their capacity. Order of updates is by id, so results are deterministic.
#include <array>
#include <cstdint>
#include <vector>

#include "core/base/seeded_random.hpp"
#include "core/map/road_network.hpp"
#include "core/world/idm.hpp"
#include "core/world/junction_conflicts.hpp"
#include "core/world/lane_table.hpp"
#include "core/world/traffic_light_controller.hpp"
#include "core/world/world_snapshot.hpp"

namespace e2e::world {

inline constexpr int kTrafficPathCapacity = 16;

struct TrafficVehicle {
  int id = 0;  // 1..N
  map::LaneId lane = map::kNoLane;
  double dist = 0;  // of the vehicle's centre along its lane
  double speed = 0, accel = 0;
  std::array<map::LaneId, kTrafficPathCapacity> path{};  // path[0] == lane
  int path_len = 0;
  IdmParams idm;
  double margin_kmh = 0;  // below the speed limit
  VehicleDimensions dims;
  Rgb color{};
  double x = 0, y = 0, yaw = 0;                 // centre on the ground, now
  double prev_x = 0, prev_y = 0, prev_yaw = 0;  // one control step ago
  // Height of the ground point and pitch (+ nose up) from the lane: 0 on a flat network.
  double z = 0, pitch = 0, prev_z = 0, prev_pitch = 0;
  double wheel_steer = 0, wheel_spin = 0;  // for drawing
  double stuck_s = 0;
  bool waiting_red = false;  // stopped at a red light, or queued behind one that is
  bool committed = false;    // has claimed the next junction's lanes
  int respawns = 0;
};

// Where the ego is, for traffic to follow it and yield to it.
struct EgoPresence {
  double x = 0, y = 0, yaw = 0, speed = 0, length = 4.6, width = 1.9;
  double z = 0;  // of its ground point: traffic on another level (a bridge) ignores it
  map::LaneId lane = map::kNoLane;  // the lane it is on (kNoLane when off every lane)
  double dist = 0;
  // Junction lanes the ego occupies or is about to enter.
  std::array<map::LaneId, 4> junction_lanes{};
  int junction_lane_count = 0;
};

struct TrafficOptions {
  int vehicles = 20;
  double respawn_after_s = 30.0;
  double spawn_clearance_m = 12.0;       // from any other vehicle
  double respawn_ego_distance_m = 40.0;  // respawns happen out of the ego's way
  double start_ego_distance_m = 15.0;    // initial vehicles keep this far from the ego
};

class Traffic {
 public:
  Traffic(const map::RoadNetwork& network, const JunctionConflicts& conflicts,
          const LaneTable& lanes);

  // Places `options.vehicles` vehicles on free spawn spots (fewer if the town is full).
  void reset(std::uint64_t seed, const TrafficOptions& options, const EgoPresence& ego);
  // One control step of dt seconds.
  void step(double dt, const TrafficLightController& lights, const EgoPresence& ego);

  const std::vector<TrafficVehicle>& vehicles() const { return vehicles_; }
  // How many vehicles hold (occupy or have claimed) a junction lane, the ego included.
  int holders(map::LaneId lane) const { return holders_[lane]; }
  // True when no conflicting junction lane of any in `lanes` is held.
  bool junction_clear(const map::LaneId* lanes, int count) const;
  // Vehicles on a lane (the ego as id 0), sorted by distance along it.
  struct Occupant {
    int id = 0;
    double dist = 0, speed = 0, half_length = 0;
  };
  const std::vector<Occupant>& occupants(map::LaneId lane) const { return occupancy_[lane]; }
  // Pairs of traffic vehicles whose footprints overlap now (a check for tests, O(N^2)).
  int overlapping_pairs() const;
  void fill_snapshot(std::vector<VehicleSnapshot>& out) const;

 private:
  struct Constraint {
    double gap = 1e9, speed = 0;
    bool red = false;  // a red light, or a vehicle queued at one
    int leader = -1;   // vehicle id of the leader (0: the ego), -1 for a stop point
  };
  bool spawn(TrafficVehicle& v, const EgoPresence& ego, double ego_distance);
  void extend_path(TrafficVehicle& v);
  void place(TrafficVehicle& v);
  void rebuild_occupancy(const EgoPresence& ego);
  Constraint leader(const TrafficVehicle& v, const EgoPresence& ego) const;
  Constraint junction_rules(TrafficVehicle& v, const TrafficLightController& lights);
  void hold_path_junction(const TrafficVehicle& v, int delta);
  double desired_speed(const TrafficVehicle& v) const;
  void advance(TrafficVehicle& v, double ds);

  const map::RoadNetwork& network_;
  const JunctionConflicts& conflicts_;
  const LaneTable& lanes_;
  SeededRandom random_{0};
  TrafficOptions options_;
  std::vector<TrafficVehicle> vehicles_;
  std::vector<std::vector<Occupant>> occupancy_;
  std::vector<int> holders_;
};

}  // namespace e2e::world
