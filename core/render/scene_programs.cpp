#include "core/render/scene_programs.hpp"

#include "core/render/scene_shaders.hpp"

namespace e2e::render {

namespace {

const std::vector<std::pair<std::string, GLuint>> kBlocks = {{"Frame", kFrameBlock},
                                                             {"Camera", kCameraBlock}};
const std::vector<std::pair<std::string, GLint>> kSamplers = {
    {"u_shadow", kShadowUnit}, {"u_atlas", kAtlasUnit}, {"u_noise", kNoiseUnit}};

GlProgram scene(const char* name, SceneProgram p) {
  return GlProgram(name, scene_vertex_source(p), scene_fragment_source(p), kBlocks, kSamplers);
}

}  // namespace

ScenePrograms::ScenePrograms()
    : structures(scene("structures", SceneProgram::kStructures)),
      ground(scene("ground", SceneProgram::kGround)),
      wet_ground(scene("wet ground", SceneProgram::kWetGround)),
      sidewalks(scene("sidewalks", SceneProgram::kSidewalks)),
      wet_sidewalks(scene("wet sidewalks", SceneProgram::kWetSidewalks)),
      vehicles(scene("vehicles", SceneProgram::kVehicles)),
      signs(scene("signs", SceneProgram::kSigns)),
      depth_statics("shadow (static)", depth_vertex_source(), depth_fragment_source(), kBlocks, {}),
      vehicle_shadows("vehicle shadows", vehicle_shadow_vertex_source(),
                      vehicle_shadow_fragment_source(), kBlocks, kSamplers),
      sky("sky", sky_vertex_source(), sky_fragment_source(), kBlocks, kSamplers) {}

}  // namespace e2e::render
