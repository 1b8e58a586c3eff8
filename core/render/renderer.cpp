#include "core/render/renderer.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <utility>

#include "core/base/error.hpp"
#include "core/render/frame_ring.hpp"
#include "core/render/frame_uniforms.hpp"
#include "core/render/gpu_scene.hpp"
#include "core/render/render_target.hpp"
#include "core/render/scene_meshes.hpp"
#include "core/render/scene_programs.hpp"
#include "core/render/shadow_map.hpp"

namespace e2e::render {

namespace {

struct Viewport {
  int x = 0, width = 0, height = 0;
};

// Depth tested and written, back faces culled: how solids are drawn.
void set_solid_state() {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
}

// The sky's first grid row (kSkyRows: none) with a vertex above the horizon. Below it the sky
// shader gives the haze colour alone (no clouds, no glow there), which the clear colour is, so the
// rows under the horizon, about half of a level camera's grid, are not drawn.
int first_sky_row(const CameraView& view) {
  const Eigen::Matrix4d inverse = view.view_projection().inverse();
  for (int row = 0; row < kSkyRows; ++row) {
    const double y = 2.0 * (row + 1) / kSkyRows - 1.0;  // the row's upper edge
    for (int col = 0; col <= kSkyColumns; ++col) {
      const Eigen::Vector4d far = inverse * Eigen::Vector4d(2.0 * col / kSkyColumns - 1.0, y, 1, 1);
      if (far.z() / far.w() > view.position.z()) return row;
    }
  }
  return kSkyRows;
}

// The sky shader's colour under the horizon: the haze, through to_display of scene_shaders.cpp.
std::array<float, 3> haze_display_colour(const WeatherLook& look) {
  std::array<float, 3> out{};
  for (std::size_t i = 0; i < 3; ++i) {
    const float c = look.fog_color[i] * look.exposure;
    out[i] = std::sqrt(c * (1.0f + 0.25f * c) / (1.0f + c));
  }
  return out;
}

const world::VehicleSnapshot& find_vehicle(const world::WorldSnapshot& s, int id) {
  for (const world::VehicleSnapshot& v : s.vehicles) {
    if (id < 0 ? v.ego : v.id == id) return v;
  }
  fail(ErrorCode::kInvalidArg,
       id < 0 ? std::string("renderer: the snapshot has no vehicle marked ego")
              : "renderer: the snapshot has no vehicle with id " + std::to_string(id));
}

void copy_rgba_to_rgb(const std::uint8_t* rgba, std::size_t row_bytes, const Viewport& vp,
                      std::uint8_t* rgb) {
  // OpenGL rows run bottom up; images top down.
  for (int r = 0; r < vp.height; ++r) {
    const std::uint8_t* src = rgba + static_cast<std::size_t>(vp.height - 1 - r) * row_bytes +
                              static_cast<std::size_t>(vp.x) * 4;
    std::uint8_t* dst = rgb + static_cast<std::size_t>(r) * static_cast<std::size_t>(vp.width) * 3;
    for (int c = 0; c < vp.width; ++c) {
      dst[0] = src[0];
      dst[1] = src[1];
      dst[2] = src[2];
      dst += 3;
      src += 4;
    }
  }
}

// GL state that must be created and destroyed with the context current.
struct GlState {
  GlState(const SceneMeshes& meshes, const RendererOptions& options, int target_width,
          int target_height, bool software)
      : scene(meshes, options.detail_range_m),
        ring(Renderer::kMaxFramesInFlight, target_width, target_height, software),
        shadow(options.shadow_map_size > 0
                   ? shadow_map_size_for(scene.caster_bounds(), options.shadow_texel_m,
                                         options.shadow_map_size)
                   : 1),
        uniforms(make_buffer()),
        empty_vao(make_vertex_array()) {
    GLint align = 256;
    glGetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &align);
    camera_stride = (sizeof(CameraBlock) + static_cast<std::size_t>(align) - 1) /
                    static_cast<std::size_t>(align) * static_cast<std::size_t>(align);
    frame_bytes = (sizeof(FrameBlock) + static_cast<std::size_t>(align) - 1) /
                  static_cast<std::size_t>(align) * static_cast<std::size_t>(align);
  }

