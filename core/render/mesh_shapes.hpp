#pragma once
// Solids and flat pieces appended to a MeshData, with outward normals and counter-clockwise
// front faces.
#include <array>
#include <cstdint>

#include "core/render/mesh_data.hpp"

namespace e2e::render {

using Rgb8 = std::array<std::uint8_t, 3>;

// A planar quad a-b-c-d (counter-clockwise seen from the front) with per-corner uvs.
void add_quad(MeshData& mesh, Vec3f a, Vec3f b, Vec3f c, Vec3f d, Rgb8 rgb, Surface surface,
              std::array<std::array<float, 2>, 4> uv = {});

// An oriented box: centre, yaw of its x axis, half extents. The bottom face is left out when
// `bottom` is false (boxes that stand on something).
void add_box(MeshData& mesh, Vec3f center, float yaw, Vec3f half, Rgb8 rgb, Surface surface,
             bool bottom = true);

// The sides of a vertical prism approximating a cylinder. No cap: posts end under housings and
// plates or above the cameras.
void add_prism(MeshData& mesh, float x, float y, float z0, float height, float radius, int sides,
               Rgb8 rgb, Surface surface);

// A flat regular polygon facing `normal`, spanned by unit vectors `right` and `up` in its plane;
// `uv_center` and `uv_radius` map it onto a disc of a texture (v grows downwards, like rows of an
// image), so a viewer in front reads the texture the right way round.
void add_disc(MeshData& mesh, Vec3f center, Vec3f normal, Vec3f right, Vec3f up, float radius,
              int sides, Rgb8 rgb, Surface surface, std::array<float, 2> uv_center = {0, 0},
              std::array<float, 2> uv_radius = {0, 0});

}  // namespace e2e::render
