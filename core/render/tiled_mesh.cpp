#include "core/render/tiled_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace e2e::render {

void Aabb::grow(const std::array<float, 3>& p) {
  for (int i = 0; i < 3; ++i) {
    min[i] = std::min(min[i], p[i]);
    max[i] = std::max(max[i], p[i]);
  }
}

void TiledMeshBuilder::add(const MeshData& piece, Layer layer) {
  // Per destination tile, where each piece vertex went.
  std::map<std::pair<int, int>, std::unordered_map<std::uint32_t, std::uint32_t>> remap;
  for (std::size_t t = 0; t + 2 < piece.indices.size(); t += 3) {
    float cx = 0, cy = 0;
    for (int k = 0; k < 3; ++k) {
      const Vertex& v = piece.vertices[piece.indices[t + static_cast<std::size_t>(k)]];
      cx += v.position[0] / 3.0f;
      cy += v.position[1] / 3.0f;
    }
    const std::pair<int, int> key{static_cast<int>(std::floor(cx / tile_size_)),
                                  static_cast<int>(std::floor(cy / tile_size_))};
    Tile& tile = tiles_[key];
    MeshData& dst = tile.layers[static_cast<std::size_t>(layer)];
    auto& map = remap[key];
    std::uint32_t out[3];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t src = piece.indices[t + static_cast<std::size_t>(k)];
      auto it = map.find(src);
      if (it == map.end()) it = map.emplace(src, dst.add(piece.vertices[src])).first;
      out[k] = it->second;
    }
    dst.triangle(out[0], out[1], out[2]);
  }
}

MergedMesh TiledMeshBuilder::merge() const {
  MergedMesh m;
  for (const auto& [key, tile] : tiles_) {
    TileRange range;
    range.first = static_cast<std::uint32_t>(m.indices.size());
    for (const MeshData& part : tile.layers) {
      const auto base = static_cast<std::uint32_t>(m.vertices.size());
      for (const Vertex& v : part.vertices) {
        m.vertices.push_back(v);
        range.bounds.grow(v.position);
      }
      for (std::uint32_t i : part.indices) m.indices.push_back(base + i);
    }
    // Through a parameter, not a capture: clang 14 (Debian's, the fuzz build's) cannot capture a
    // structured binding.
    const auto count = [](const auto& t, Layer l) {
      return static_cast<std::uint32_t>(t.layers[static_cast<std::size_t>(l)].indices.size());
    };
    range.coarse = count(tile, Layer::kCaster);
    range.casters = range.coarse + count(tile, Layer::kThinCaster);
    range.solids = range.casters + count(tile, Layer::kDetail);
    range.sidewalks = count(tile, Layer::kSidewalk);
    range.paint = count(tile, Layer::kPaint);
    range.total = static_cast<std::uint32_t>(m.indices.size()) - range.first;
    if (range.total > 0) m.tiles.push_back(range);
  }
  return m;
}

}  // namespace e2e::render