  ScenePrograms programs;
  GpuScene scene;
  FrameRing ring;
  ShadowMap shadow;  // of the town's static solids
  // The sun direction `shadow` was drawn for; none yet.
  std::optional<std::array<float, 3>> shadow_sun;
  Eigen::Matrix4d shadow_light = Eigen::Matrix4d::Identity();
  GlBuffer uniforms;
  GlVertexArray empty_vao;  // the sky's grid has no attributes
  std::size_t camera_stride = 0, frame_bytes = 0;
  std::optional<RenderTarget> view_target;  // for render_view, resized on demand
  std::vector<std::uint8_t> staging;        // uniform bytes and render_view pixels
};

}  // namespace

struct Renderer::Impl {
  Impl(const map::RoadNetwork& network, const world::StaticScene& scene, RendererOptions o)
      : options(std::move(o)), context(options.egl) {
    require(!options.cameras.empty(), "renderer: the camera rig is empty");
    require(options.shadow_map_size >= 0 && options.shadow_map_size <= 8192,
            "renderer: shadow_map_size must be in 0..8192");
    require(options.shadow_texel_m > 0, "renderer: shadow_texel_m must be positive");
    require(options.tile_size_m >= 4.0f, "renderer: tile_size_m must be at least 4");
    require(options.detail_range_m >= 0, "renderer: detail_range_m must not be negative");
    require(network.traffic_lights().size() <= static_cast<std::size_t>(kMaxLights),
            "renderer: more than " + std::to_string(kMaxLights) + " traffic lights");
    int width = 0, height = 0;
    for (const CameraSpec& c : options.cameras) {
      check_camera(c);
      viewports.push_back({width, c.width, c.height});
      width += c.width;
      height = std::max(height, c.height);
    }
    require(width <= 16384, "renderer: the rig's cameras are wider than 16384 pixels together");
    look = weather_look(world::weather_by_name(world::kDefaultWeather));
    const SceneMeshes meshes = build_scene_meshes(network, scene, options.tile_size_m);
    EglContext::Current current(context);
    gl.emplace(meshes, options, width, height, context.software());
  }

  ~Impl() {
    EglContext::Current current(context);
    gl.reset();
  }

