#pragma once
// Tracks a vehicle along a route step by step: how far it has come, which high-level command is in
// force, how far the next junction is, and whether it has left the route.
#include <cstddef>

#include "core/map/high_level_command.hpp"
#include "core/map/route.hpp"

namespace e2e::map {

struct FollowerParams {
  // A junction's command is in force from this far before the junction's entry until the route
  // leaves the junction; before that the command is follow-lane. 20 m is about 3.5 s at the
  // 20 km/h the expert drives in a 30 zone (the paper's authors gave it a few seconds ahead).
  double command_distance_m = 20.0;
  // Farther than this from the route's centre line is off the route (CARLA's leaderboard: 30 m).
  double max_deviation_m = 30.0;
};

struct RouteState {
  double progress_m = 0;
  double progress = 0;  // progress_m / length, 0..1
  Hlc command = Hlc::kFollowLane;
  double distance_to_junction_m = -1;  // to the next junction entry (0 inside one); -1: none left
  double deviation_m = 0;              // from the route's centre line
  int maneuver = -1;        // index of the manoeuvre ahead or under way, -1 when none is left
  bool wrong_turn = false;  // left a junction along a lane the route does not take
  bool off_route = false;   // a wrong turn, or farther than max_deviation_m from the route
  bool completed = false;   // within kGoalToleranceM of the route's end
};

class RouteFollower {
 public:
  static constexpr double kGoalToleranceM = 2.0;
  // How far the position may move along the route between two updates (behind, ahead).
  static constexpr double kBackWindowM = 10.0, kAheadWindowM = 60.0;

  // Error(kInvalidArg) for a non-positive command distance or deviation limit.
  RouteFollower(Route route, FollowerParams params = {});

  // Feeds the vehicle's pose (yaw in radians). Progress never goes back; wrong_turn, off_route
  // and completed stay set once set, and then the state no longer changes.
  const RouteState& update(double x, double y, double yaw);
  // The same with the height of the vehicle's ground point, so that on a bridge the lanes below
  // do not count as the vehicle's (RoadNetwork::locate_3d).
  const RouteState& update(double x, double y, double yaw, double z);
  const RouteState& state() const { return state_; }
  const Route& route() const { return route_; }
  const FollowerParams& params() const { return params_; }

 private:
  const RouteState& update(double x, double y, double yaw, const double* z);
  bool turned_wrong(const Maneuver& m, double x, double y, double yaw, const double* z) const;
  void set_command();

  Route route_;
  FollowerParams params_;
  RouteState state_;
};

}  // namespace e2e::map
