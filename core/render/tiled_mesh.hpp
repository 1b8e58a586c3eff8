#pragma once
// Static geometry split into square ground tiles so that each camera draws only the tiles its
// frustum meets. Every triangle goes to the tile of its centroid; a tile's bounding box covers its
// triangles. In the merged buffers each tile's indices are contiguous: shadow casters first
// (those seen from afar, then the thin ones), so the town's shadow map draws just that prefix, then
// the details, then the flat layers from the top down (sidewalks, paint, roads, the ground), so
// that early depth testing rejects what lies beneath instead of shading it twice. Sidewalks come
// apart from the rest because they have a program of their own. What is under a pixel wide from
// afar (thin casters, details, paint) sits at the edges of its part's range, so that a distant
// tile draws one contiguous range without it.
#include <array>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "core/render/mesh_data.hpp"

namespace e2e::render {

struct Aabb {
  std::array<float, 3> min{1e30f, 1e30f, 1e30f}, max{-1e30f, -1e30f, -1e30f};
  void grow(const std::array<float, 3>& p);
  bool empty() const { return min[0] > max[0]; }
};

// Where a piece goes within its tile's range; lower layers draw first.
enum class Layer : std::uint8_t {
  kCaster = 0,  // solids that cast sun shadows (buildings, tree crowns, housings)
  kThinCaster,  // casters under a pixel wide from afar (posts, poles, arms, trunks, curbs)
  kDetail,      // small flat things on solids (lamps)
  kSidewalk,
  kPaint,  // lane marks, stop lines (thin from afar too)
  kRoad,
  kGround,
  kCount
};

struct TileRange {
  Aabb bounds;
  std::uint32_t first = 0;      // index of its first index in the merged index buffer
  std::uint32_t coarse = 0;     // index count of the casters seen from afar, which come first
  std::uint32_t casters = 0;    // index count of all its shadow casters (coarse, then thin)
  std::uint32_t solids = 0;     // index count of casters and details (the structures)
  std::uint32_t sidewalks = 0;  // index count of the sidewalks, after the structures
  std::uint32_t paint = 0;      // index count of the paint, first of the flat layers after them
  std::uint32_t total = 0;      // index count of the whole tile
};

struct MergedMesh {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;
  std::vector<TileRange> tiles;
};

class TiledMeshBuilder {
 public:
  explicit TiledMeshBuilder(float tile_size_m) : tile_size_(tile_size_m) {}

  // Distributes a piece's triangles over the tiles.
  void add(const MeshData& piece, Layer layer);
  MergedMesh merge() const;

 private:
  struct Tile {
    std::array<MeshData, static_cast<std::size_t>(Layer::kCount)> layers;
  };
  float tile_size_;
  std::map<std::pair<int, int>, Tile> tiles_;  // ordered, so the merged layout is deterministic
};

}  // namespace e2e::render