  // Draws the town's shadow map for the current sun unless it is drawn already: all static
  // casters, once per sun direction (a weather change).
  void ensure_shadow_map() {
    GlState& g = *gl;
    if (g.shadow_sun && *g.shadow_sun == look.sun_direction) return;
    g.shadow_light = ShadowMap::light_view_projection(look.sun_direction, g.scene.caster_bounds());
    const CameraBlock sun = make_camera_block(g.shadow_light, Eigen::Vector3d::Zero(), 1e6);
    glBindBuffer(GL_UNIFORM_BUFFER, g.uniforms.get());
    glBufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(sizeof sun), &sun, GL_STREAM_DRAW);
    glBindBufferRange(GL_UNIFORM_BUFFER, kCameraBlock, g.uniforms.get(), 0,
                      static_cast<GLsizeiptr>(sizeof sun));
    g.shadow.bind_for_writing();
    glViewport(0, 0, g.shadow.size(), g.shadow.size());
    glDisable(GL_SCISSOR_TEST);
    set_solid_state();
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.5f, 2.0f);
    glUseProgram(g.programs.depth_statics.get());
    g.scene.cull_tiles(Frustum(g.shadow_light), Eigen::Vector3d::Zero());
    g.scene.draw_tiles(GpuScene::Part::kCasters);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glUseProgram(0);
    glBindVertexArray(0);
    g.shadow_sun = look.sun_direction;
  }

  // Draws the cameras of `views` into `target` side by side; the vehicle with id `skip_id` (the
  // one the cameras ride on, -1: none) is left out.
  void draw(const std::vector<CameraView>& views, const std::vector<Viewport>& vps,
            const world::WorldSnapshot& snapshot, int skip_id, const RenderTarget& target) {
    GlState& g = *gl;
    const bool shadows = options.shadow_map_size > 0 && look.shadow_strength > 0;
    if (shadows) ensure_shadow_map();
    frustums.clear();
    eyes.clear();
    for (const CameraView& v : views) {
      frustums.emplace_back(v.view_projection());
      eyes.push_back(v.position);
    }
    g.scene.set_vehicles(snapshot.vehicles, skip_id, frustums, eyes);
    if (shadows) {
      g.scene.set_vehicle_shadows(snapshot.vehicles, skip_id, look.sun_direction);
    }

    FrameBlock frame = make_frame_block(look, ShadowMap::texture_matrix(g.shadow_light),
                                        shadows ? look.shadow_strength : 0.0f);
    pack_light_states(snapshot.lights, frame);
    g.staging.assign(g.frame_bytes + views.size() * g.camera_stride, 0);
    std::memcpy(g.staging.data(), &frame, sizeof frame);
    for (std::size_t i = 0; i < views.size(); ++i) {
      const CameraBlock cb =
          make_camera_block(views[i].view_projection(), views[i].position, views[i].far_m);
      std::memcpy(g.staging.data() + g.frame_bytes + i * g.camera_stride, &cb, sizeof cb);
    }
    glBindBuffer(GL_UNIFORM_BUFFER, g.uniforms.get());
    // Orphaned each frame: frames in flight keep reading their own copy.
    glBufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(g.staging.size()), g.staging.data(),
                 GL_STREAM_DRAW);
    glBindBufferRange(GL_UNIFORM_BUFFER, kFrameBlock, g.uniforms.get(), 0,
                      static_cast<GLsizeiptr>(sizeof(FrameBlock)));
    const auto bind_camera = [&](std::size_t slot) {
      glBindBufferRange(GL_UNIFORM_BUFFER, kCameraBlock, g.uniforms.get(),
                        static_cast<GLintptr>(g.frame_bytes + slot * g.camera_stride),
                        static_cast<GLsizeiptr>(sizeof(CameraBlock)));
    };

    set_solid_state();
    stats.tiles_drawn = 0;
    stats.triangles_drawn = 0;

    target.bind();
    glDisable(GL_SCISSOR_TEST);
    glViewport(0, 0, target.width(), target.height());
    const std::array<float, 3> haze = haze_display_colour(look);
    glClearColor(haze[0], haze[1], haze[2], 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glActiveTexture(GL_TEXTURE0 + kShadowUnit);
    glBindTexture(GL_TEXTURE_2D, g.shadow.texture());
    g.scene.bind_textures();
    for (std::size_t i = 0; i < views.size(); ++i) {
      const Viewport& vp = vps[i];
      glViewport(vp.x, 0, vp.width, vp.height);
      glScissor(vp.x, 0, vp.width, vp.height);
      bind_camera(i);
      stats.tiles_drawn += g.scene.cull_tiles(frustums[i], views[i].position);
      // Solids before the flat layers: they hide much of the street behind them.
      glUseProgram(g.programs.structures.get());
      stats.triangles_drawn += g.scene.draw_tiles(GpuScene::Part::kStructures);
      glUseProgram(g.programs.vehicles.get());
      stats.triangles_drawn += g.scene.draw_vehicles(i);
      glUseProgram(g.programs.signs.get());
      g.scene.draw_signs();
      const bool wet = look.wetness > 0;
      glUseProgram(wet ? g.programs.wet_sidewalks.get() : g.programs.sidewalks.get());
      stats.triangles_drawn += g.scene.draw_tiles(GpuScene::Part::kSidewalks);
      glUseProgram(wet ? g.programs.wet_ground.get() : g.programs.ground.get());
      stats.triangles_drawn += g.scene.draw_tiles(GpuScene::Part::kFlat);
      if (shadows) {
        // Over the ground just drawn, not written to depth; multiplied onto it.
        glDepthFunc(GL_LEQUAL);
        glDepthMask(GL_FALSE);
        glEnable(GL_BLEND);
        glBlendFunc(GL_DST_COLOR, GL_ZERO);
        glUseProgram(g.programs.vehicle_shadows.get());
        stats.triangles_drawn += g.scene.draw_vehicle_shadows();
        glDisable(GL_BLEND);
        glDepthMask(GL_TRUE);
        glDepthFunc(GL_LESS);
      }
      // The sky last, only where nothing was drawn.
      glDepthFunc(GL_LEQUAL);
      glDepthMask(GL_FALSE);
      glUseProgram(g.programs.sky.get());
      glBindVertexArray(g.empty_vao.get());
      const int sky_row = first_sky_row(views[i]);
      if (sky_row < kSkyRows) {
        glDrawArrays(GL_TRIANGLES, sky_row * kSkyRowVertices,
                     kSkyVertices - sky_row * kSkyRowVertices);
      }
      glDepthMask(GL_TRUE);
      glDepthFunc(GL_LESS);
    }
    glDisable(GL_SCISSOR_TEST);
    glBindVertexArray(0);
    glUseProgram(0);
  }

  RendererOptions options;
  EglContext context;
  std::vector<Viewport> viewports;
  // Of the frame being drawn, kept to reuse their storage.
  std::vector<CameraView> rig_views;
  std::vector<Frustum> frustums;
  std::vector<Eigen::Vector3d> eyes;
  WeatherLook look;
  RenderStats stats;
  std::optional<GlState> gl;  // last: destroyed first, with the context current
};

