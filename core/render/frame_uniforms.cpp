#include "core/render/frame_uniforms.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cstring>
#include <string>

#include "core/base/error.hpp"

namespace e2e::render {

namespace {

void set4(float (&dst)[4], const Rgbf& rgb, float w) {
  dst[0] = rgb[0];
  dst[1] = rgb[1];
  dst[2] = rgb[2];
  dst[3] = w;
}

void set_matrix(float (&dst)[16], const Eigen::Matrix4d& m) {
  // Column-major, as GLSL reads a mat4 from std140.
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) dst[c * 4 + r] = static_cast<float>(m(r, c));
  }
}

}  // namespace

FrameBlock make_frame_block(const WeatherLook& w, const Eigen::Matrix4d& shadow_texture_matrix,
                            float shadow_strength) {
  FrameBlock b;
  std::memset(&b, 0, sizeof b);
  set4(b.sun_dir, w.sun_direction, shadow_strength);
  set4(b.sun_color, w.sun_color, w.wetness);
  set4(b.ambient_sky, w.ambient_sky, w.fog_density);
  set4(b.ambient_ground, w.ambient_ground, w.exposure);
  set4(b.sky_zenith, w.sky_zenith, w.cloudiness);
  set4(b.sky_horizon, w.sky_horizon, 0);
  set4(b.fog_color, w.fog_color, 0);
  // Head lights glow a little by day, more under heavy cloud.
  b.misc[0] = 0.15f + 0.35f * w.cloudiness;
  set_matrix(b.shadow_matrix, shadow_texture_matrix);
  return b;
}

void pack_light_states(const std::vector<world::LightState>& lights, FrameBlock& block) {
  if (lights.size() > static_cast<std::size_t>(kMaxLights)) {
    fail(ErrorCode::kInvalidArg, "renderer: " + std::to_string(lights.size()) +
                                     " traffic lights, at most " + std::to_string(kMaxLights));
  }
  std::fill(std::begin(block.light_words), std::end(block.light_words), 0u);
  for (std::size_t i = 0; i < lights.size(); ++i) {
    block.light_words[i / 4] |= static_cast<std::uint32_t>(lights[i]) << (8 * (i % 4));
  }
}

CameraBlock make_camera_block(const Eigen::Matrix4d& view_projection,
                              const Eigen::Vector3d& position, double far_m) {
  CameraBlock b;
  set_matrix(b.view_proj, view_projection);
  set_matrix(b.inv_view_proj, view_projection.inverse());
  b.cam_pos[0] = static_cast<float>(position.x());
  b.cam_pos[1] = static_cast<float>(position.y());
  b.cam_pos[2] = static_cast<float>(position.z());
  b.cam_pos[3] = static_cast<float>(far_m);
  return b;
}

}  // namespace e2e::render
