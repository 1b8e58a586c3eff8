// The meshes of a network with height (tests/data/map/bridge.xodr: road "bridge" 6.5 m over road
// "ground" at the origin): both road surfaces and their marks are drawn at their own heights where
// they cross, and the deck's underside lies 0.8 m under the bridge's surface, above the road below.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/map/town_catalog.hpp"
#include "core/render/scene_mesh_parts.hpp"
#include "core/world/static_scene.hpp"

namespace e2e::render {
namespace {

struct Heights {
  bool road_low = false, road_high = false, mark_low = false, mark_high = false, deck = false;
};

// What is drawn within 3 m of the crossing, by surface and height.
Heights near_the_crossing(const map::RoadNetwork& net) {
  const world::StaticScene scene = world::build_static_scene(net, 1);
  TiledMeshBuilder builder(32.0f);
  add_surfaces(net, scene, builder);
  add_lane_marks(net, builder);
  const MergedMesh mesh = builder.merge();
  Heights h;
  for (const Vertex& v : mesh.vertices) {
    const double x = static_cast<double>(v.position[0]), y = static_cast<double>(v.position[1]);
    const double z = static_cast<double>(v.position[2]);
    if (std::hypot(x, y) > 3.0) continue;
    const auto surface = static_cast<Surface>(v.color[3]);
    if (surface == Surface::kRoad) {
      h.road_low = h.road_low || std::abs(z) < 0.01;
      h.road_high = h.road_high || std::abs(z - 6.5) < 0.01;
    } else if (surface == Surface::kMark) {
      h.mark_low = h.mark_low || std::abs(z - static_cast<double>(kPaintZ)) < 0.01;
      h.mark_high = h.mark_high || std::abs(z - 6.5 - static_cast<double>(kPaintZ)) < 0.01;
    } else if (surface == Surface::kMatte) {
      h.deck = h.deck || std::abs(z - (6.5 - world::kDeckThicknessM)) < 0.01;
    }
  }
  return h;
}

TEST(BridgeMeshes, BothLevelsAndTheDeckAreDrawnAtTheirHeights) {
  const Heights h =
      near_the_crossing(map::open_town(std::string(E2E_TEST_DATA_DIR) + "/map/bridge.xodr"));
  EXPECT_TRUE(h.road_low);
  EXPECT_TRUE(h.road_high);
  EXPECT_TRUE(h.mark_low);
  EXPECT_TRUE(h.mark_high);
  EXPECT_TRUE(h.deck);
}

}  // namespace
}  // namespace e2e::render
