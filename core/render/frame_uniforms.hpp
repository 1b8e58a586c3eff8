#pragma once
// The CPU image of the shaders' uniform blocks (std140, see scene_shaders.cpp) and how a frame
// fills them: weather, shadow matrix and traffic-light states in Frame; one Camera block per pass.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/render/scene_shaders.hpp"
#include "core/render/weather_look.hpp"
#include "core/world/light_state.hpp"

namespace e2e::render {

struct FrameBlock {
  float sun_dir[4];
  float sun_color[4];
  float ambient_sky[4];
  float ambient_ground[4];
  float sky_zenith[4];
  float sky_horizon[4];
  float fog_color[4];
  float misc[4];
  float shadow_matrix[16];
  std::uint32_t light_words[kLightWords * 4];
};
static_assert(sizeof(FrameBlock) == 8 * 16 + 64 + kLightWords * 16, "std140 layout of Frame");

struct CameraBlock {
  float view_proj[16];
  float inv_view_proj[16];
  float cam_pos[4];
};
static_assert(sizeof(CameraBlock) == 144, "std140 layout of Camera");

// Weather and shadows; `shadow_strength` 0 when the frame draws no shadow map.
FrameBlock make_frame_block(const WeatherLook& look, const Eigen::Matrix4d& shadow_texture_matrix,
                            float shadow_strength);
// Packs light states, four per uint. Error(kInvalidArg) when there are more than kMaxLights.
void pack_light_states(const std::vector<world::LightState>& lights, FrameBlock& block);

CameraBlock make_camera_block(const Eigen::Matrix4d& view_projection,
                              const Eigen::Vector3d& position, double far_m);

}  // namespace e2e::render
