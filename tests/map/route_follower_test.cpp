// The route follower: progress, the command in force around junctions, wrong turns and leaving
// the route.
#include <gtest/gtest.h>

#include <cmath>

#include "core/base/error.hpp"
#include "core/map/default_route.hpp"
#include "core/map/route_follower.hpp"
#include "core/map/route_moves.hpp"
#include "tests/map/towns_test_support.hpp"

namespace e2e::map {
namespace {

// A pose on the route, `lateral` metres to its left.
RoutePoint beside(const Route& route, double d, double lateral) {
  RoutePoint p = route.point_at(d);
  p.position.x -= lateral * std::sin(p.heading);
  p.position.y += lateral * std::cos(p.heading);
  return p;
}

TEST(RouteFollower, ProgressAndCommandsAlongTheRoute) {
  for (const std::string& name : test::builtin_names()) {
    const Route route = default_route(test::network_of(name));
    FollowerParams params;
    params.command_distance_m = 25;
    RouteFollower follower(route, params);
    double last = -1;
    int announced = 0;
    for (double d = 0; d <= route.length(); d += 1.0) {
      // Half a metre off the centre line, as a driver would be.
      const RoutePoint p = beside(route, d, 0.5);
      const RouteState& s = follower.update(p.position.x, p.position.y, p.heading);
      ASSERT_FALSE(s.off_route) << name << " at " << d;
      if (s.completed) {
        // Within the goal tolerance of the end; the state no longer changes after that.
        EXPECT_GE(d, route.length() - RouteFollower::kGoalToleranceM - 0.3);
        break;
      }
      EXPECT_GE(s.progress_m, last);
      EXPECT_NEAR(s.progress_m, d, 0.3) << name;
      EXPECT_NEAR(s.progress, s.progress_m / route.length(), 1e-12);
      last = s.progress_m;
      const auto& ms = route.maneuvers();
      const auto next = std::find_if(ms.begin(), ms.end(),
                                     [&](const Maneuver& m) { return m.exit_m > s.progress_m; });
      if (next == ms.end()) {
        EXPECT_EQ(s.command, Hlc::kFollowLane);
        EXPECT_EQ(s.distance_to_junction_m, -1);
        continue;
      }
      const double ahead = next->entry_m - s.progress_m;
      EXPECT_NEAR(s.distance_to_junction_m, std::max(0.0, ahead), 1e-9);
      if (ahead > params.command_distance_m) {
        EXPECT_EQ(s.command, Hlc::kFollowLane) << name << " at " << d;
      } else {
        EXPECT_EQ(s.command, next->command) << name << " at " << d;
        announced += ahead > params.command_distance_m - 1.0;
      }
    }
    const RoutePoint end = route.point_at(route.length());
    EXPECT_TRUE(follower.update(end.position.x, end.position.y, end.heading).completed) << name;
    // Every junction's command came in force about command_distance_m before it.
    EXPECT_EQ(announced, static_cast<int>(route.maneuvers().size())) << name;
  }
}

// Follows the route to its first junction, then leaves the junction another way.
TEST(RouteFollower, AWrongTurnIsAnIgnoredCommand) {
  for (const std::string name : {"town2", "Town01"}) {
    E2E_REQUIRE_ANY_TOWN(name);
    const RoadNetwork& net = test::network_of(name);
    const Route route = default_route(net);
    const Maneuver& m = route.maneuvers().front();
    const LaneId before = route.segments()[m.first_segment - 1].lane;
    RouteMove wrong;
    for (const RouteMove& move : moves_from(net, before)) {
      if (move.exit != m.exit_lane && move.is_maneuver) wrong = move;
    }
    ASSERT_NE(wrong.exit, kNoLane) << name;
    std::vector<RouteSegment> segments(
        route.segments().begin(), route.segments().begin() + static_cast<long>(m.first_segment));
    for (LaneId lane : wrong.through) segments.push_back({lane, 0, net.lane(lane).length});
    segments.push_back({wrong.exit, 0, net.lane(wrong.exit).length});
    const Route driven(net, segments);

    RouteFollower follower(route);
    bool flagged_before_junction = false, flagged_after = false;
    for (double d = 0; d <= driven.length(); d += 0.5) {
      const RoutePoint p = driven.point_at(d);
      const RouteState& s = follower.update(p.position.x, p.position.y, p.heading);
      if (d < m.entry_m) flagged_before_junction |= s.wrong_turn;
      if (s.wrong_turn) {
        EXPECT_TRUE(s.off_route);
        flagged_after = true;
        break;
      }
    }
    EXPECT_FALSE(flagged_before_junction) << name;
    EXPECT_TRUE(flagged_after) << name << ": took " << hlc_name(wrong.command) << " for "
                               << hlc_name(m.command);
  }
}

TEST(RouteFollower, FarFromTheRouteIsOffIt) {
  const Route route = default_route(test::network_of("town1"));
  RouteFollower follower(route);
  for (double d = 0; d < 30; d += 1.0) {
    const RoutePoint p = route.point_at(d);
    EXPECT_FALSE(follower.update(p.position.x, p.position.y, p.heading).off_route);
  }
  const RoutePoint far = beside(route, 30, 31);
  const RouteState& s = follower.update(far.position.x, far.position.y, far.heading);
  EXPECT_TRUE(s.off_route);
  EXPECT_FALSE(s.wrong_turn);
  EXPECT_GT(s.deviation_m, 30);
  // Latched: coming back does not undo it.
  const RoutePoint back = route.point_at(31);
  EXPECT_TRUE(follower.update(back.position.x, back.position.y, back.heading).off_route);
}

TEST(RouteFollower, BadParametersAreInvalidArguments) {
  const Route route = default_route(test::network_of("town2"));
  for (const auto& [command, deviation, field] :
       {std::tuple{0.0, 30.0, "command_distance_m"}, std::tuple{20.0, -1.0, "max_deviation_m"}}) {
    try {
      RouteFollower(route, FollowerParams{command, deviation});
      FAIL() << "expected an error";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kInvalidArg);
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace e2e::map
