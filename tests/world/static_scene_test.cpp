#include <gtest/gtest.h>

#include "core/map/town_catalog.hpp"
#include "core/world/static_scene.hpp"
#include "test_towns.hpp"

namespace e2e::world {
namespace {

void check_scene(const map::RoadNetwork& net) {
  const StaticScene s = build_static_scene(net, 3);
  int buildings = 0, sidewalks = 0;
  for (const Extrusion& e : s.extrusions) {
    ASSERT_GE(e.outline.size(), 3u);
    for (const auto& t : e.triangles) {
      for (auto i : t) ASSERT_LT(i, e.outline.size());
    }
    if (e.kind == SceneKind::kSidewalk) {
      ++sidewalks;
      EXPECT_NEAR(e.height, kSidewalkHeightM, 1e-12);
    }
    if (e.kind != SceneKind::kBuilding) continue;
    ++buildings;
    EXPECT_GT(e.height, 3.0);
    // Never on a lane (of any type) or in a junction: corners and centre.
    double cx = 0, cy = 0;
    for (const auto& p : e.outline) {
      cx += p.x / 4, cy += p.y / 4;
      const map::Location loc = net.locate(p.x, p.y, map::LaneSet::kAll);
      EXPECT_FALSE(loc.lane != map::kNoLane && loc.on_lane) << "building corner on lane";
      EXPECT_LT(net.junction_at(p.x, p.y), 0);
    }
    EXPECT_FALSE(net.locate(cx, cy, map::LaneSet::kAll).on_lane);
  }
  EXPECT_GT(buildings, 50);
  EXPECT_GT(sidewalks, 10);
  EXPECT_EQ(s.light_heads.size(), net.traffic_lights().size());
  EXPECT_EQ(s.sign_faces.size(), net.speed_signs().size());
  for (const LightHead& h : s.light_heads) {
    const Cylinder& post = s.cylinders[static_cast<std::size_t>(h.post)];
    EXPECT_EQ(post.kind, SceneKind::kTrafficLightPost);
    const map::Location loc = net.locate(post.base.x, post.base.y);
    EXPECT_FALSE(loc.lane != map::kNoLane && loc.on_lane) << "light post on a driving lane";
    EXPECT_EQ(s.boxes[static_cast<std::size_t>(h.housing)].kind, SceneKind::kTrafficLightHead);
  }
}

TEST(StaticScene, Town1BuildingsPostsSidewalks) {
  check_scene(map::open_town("town1"));
}

TEST(StaticScene, CarlaTown02BuildingsPostsSidewalks) {
  if (!testing::have_carla_map("Town02")) GTEST_SKIP() << "CARLA maps not present";
  check_scene(map::open_town(testing::carla_map("Town02")));
}

TEST(StaticScene, LayoutFollowsTheSeed) {
  const map::RoadNetwork net = map::open_town("town2");
  const StaticScene a = build_static_scene(net, 7), b = build_static_scene(net, 7);
  const StaticScene c = build_static_scene(net, 8);
  ASSERT_EQ(a.extrusions.size(), b.extrusions.size());
  for (std::size_t i = 0; i < a.extrusions.size(); ++i) {
    EXPECT_EQ(a.extrusions[i].outline.front().x, b.extrusions[i].outline.front().x);
    EXPECT_EQ(a.extrusions[i].height, b.extrusions[i].height);
  }
  bool differs = a.extrusions.size() != c.extrusions.size();
  for (std::size_t i = 0; !differs && i < a.extrusions.size(); ++i) {
    differs = a.extrusions[i].height != c.extrusions[i].height;
  }
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace e2e::world
