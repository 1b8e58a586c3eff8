#pragma once
// The scene on the GPU: the tiled static mesh, the sign faces with their atlas, the car model
// with a per-frame instance buffer, and the sky's noise texture. Draw calls assume the caller
// bound the matching program and the frame's uniform blocks.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "core/render/frustum.hpp"
#include "core/render/gl_objects.hpp"
#include "core/render/scene_meshes.hpp"
#include "core/world/world_snapshot.hpp"

namespace e2e::render {

class GpuScene {
 public:
  // Tiles farther than `detail_range_m` from the eye draw without their thin casters, details
  // and paint (see tiled_mesh.hpp).
  GpuScene(const SceneMeshes& meshes, double detail_range_m);

  // Uploads the vehicles each pass of a frame sees: for every frustum (pass), the instances whose
  // bounding sphere it meets, those within the detail range of its eye first, in one buffer
  // (orphaned, so frames still being drawn keep their copy). The vehicle with id `skip_id` is
  // left out (-1: none).
  void set_vehicles(const std::vector<world::VehicleSnapshot>& vehicles, int skip_id,
                    const std::vector<Frustum>& passes, const std::vector<Eigen::Vector3d>& eyes);

  // Which part of each tile a draw takes.
  enum class Part { kCasters, kStructures, kSidewalks, kFlat };
  // Picks the tiles the frustum meets, nearest first (so early depth rejects what lies behind),
  // each with its detail or without (by its distance from `eye`); returns how many.
  int cull_tiles(const Frustum& frustum, const Eigen::Vector3d& eye);
  // One multi-draw of a part of the tiles last culled; returns the triangles drawn.
  std::size_t draw_tiles(Part part);
  void draw_signs() const;
  // The vehicles pass `pass` sees; returns the triangles drawn.
  std::size_t draw_vehicles(std::size_t pass) const;

  // Uploads the vehicles' shadow polygons for a sun towards `sun_direction` (vehicle_shadows.hpp),
  // the vehicle with id `skip_id` left out; drawn by draw_vehicle_shadows, which returns the
  // triangles drawn.
  void set_vehicle_shadows(const std::vector<world::VehicleSnapshot>& vehicles, int skip_id,
                           const std::array<float, 3>& sun_direction);
  std::size_t draw_vehicle_shadows() const;

  void bind_textures() const;  // atlas and noise on their units

  std::size_t static_triangles() const { return static_indices_ / 3; }
  // Of the tiles with shadow casters: what the town's shadow map must cover (the ground around
  // the town has none).
  const Aabb& caster_bounds() const { return caster_bounds_; }
  std::size_t tile_count() const { return tiles_.size(); }

 private:
  std::vector<TileRange> tiles_;
  Aabb caster_bounds_;
  std::size_t static_indices_ = 0;
  GlVertexArray static_vao_, sign_vao_, car_vao_, car_shadow_vao_;
  GlBuffer static_vbo_, static_ibo_, sign_vbo_, sign_ibo_, car_vbo_, car_ibo_, instance_vbo_,
      car_shadow_vbo_;
  GLsizei sign_indices_ = 0, car_indices_ = 0, distant_car_indices_ = 0;
  struct PassInstances {
    std::size_t first = 0;      // instance
    GLsizei near = 0, far = 0;  // counts: within the detail range (whole cars), beyond (no wheels)
  };
  std::vector<PassInstances> pass_instances_;
  GlTexture atlas_, noise_;
  // Reused per draw, so drawing does not allocate.
  struct Culled {
    double distance2;  // of the tile's centre from the eye, squared
    std::size_t tile;
    bool detailed;
    bool operator<(const Culled& o) const {
      return distance2 < o.distance2 || (distance2 == o.distance2 && tile < o.tile);
    }
  };
  double detail_range_m_ = 0;
  std::vector<Culled> order_;  // culled tiles by distance
  std::vector<GLsizei> counts_;
  std::vector<const void*> offsets_;
  std::vector<std::uint8_t> instance_bytes_;
  std::vector<float> shadow_xyz_;  // the vehicles' shadow triangles
  GLsizei shadow_vertices_ = 0;
  std::vector<std::uint8_t> candidates_;        // instances of all vehicles, before culling
  std::vector<std::array<double, 4>> spheres_;  // their bounds: centre, radius
  std::vector<std::size_t> far_;                // of a pass: vehicles beyond the detail range
};

}  // namespace e2e::render
