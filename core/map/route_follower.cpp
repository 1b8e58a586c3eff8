#include "core/map/route_follower.hpp"

#include <algorithm>
#include <cmath>

#include "core/base/error.hpp"

namespace e2e::map {
namespace {

// A vehicle counts as having left a junction along a lane once it is on that lane outside the
// junction and heading roughly along it.
constexpr double kExitHeadingTolerance = 1.0;  // rad
// The exit of a junction is checked until the route has gone this far past it.
constexpr double kExitCheckM = 20.0;

}  // namespace

RouteFollower::RouteFollower(Route route, FollowerParams params)
    : route_(std::move(route)), params_(params) {
  require(params_.command_distance_m > 0 && std::isfinite(params_.command_distance_m),
          "route follower: command_distance_m must be a positive number of metres");
  require(params_.max_deviation_m > 0 && std::isfinite(params_.max_deviation_m),
          "route follower: max_deviation_m must be a positive number of metres");
  set_command();
}

bool RouteFollower::turned_wrong(const Maneuver& m, double x, double y, double yaw,
                                 const double* z) const {
  const RoadNetwork& network = route_.network();
  const Location loc = z ? network.locate_3d(x, y, *z, yaw) : network.locate(x, y, yaw);
  if (loc.lane == kNoLane || !loc.on_lane || loc.in_junction) return false;
  if (std::abs(loc.heading_error) > kExitHeadingTolerance || loc.lane == m.exit_lane) return false;
  const auto& outgoing = network.junctions()[static_cast<std::size_t>(m.junction)].outgoing;
  return std::find(outgoing.begin(), outgoing.end(), loc.lane) != outgoing.end();
}

const RouteState& RouteFollower::update(double x, double y, double yaw) {
  return update(x, y, yaw, nullptr);
}

const RouteState& RouteFollower::update(double x, double y, double yaw, double z) {
  return update(x, y, yaw, &z);
}

const RouteState& RouteFollower::update(double x, double y, double yaw, const double* z) {
  if (state_.off_route || state_.completed) return state_;
  const double length = route_.length();
  const RouteProjection p =
      route_.project(x, y, state_.progress_m - kBackWindowM, state_.progress_m + kAheadWindowM);
  state_.deviation_m = p.gap;
  state_.progress_m = std::max(state_.progress_m, p.distance);
  state_.progress = state_.progress_m / length;
  // The manoeuvre under way or just behind: the last one entered.
  for (const Maneuver& m : route_.maneuvers()) {
    if (m.entry_m > state_.progress_m) break;
    if (state_.progress_m <= m.exit_m + kExitCheckM && m.exit_lane != kNoLane &&
        turned_wrong(m, x, y, yaw, z)) {
      state_.wrong_turn = true;
    }
  }
  state_.off_route = state_.wrong_turn || p.gap > params_.max_deviation_m;
  state_.completed = !state_.off_route && state_.progress_m >= length - kGoalToleranceM;
  set_command();
  return state_;
}

void RouteFollower::set_command() {
  const auto& maneuvers = route_.maneuvers();
  const auto next = std::find_if(maneuvers.begin(), maneuvers.end(),
                                 [&](const Maneuver& m) { return m.exit_m > state_.progress_m; });
  if (next == maneuvers.end()) {
    state_.maneuver = -1;
    state_.distance_to_junction_m = -1;
    state_.command = Hlc::kFollowLane;
    return;
  }
  state_.maneuver = static_cast<int>(next - maneuvers.begin());
  state_.distance_to_junction_m = std::max(0.0, next->entry_m - state_.progress_m);
  state_.command = state_.distance_to_junction_m <= params_.command_distance_m ? next->command
                                                                               : Hlc::kFollowLane;
}

}  // namespace e2e::map
