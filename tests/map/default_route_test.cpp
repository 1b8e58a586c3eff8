// Default evaluation routes and seeded random routes.
#include <gtest/gtest.h>

#include "core/base/error.hpp"
#include "core/map/default_route.hpp"
#include "core/map/random_route.hpp"
#include "tests/map/towns_test_support.hpp"

namespace e2e::map {
namespace {

class DefaultRoute : public ::testing::TestWithParam<std::string> {};

TEST_P(DefaultRoute, IsALoopOfAKilometreWithEveryKindOfManoeuvre) {
  E2E_REQUIRE_ANY_TOWN(GetParam());
  const RoadNetwork& net = test::network_of(GetParam());
  const Route route = default_route(net);
  EXPECT_TRUE(route.is_loop());
  EXPECT_GE(route.length(), kDefaultRouteMinLengthM);
  EXPECT_GE(route.maneuvers().size(), static_cast<std::size_t>(kDefaultRouteMinManeuvers));
  int count[4] = {0, 0, 0, 0};
  for (const Maneuver& m : route.maneuvers()) ++count[static_cast<int>(m.command)];
  EXPECT_GE(count[static_cast<int>(Hlc::kLeft)], 1);
  EXPECT_GE(count[static_cast<int>(Hlc::kRight)], 1);
  EXPECT_GE(count[static_cast<int>(Hlc::kStraight)], 1);
  EXPECT_EQ(count[static_cast<int>(Hlc::kFollowLane)], 0);
  EXPECT_LT(test::distance(route.start().position, route.point_at(route.length()).position), 1e-6);
}

TEST_P(DefaultRoute, IsTheSameEveryTime) {
  E2E_REQUIRE_ANY_TOWN(GetParam());
  const RoadNetwork& net = test::network_of(GetParam());
  const Route a = default_route(net), b = default_route(net);
  ASSERT_EQ(a.segments().size(), b.segments().size());
  for (std::size_t i = 0; i < a.segments().size(); ++i) {
    EXPECT_EQ(a.segments()[i].lane, b.segments()[i].lane);
    EXPECT_EQ(a.segments()[i].begin, b.segments()[i].begin);
  }
}

INSTANTIATE_TEST_SUITE_P(Towns, DefaultRoute,
                         ::testing::Values("town1", "town2", "Town01", "Town02", "gen:3"));

TEST(RandomRoute, SeededLongEnoughAndVaried) {
  const RoadNetwork& net = test::network_of("town1");
  const Route a = random_route(net, 5, 600), again = random_route(net, 5, 600);
  EXPECT_GE(a.length(), 600);
  ASSERT_EQ(a.segments().size(), again.segments().size());
  for (std::size_t i = 0; i < a.segments().size(); ++i) {
    EXPECT_EQ(a.segments()[i].lane, again.segments()[i].lane);
  }
  EXPECT_EQ(a.segments()[0].begin, again.segments()[0].begin);
  int differ = 0;
  for (std::uint64_t seed = 6; seed < 12; ++seed) {
    const Route b = random_route(net, seed, 600);
    EXPECT_GE(b.length(), 600);
    differ += b.segments()[0].lane != a.segments()[0].lane || b.length() != a.length();
    // It ends outside junctions, at the exit of a lane.
    const RouteSegment& last = b.segments().back();
    EXPECT_LT(net.lane(last.lane).junction, 0);
    EXPECT_NEAR(last.end, net.lane(last.lane).length, 1e-9);
  }
  EXPECT_GE(differ, 5);
}

TEST(RandomRoute, CommandsComeOutBalanced) {
  const RoadNetwork& net = test::network_of("town1");
  int count[4] = {0, 0, 0, 0};
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const Route route = random_route(net, seed, 1000);
    for (const Maneuver& m : route.maneuvers()) ++count[static_cast<int>(m.command)];
  }
  const int total = count[1] + count[2] + count[3];
  for (int c = 1; c <= 3; ++c) EXPECT_GT(count[c], total / 6) << hlc_name(static_cast<Hlc>(c));
}

TEST(RandomRoute, NonPositiveLengthIsInvalidArgument) {
  for (double length : {0.0, -5.0}) {
    try {
      random_route(test::network_of("town2"), 1, length);
      FAIL() << "expected an error";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kInvalidArg);
      EXPECT_NE(std::string(e.what()).find("min_length_m"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace e2e::map
