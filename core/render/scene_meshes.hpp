#pragma once
// The static scene turned into what the GPU draws: one merged, tiled mesh of everything untextured
// and a small mesh of speed-sign faces that samples the sign atlas.
#include "core/map/road_network.hpp"
#include "core/render/mesh_data.hpp"
#include "core/render/sign_atlas.hpp"
#include "core/render/tiled_mesh.hpp"
#include "core/world/static_scene.hpp"

namespace e2e::render {

struct SceneMeshes {
  MergedMesh tiles;
  MeshData sign_faces;  // uv into atlas
  SignAtlas atlas;
};

// Pure CPU work, deterministic for a given network and scene.
SceneMeshes build_scene_meshes(const map::RoadNetwork& network, const world::StaticScene& scene,
                               float tile_size_m);

}  // namespace e2e::render
