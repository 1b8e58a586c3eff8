#include "core/render/scene_meshes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <set>

#include "core/map/town_catalog.hpp"
#include "core/render/frustum.hpp"
#include "core/render/polyline_simplify.hpp"
#include "core/render/scene_mesh_parts.hpp"
#include "core/render/tree_placement.hpp"

namespace e2e::render {
namespace {

Surface surface_of(const Vertex& v) {
  return static_cast<Surface>(v.color[3]);
}

TEST(PolylineSimplify, StraightLinesKeepTheirEndsAndGapLimit) {
  std::vector<map::Point2> line;
  for (int i = 0; i <= 100; ++i) line.push_back({0.5 * i, 2.0});
  const std::vector<std::size_t> keep = simplify_polyline(line, 0.02, 16.0);
  ASSERT_GE(keep.size(), 2u);
  EXPECT_EQ(keep.front(), 0u);
  EXPECT_EQ(keep.back(), 100u);
  for (std::size_t i = 1; i < keep.size(); ++i) {
    EXPECT_LE(line[keep[i]].x - line[keep[i - 1]].x, 16.0 + 1e-9);
  }
  EXPECT_LE(keep.size(), 5u);  // 50 m in chords of at most 16 m
}

TEST(PolylineSimplify, CurvesStayWithinTolerance) {
  std::vector<map::Point2> arc;
  const double r = 20.0;
  for (int i = 0; i <= 200; ++i) {
    const double a = 0.5 * std::acos(-1.0) * i / 200;
    arc.push_back({r * std::cos(a), r * std::sin(a)});
  }
  const std::vector<std::size_t> keep = simplify_polyline(arc, 0.02, 100.0);
  EXPECT_GT(keep.size(), 10u);
  EXPECT_LT(keep.size(), 60u);
  // The sagitta of each chord stays under the tolerance.
  for (std::size_t i = 1; i < keep.size(); ++i) {
    const double chord =
        std::hypot(arc[keep[i]].x - arc[keep[i - 1]].x, arc[keep[i]].y - arc[keep[i - 1]].y);
    EXPECT_LE(r - std::sqrt(r * r - 0.25 * chord * chord), 0.02 + 1e-9);
  }
}

TEST(TiledMesh, TrianglesGoToTheirCentroidsTileCastersFirst) {
  TiledMeshBuilder builder(10.0f);
  MeshData ground, wall;
  add_quad(ground, {1, 1, 0}, {4, 1, 0}, {4, 4, 0}, {1, 4, 0}, {10, 10, 10}, Surface::kRoad);
  add_quad(ground, {21, 1, 0}, {24, 1, 0}, {24, 4, 0}, {21, 4, 0}, {10, 10, 10}, Surface::kRoad);
  add_box(wall, {3, 3, 5}, 0.0f, {1, 1, 5}, {200, 100, 50}, Surface::kBrick);
  builder.add(ground, Layer::kRoad);
  builder.add(wall, Layer::kCaster);
  const MergedMesh m = builder.merge();
  ASSERT_EQ(m.tiles.size(), 2u);
  const TileRange& first = m.tiles[0];
  EXPECT_EQ(first.casters, 36u);  // a box with a bottom: 12 triangles
  EXPECT_EQ(first.solids, first.casters);
  EXPECT_EQ(first.total, 36u + 6u);
  for (std::uint32_t i = 0; i < first.casters; ++i) {
    EXPECT_EQ(surface_of(m.vertices[m.indices[first.first + i]]), Surface::kBrick);
  }
  EXPECT_FLOAT_EQ(first.bounds.max[2], 10.0f);
  EXPECT_EQ(m.tiles[1].casters, 0u);
  EXPECT_FLOAT_EQ(m.tiles[1].bounds.min[0], 21.0f);
}

TEST(Frustum, CullsBoxesOutsideTheView) {
  // A camera at the origin looking along -z (OpenGL's eye space), 90 degrees, 1 to 100 m.
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = 1;
  p(1, 1) = 1;
  p(2, 2) = -101.0 / 99.0;
  p(2, 3) = -200.0 / 99.0;
  p(3, 2) = -1;
  const Frustum f(p);
  const auto box = [](float x, float y, float z) {
    Aabb b;
    b.grow({x - 1, y - 1, z - 1});
    b.grow({x + 1, y + 1, z + 1});
    return b;
  };
  EXPECT_TRUE(f.intersects(box(0, 0, -10)));
  EXPECT_FALSE(f.intersects(box(0, 0, 10)));      // behind
  EXPECT_FALSE(f.intersects(box(30, 0, -10)));    // right of the view
  EXPECT_FALSE(f.intersects(box(0, 0, -150)));    // beyond the far plane
  EXPECT_TRUE(f.intersects(box(10.5f, 0, -10)));  // straddles the edge
  EXPECT_FALSE(f.intersects(Aabb{}));
}

TEST(SignAtlas, OneLegibleCellPerLimit) {
  const SignAtlas atlas = build_sign_atlas({30, 50, 50.2, 90});
  ASSERT_EQ(atlas.cells.size(), 3u);
  EXPECT_EQ(atlas.width, atlas.height);
  EXPECT_EQ(atlas.rgba.size(), static_cast<std::size_t>(atlas.width * atlas.height * 4));
  for (const auto& [kmh, cell] : atlas.cells) {
    const int cx = static_cast<int>(cell[0] * atlas.width);
    const int cy = static_cast<int>(cell[1] * atlas.height);
    const int half = static_cast<int>(cell[2] * atlas.width);
    const auto at = [&](int x, int y) { return &atlas.rgba[(y * atlas.width + x) * 4]; };
    const std::uint8_t* ring = at(cx, cy - half + 4);
    EXPECT_GT(ring[0], 150) << kmh;  // red ring
    EXPECT_LT(ring[1], 80) << kmh;
    int dark = 0, white = 0;
    for (int y = cy - half / 3; y <= cy + half / 3; ++y) {
      for (int x = cx - half / 2; x <= cx + half / 2; ++x) {
        dark += at(x, y)[0] < 60;
        white += at(x, y)[0] > 200 && at(x, y)[1] > 200;
      }
    }
    EXPECT_GT(dark, 100) << kmh << ": the digits";
    EXPECT_GT(white, 200) << kmh << ": on a white disc";
  }
}

class Town2Meshes : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    network_ = std::make_unique<map::RoadNetwork>(map::open_town("town2"));
    scene_ = std::make_unique<world::StaticScene>(world::build_static_scene(*network_, 3));
  }
  static void TearDownTestSuite() {
    scene_.reset();
    network_.reset();
  }
  static std::unique_ptr<map::RoadNetwork> network_;
  static std::unique_ptr<world::StaticScene> scene_;
};
std::unique_ptr<map::RoadNetwork> Town2Meshes::network_;
std::unique_ptr<world::StaticScene> Town2Meshes::scene_;

