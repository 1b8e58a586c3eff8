#pragma once
// CPU-side triangle meshes in the one vertex layout every scene program reads, and the surface
// codes that tell the fragment shader how a surface looks.
#include <array>
#include <cstdint>
#include <vector>

namespace e2e::render {

// How a fragment is shaded; stored in the vertex colour's alpha. The values are shared with the
// GLSL in scene_shaders.cpp.
enum class Surface : std::uint8_t {
  kMatte = 0,     // plain diffuse (posts, housings, tyres, ground)
  kRoad = 1,      // asphalt: darker and reflective when wet
  kMark = 2,      // paint on the road
  kSidewalk = 3,  // concrete slabs
  kBrick = 4,     // facades with windows, one pattern per material
  kPlaster = 5,
  kGlassFacade = 6,
  kRoof = 7,
  kLamp = 8,       // a traffic-light lamp: uv = (light index, 0 red / 1 yellow / 2 green)
  kPaint = 9,      // car body: the instance's colour times the vertex colour, glossy
  kCarGlass = 10,  // car windows: dark and reflective
  kCarLight = 11,  // head (uv.x = 0) and brake (uv.x = 1) lights, lit from the instance
};

struct Vertex {
  std::array<float, 3> position{};
  std::array<std::int8_t, 4> normal{};  // xyz as signed normalised bytes
  std::array<std::uint8_t, 4> color{};  // sRGB; alpha holds the Surface
  std::array<float, 2> uv{};            // meaning depends on the Surface
};
static_assert(sizeof(Vertex) == 28, "the GL attribute layout assumes a packed 28-byte vertex");

struct Vec3f {
  float x = 0, y = 0, z = 0;
};

struct MeshData {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;

  // Appends a vertex and returns its index.
  std::uint32_t add(const Vertex& v);
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c);
};

Vertex make_vertex(Vec3f position, Vec3f normal, std::array<std::uint8_t, 3> rgb, Surface surface,
                   std::array<float, 2> uv = {0, 0});

}  // namespace e2e::render
