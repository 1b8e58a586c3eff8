#include "core/render/scene_meshes.hpp"

#include <algorithm>
#include <cmath>

#include "core/render/mesh_shapes.hpp"
#include "core/render/scene_mesh_parts.hpp"

namespace e2e::render {

namespace {

// The face is a disc just in front of the plate, turned so that a driver facing the sign reads it.
void add_sign_face(const world::SignFace& face, const world::Box& plate, const SignAtlas& atlas,
                   MeshData& m) {
  const auto cell = atlas.cells.find(static_cast<int>(std::lround(face.kmh)));
  if (cell == atlas.cells.end()) return;
  const float c = std::cos(static_cast<float>(face.facing));
  const float s = std::sin(static_cast<float>(face.facing));
  const float out = static_cast<float>(plate.half_x) + 0.004f;
  const Vec3f center{static_cast<float>(plate.center.x) + out * c,
                     static_cast<float>(plate.center.y) + out * s,
                     static_cast<float>(plate.center.z)};
  const float radius = static_cast<float>(std::min(plate.half_y, plate.half_z));
  const auto& [u, v, hu, hv] = cell->second;
  add_disc(m, center, {c, s, 0}, {-s, c, 0}, {0, 0, 1}, radius, 16, {255, 255, 255},
           Surface::kMatte, {u, v}, {hu, hv});
}

}  // namespace

SceneMeshes build_scene_meshes(const map::RoadNetwork& network, const world::StaticScene& scene,
                               float tile_size_m) {
  TiledMeshBuilder builder(tile_size_m);
  add_surfaces(network, scene, builder);
  add_lane_marks(network, builder);
  add_structures(network, scene, builder);
  SceneMeshes out;
  out.tiles = builder.merge();
  std::vector<double> limits;
  for (const world::SignFace& f : scene.sign_faces) limits.push_back(f.kmh);
  out.atlas = build_sign_atlas(limits);
  for (const world::SignFace& f : scene.sign_faces) {
    if (f.plate >= 0 && static_cast<std::size_t>(f.plate) < scene.boxes.size()) {
      add_sign_face(f, scene.boxes[static_cast<std::size_t>(f.plate)], out.atlas, out.sign_faces);
    }
  }
  return out;
}

}  // namespace e2e::render