TEST_F(Town2Meshes, MarksArePaintedInTheMapsColours) {
  TiledMeshBuilder builder(32.0f);
  add_lane_marks(*network_, builder);
  const MergedMesh m = builder.merge();
  ASSERT_FALSE(m.indices.empty());
  bool yellow_in_map = false;
  for (const map::MarkLine& mark : network_->marks()) {
    yellow_in_map |=
        mark.color == map::odr::MarkColor::kYellow && mark.type != map::odr::MarkType::kNone;
  }
  bool yellow = false, white = false;
  for (const Vertex& v : m.vertices) {
    EXPECT_EQ(surface_of(v), Surface::kMark);
    EXPECT_FLOAT_EQ(v.position[2], kPaintZ);
    yellow |= v.color[0] > 200 && v.color[2] < 80;
    white |= v.color[0] > 200 && v.color[2] > 200;
  }
  EXPECT_EQ(yellow, yellow_in_map);
  EXPECT_TRUE(white);  // the stop lines at least
}

TEST_F(Town2Meshes, SceneMeshesCarryLampsAndSignFaces) {
  const SceneMeshes meshes = build_scene_meshes(*network_, *scene_, 32.0f);
  std::set<std::pair<int, int>> lamps;
  for (const Vertex& v : meshes.tiles.vertices) {
    if (surface_of(v) == Surface::kLamp) {
      lamps.insert({static_cast<int>(v.uv[0]), static_cast<int>(v.uv[1])});
    }
  }
  EXPECT_EQ(lamps.size(), 3 * scene_->light_heads.size());  // red, yellow, green per head
  EXPECT_EQ(meshes.sign_faces.vertices.size(), 17 * scene_->sign_faces.size());
  for (const Vertex& v : meshes.sign_faces.vertices) {
    EXPECT_GE(v.uv[0], 0.0f);
    EXPECT_LE(v.uv[0], 1.0f);
  }
  std::size_t in_tiles = 0, coarse = 0, casters = 0, paint = 0;
  for (const TileRange& t : meshes.tiles.tiles) {
    EXPECT_LE(t.coarse, t.casters);
    EXPECT_LE(t.casters, t.solids);
    EXPECT_LE(t.solids + t.sidewalks + t.paint, t.total);
    in_tiles += t.total;
    coarse += t.coarse;
    casters += t.casters;
    paint += t.paint;
  }
  EXPECT_EQ(in_tiles, meshes.tiles.indices.size());
  // Posts, poles and trunks are thin casters, left out from afar; lane marks are paint.
  EXPECT_LT(coarse, casters);
  EXPECT_GT(paint, 0u);
  // Built twice, the meshes are the same.
  const SceneMeshes again = build_scene_meshes(*network_, *scene_, 32.0f);
  EXPECT_EQ(again.tiles.indices, meshes.tiles.indices);
  ASSERT_EQ(again.tiles.vertices.size(), meshes.tiles.vertices.size());
  EXPECT_EQ(std::memcmp(again.tiles.vertices.data(), meshes.tiles.vertices.data(),
                        meshes.tiles.vertices.size() * sizeof(Vertex)),
            0);
}

TEST_F(Town2Meshes, TreesStandOffEveryLaneAndBuilding) {
  const std::vector<Tree> trees = place_trees(*network_, *scene_);
  EXPECT_GT(trees.size(), 20u);
  for (const Tree& t : trees) {
    const map::Location loc = network_->locate(t.x, t.y, map::LaneSet::kAll);
    EXPECT_FALSE(loc.lane != map::kNoLane && loc.on_lane) << t.x << "," << t.y;
    EXPECT_LT(network_->junction_at(t.x, t.y), 0);
  }
  const std::vector<Tree> again = place_trees(*network_, *scene_);
  ASSERT_EQ(again.size(), trees.size());
  for (std::size_t i = 0; i < trees.size(); ++i) EXPECT_EQ(again[i].x, trees[i].x);
}

}  // namespace
}  // namespace e2e::render
