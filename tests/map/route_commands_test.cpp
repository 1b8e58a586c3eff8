// Route commands against the geometry they describe, on the built-in towns and CARLA's: a left
// command turns left, a right command right, a straight one neither. The check integrates the
// heading along the junction lanes' samples and looks at where the pass ends, independently of
// the classifier (which compares the end headings).
#include <gtest/gtest.h>

#include <cmath>

#include "core/map/default_route.hpp"
#include "core/map/high_level_command.hpp"
#include "core/map/random_route.hpp"
#include "tests/map/towns_test_support.hpp"

namespace e2e::map {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct PassGeometry {
  double turned = 0;  // summed heading change along the samples, + left
  double side = 0;    // where the exit lies relative to the entry heading, + left
};

PassGeometry measure(const Route& route, const Maneuver& m) {
  const RoadNetwork& net = route.network();
  PassGeometry g;
  bool first = true;
  double heading = 0;
  for (std::size_t i = m.first_segment; i <= m.last_segment; ++i) {
    for (const LanePoint& p : net.lane(route.segments()[i].lane).samples) {
      if (!first) g.turned += std::remainder(p.heading - heading, 2 * kPi);
      heading = p.heading;
      first = false;
    }
  }
  const RoutePoint in = route.point_at(m.entry_m), out = route.point_at(m.exit_m);
  const double dx = out.position.x - in.position.x, dy = out.position.y - in.position.y;
  g.side = std::cos(in.heading) * dy - std::sin(in.heading) * dx;
  return g;
}

void expect_commands_match_geometry(const Route& route, const std::string& what) {
  for (std::size_t k = 0; k < route.maneuvers().size(); ++k) {
    const Maneuver& m = route.maneuvers()[k];
    const PassGeometry g = measure(route, m);
    const std::string where = what + " manoeuvre " + std::to_string(k) + " (" +
                              hlc_name(m.command) + ", turned " + std::to_string(g.turned) + ")";
    switch (m.command) {
      case Hlc::kLeft:
        EXPECT_GT(g.turned, kPi / 4) << where;
        EXPECT_GT(g.side, 2.0) << where;
        break;
      case Hlc::kRight:
        EXPECT_LT(g.turned, -kPi / 4) << where;
        EXPECT_LT(g.side, -2.0) << where;
        break;
      case Hlc::kStraight:
        EXPECT_LT(std::abs(g.turned), kPi / 6) << where;
        EXPECT_LT(std::abs(g.side), 3.0) << where;
        break;
      case Hlc::kFollowLane:
        ADD_FAILURE() << where << ": a junction pass without a turn command";
        break;
    }
    EXPECT_NEAR(m.turn_rad, g.turned, 0.05) << where;
  }
}

class RouteCommands : public ::testing::TestWithParam<std::string> {};

TEST_P(RouteCommands, LeftTurnsLeftRightTurnsRightStraightGoesStraight) {
  E2E_REQUIRE_ANY_TOWN(GetParam());
  const RoadNetwork& net = test::network_of(GetParam());
  const Route tour = default_route(net);
  expect_commands_match_geometry(tour, GetParam() + " default route");
  int seen[4] = {0, 0, 0, 0};
  for (std::uint64_t seed = 0; seed < 12; ++seed) {
    const Route route = random_route(net, seed, 800);
    expect_commands_match_geometry(route, GetParam() + " random route " + std::to_string(seed));
    for (const Maneuver& m : route.maneuvers()) ++seen[static_cast<int>(m.command)];
  }
  EXPECT_GT(seen[static_cast<int>(Hlc::kLeft)], 0);
  EXPECT_GT(seen[static_cast<int>(Hlc::kRight)], 0);
  EXPECT_GT(seen[static_cast<int>(Hlc::kStraight)], 0);
}

INSTANTIATE_TEST_SUITE_P(Towns, RouteCommands,
                         ::testing::Values("town1", "town2", "Town01", "Town02"));

TEST(HighLevelCommand, ThresholdsAndNames) {
  EXPECT_EQ(classify_turn(kPi / 2), Hlc::kLeft);
  EXPECT_EQ(classify_turn(-kPi / 2), Hlc::kRight);
  EXPECT_EQ(classify_turn(0.4), Hlc::kStraight);
  EXPECT_EQ(classify_turn(-0.4), Hlc::kStraight);
  EXPECT_EQ(classify_turn(0.6), Hlc::kLeft);
  EXPECT_EQ(static_cast<int>(Hlc::kFollowLane), 0);
  EXPECT_EQ(static_cast<int>(Hlc::kLeft), 1);
  EXPECT_EQ(static_cast<int>(Hlc::kRight), 2);
  EXPECT_EQ(static_cast<int>(Hlc::kStraight), 3);
  EXPECT_STREQ(hlc_name(Hlc::kStraight), "straight");
  EXPECT_NEAR(wrap_angle(3 * kPi / 2), -kPi / 2, 1e-12);
}

}  // namespace
}  // namespace e2e::map