Renderer::Renderer(const map::RoadNetwork& network, const world::StaticScene& scene,
                   RendererOptions options)
    : impl_(std::make_unique<Impl>(network, scene, std::move(options))) {
  impl_->stats.static_triangles = impl_->gl->scene.static_triangles();
  impl_->stats.tiles = impl_->gl->scene.tile_count();
}

Renderer::~Renderer() = default;

void Renderer::set_weather(const world::WeatherPreset& preset) {
  impl_->look = weather_look(preset);
}

const WeatherLook& Renderer::weather() const {
  return impl_->look;
}

const std::vector<CameraSpec>& Renderer::cameras() const {
  return impl_->options.cameras;
}

std::size_t Renderer::image_bytes(std::size_t camera) const {
  require(camera < impl_->options.cameras.size(),
          "renderer: camera " + std::to_string(camera) + " does not exist");
  const CameraSpec& c = impl_->options.cameras[camera];
  return static_cast<std::size_t>(c.width) * static_cast<std::size_t>(c.height) * 3;
}

void Renderer::begin_frame(const world::WorldSnapshot& snapshot) {
  Impl& m = *impl_;
  const world::VehicleSnapshot& ego = find_vehicle(snapshot, -1);
  m.rig_views.clear();
  for (const CameraSpec& c : m.options.cameras) m.rig_views.push_back(place_camera(c, ego.pose));
  EglContext::Current current(m.context);
  const RenderTarget& target = m.gl->ring.next_target();
  m.draw(m.rig_views, m.viewports, snapshot, ego.id, target);
  m.gl->ring.submit();
}

void Renderer::finish_frame(std::span<const std::span<std::uint8_t>> images) {
  Impl& m = *impl_;
  require(images.size() == m.options.cameras.size(),
          "renderer: finish_frame got " + std::to_string(images.size()) + " images for " +
              std::to_string(m.options.cameras.size()) + " cameras");
  for (std::size_t i = 0; i < images.size(); ++i) {
    require(images[i].size() == image_bytes(i),
            "renderer: image " + std::to_string(i) + " ('" + m.options.cameras[i].name + "') has " +
                std::to_string(images[i].size()) + " bytes, needs " +
                std::to_string(image_bytes(i)) + " (height x width x 3)");
  }
  EglContext::Current current(m.context);
  m.gl->ring.map_oldest([&](const std::uint8_t* rgba, std::size_t row_bytes) {
    for (std::size_t i = 0; i < images.size(); ++i) {
      copy_rgba_to_rgb(rgba, row_bytes, m.viewports[i], images[i].data());
    }
  });
}

int Renderer::frames_in_flight() const {
  return impl_->gl->ring.pending();
}

void Renderer::render(const world::WorldSnapshot& snapshot,
                      std::span<const std::span<std::uint8_t>> images) {
  begin_frame(snapshot);
  finish_frame(images);
}

void Renderer::render_view(const CameraSpec& camera, const world::WorldSnapshot& snapshot,
                           std::span<std::uint8_t> image, int vehicle_id) {
  Impl& m = *impl_;
  check_camera(camera);
  const std::size_t bytes =
      static_cast<std::size_t>(camera.width) * static_cast<std::size_t>(camera.height) * 3;
  require(image.size() == bytes, "renderer: render_view image has " + std::to_string(image.size()) +
                                     " bytes, needs " + std::to_string(bytes) +
                                     " (height x width x 3)");
  const world::VehicleSnapshot& carrier = find_vehicle(snapshot, vehicle_id);
  EglContext::Current current(m.context);
  GlState& g = *m.gl;
  if (!g.view_target || g.view_target->width() != camera.width ||
      g.view_target->height() != camera.height) {
    g.view_target.emplace(camera.width, camera.height);
  }
  const Viewport vp{0, camera.width, camera.height};
  m.draw({place_camera(camera, carrier.pose)}, {vp}, snapshot, -1, *g.view_target);
  g.staging.resize(static_cast<std::size_t>(camera.width) * camera.height * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, g.view_target->framebuffer());
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, camera.width, camera.height, GL_RGBA, GL_UNSIGNED_BYTE, g.staging.data());
  copy_rgba_to_rgb(g.staging.data(), static_cast<std::size_t>(camera.width) * 4, vp, image.data());
}

const std::string& Renderer::device() const {
  return impl_->context.description();
}

RenderStats Renderer::stats() const {
  return impl_->stats;
}

}  // namespace e2e::render
