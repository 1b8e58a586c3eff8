#pragma once
// Every GLSL program of the renderer, compiled once per context.
#include "core/render/gl_program.hpp"

namespace e2e::render {

struct ScenePrograms {
  ScenePrograms();

  GlProgram structures;                // solids of the tiled static mesh
  GlProgram ground, wet_ground;        // its flat layers, dry and wet
  GlProgram sidewalks, wet_sidewalks;  // its sidewalks
  GlProgram vehicles;                  // instanced cars
  GlProgram signs;                     // textured sign faces
  GlProgram depth_statics;             // the town's shadow map
  GlProgram vehicle_shadows;           // vehicles' shadow polygons
  GlProgram sky;
};

}  // namespace e2e::render
