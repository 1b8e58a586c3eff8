#pragma once
// The camera renderer: the static scene of a town plus each frame's vehicles and traffic lights,
// seen by a rig of cameras on the ego vehicle, into caller-owned RGB images.
//
// Usage (one renderer per world, e.g. per collection worker thread):
//   world::StaticScene scene = world::build_static_scene(network, seed);
//   render::Renderer renderer(network, scene);           // the paper's three cameras
//   renderer.set_weather(world::weather_by_name("ClearNoon"));
//   renderer.begin_frame(snapshot);   // issues the draws (and, on a GPU, the readback)
//   ... step the simulation while the rasteriser works ...
//   renderer.finish_frame(images);    // waits, then copies left/center/right into `images`
// or simply renderer.render(snapshot, images). See frame_ring.hpp for where the readback runs.
//
// Images are height x width x 3 uint8 RGB, row 0 at the top, one per camera in rig order, each
// exactly image_bytes(i) long. All cameras of the rig render into one framebuffer side by side
// and come back in one readback. Up to kMaxFramesInFlight frames may be begun before the oldest
// is finished; frames finish in the order they began.
//
// The ego is the snapshot vehicle marked `ego`; rig cameras ride on it and do not see its body.
// render_view() draws any other camera (e.g. chase_camera()) on a chosen vehicle, body included,
// synchronously; it does not disturb frames in flight. Traffic-light lamps show
// snapshot.lights[i] for RoadNetwork::traffic_lights()[i] (dark where the vector is shorter).
// Drawing is deterministic: the same snapshot and weather give the same bytes, on one machine.
//
// Threads: a renderer owns its EGL context; use it from one thread at a time. Renderers in
// different threads run at once. Errors: Error(kRender) for EGL/OpenGL failures (see
// egl_context.hpp), kInvalidArg for bad cameras, buffers or snapshots, kBadState for frame order.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/map/road_network.hpp"
#include "core/render/camera_rig.hpp"
#include "core/render/egl_context.hpp"
#include "core/render/weather_look.hpp"
#include "core/world/static_scene.hpp"
#include "core/world/weather.hpp"
#include "core/world/world_snapshot.hpp"

namespace e2e::render {

struct RendererOptions {
  std::vector<CameraSpec> cameras = paper_camera_rig();
  // Sun shadows: one map of the whole town (shadow_map.hpp), `shadow_texel_m` metres per texel
  // but at most `shadow_map_size` texels a side; size 0 turns shadows off.
  int shadow_map_size = 4096;
  double shadow_texel_m = 0.15;
  // Static geometry is culled per square tile of this size.
  float tile_size_m = 32.0f;
  // Tiles whose nearest point lies farther than this from a camera draw without what is under a
  // pixel wide there (posts, poles, trunks, lamps, paint: 0.2 m at 60 m is half a pixel of the
  // paper's cameras), which saves the rasteriser's per-triangle work where it shows least.
  double detail_range_m = 60.0;
  EglOptions egl;
};

struct RenderStats {
  std::size_t static_triangles = 0;  // of the whole town
  std::size_t tiles = 0;
  // In the last frame, over all its cameras (the town's shadow map, drawn once per sun direction,
  // is not counted):
  int tiles_drawn = 0;
  std::size_t triangles_drawn = 0;
};

class Renderer {
 public:
  static constexpr int kMaxFramesInFlight = 2;

  // Builds the meshes, creates the context and uploads everything. The network and scene are
  // not referenced afterwards.
  Renderer(const map::RoadNetwork& network, const world::StaticScene& scene,
           RendererOptions options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // ClearNoon until set; applies to frames begun afterwards.
  void set_weather(const world::WeatherPreset& preset);
  const WeatherLook& weather() const;

  const std::vector<CameraSpec>& cameras() const;
  std::size_t image_bytes(std::size_t camera) const;

  void begin_frame(const world::WorldSnapshot& snapshot);
  void finish_frame(std::span<const std::span<std::uint8_t>> images);
  int frames_in_flight() const;
  void render(const world::WorldSnapshot& snapshot,
              std::span<const std::span<std::uint8_t>> images);

  // One camera on the vehicle with `vehicle_id` (-1: the ego), that vehicle's body drawn too.
  // `image` must be camera.height * camera.width * 3 bytes.
  void render_view(const CameraSpec& camera, const world::WorldSnapshot& snapshot,
                   std::span<std::uint8_t> image, int vehicle_id = -1);

  // The EGL device and OpenGL renderer in use.
  const std::string& device() const;
  RenderStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace e2e::render
