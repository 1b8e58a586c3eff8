#include "core/render/scene_shaders.hpp"

namespace e2e::render {

namespace {

// Shared declarations; the Frame layout matches FrameBlock in frame_uniforms.hpp (std140).
const char* kCommon = R"(#version 330 core
layout(std140) uniform Frame {
  vec4 sun_dir;         // xyz towards the sun, w shadow strength
  vec4 sun_color;       // rgb, w wetness
  vec4 ambient_sky;     // rgb, w fog density
  vec4 ambient_ground;  // rgb, w exposure
  vec4 sky_zenith;      // rgb, w cloudiness
  vec4 sky_horizon;
  vec4 fog_color;
  vec4 misc;            // x head-light level
  mat4 shadow_matrix;   // world -> shadow map [0,1]^3
  uvec4 light_words[256];
};
layout(std140) uniform Camera {
  mat4 view_proj;
  mat4 inv_view_proj;
  vec4 cam_pos;  // w: the far plane distance
};
// Exposure, then a soft shoulder so that sunlit concrete stays grey rather than clipping to white,
// then gamma 2 (sqrt), the cheap inverse of the c * c the vertex colours went in with.
vec3 to_display(vec3 c) {
  c *= ambient_ground.w;
  return sqrt(c * (1.0 + 0.25 * c) / (1.0 + c));
}
// How much of a surface `dist` metres away shows through the haze (1: all), with a fade into the
// haze over the last quarter of the view distance so that nothing pops in.
float visibility(float dist) {
  return exp(-dist * ambient_sky.w) * clamp(4.0 - 4.0 * dist / cam_pos.w, 0.0, 1.0);
}
const int S_MATTE = 0, S_ROAD = 1, S_MARK = 2, S_SIDEWALK = 3, S_BRICK = 4, S_PLASTER = 5,
          S_GLASS_FACADE = 6, S_ROOF = 7, S_LAMP = 8, S_PAINT = 9, S_CAR_GLASS = 10,
          S_CAR_LIGHT = 11;
)";

const char* kVertexInputs = R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_normal;
layout(location = 2) in vec4 a_color;
layout(location = 3) in vec2 a_uv;
#ifdef INSTANCED
layout(location = 4) in vec4 i_position;  // xyz, w braking
layout(location = 5) in vec4 i_rotation;  // quaternion x, y, z, w
layout(location = 6) in vec4 i_scale;
layout(location = 7) in vec4 i_color;
vec3 rotate(vec4 q, vec3 v) { return v + 2.0 * cross(q.xyz, cross(q.xyz, v) + q.w * v); }
#endif
)";

// Lighting is evaluated per vertex (Gouraud): the town is made of flat faces, so only the shadow
// lookup and the surface patterns need to run per pixel, which is what a software rasteriser pays
// for. Emission folds into the ambient term.
const char* kSceneVertex = R"(
out vec3 v_albedo;
out vec3 v_ambient;
out vec3 v_sun;
out vec3 v_shadow;
out vec2 v_uv;
out float v_fog;
flat out int v_surface;
#ifdef GLOSSY
out vec4 v_mirror;  // rgb: what the surface mirrors, a: its Fresnel-weighted share
#endif

void main() {
  int surface = int(a_color.a * 255.0 + 0.5);
  vec3 albedo = a_color.rgb * a_color.rgb;  // sRGB to (about) linear
  vec3 world = a_position;
  vec3 normal = a_normal.xyz;
  float emit = 0.0;
  float gloss = 0.0;
#ifdef INSTANCED
  world = i_position.xyz + rotate(i_rotation, a_position * i_scale.xyz);
  normal = rotate(i_rotation, a_normal.xyz / i_scale.xyz);
  if (surface == S_PAINT) albedo *= i_color.rgb * i_color.rgb;
  if (surface == S_CAR_LIGHT) emit = a_uv.x < 0.5 ? misc.x : (i_position.w > 0.5 ? 1.0 : 0.2);
  gloss = surface == S_PAINT ? 0.12 : (surface == S_CAR_GLASS ? 0.4 : 0.0);
#else
  if (surface == S_LAMP) {
    uint light = uint(a_uv.x + 0.5);
    uint word = light_words[light / 16u][(light / 4u) % 4u];
    uint state = (word >> (8u * (light % 4u))) & 255u;
    // States: 1 green, 2 yellow, 3 red; slots top to bottom: 0 red, 1 yellow, 2 green.
    bool on = state == 3u - uint(a_uv.y + 0.5);
    emit = on ? 1.0 : 0.0;
    if (!on) albedo *= 0.08;
  }
#endif
#ifdef WET
  float wet = sun_color.w * (surface == S_ROAD ? 1.0 : (surface == S_MARK || surface == S_SIDEWALK ? 0.6 : 0.0));
  albedo *= 1.0 - 0.5 * wet;
  gloss = 0.55 * wet;
#endif
#ifdef FACADES
  gloss = 1.0;  // scaled per pixel by the window pattern
#endif
  vec3 n = normalize(normal);
  vec3 to_eye = cam_pos.xyz - world;
  float dist = length(to_eye);
  vec3 v = to_eye / dist;
  v_ambient = mix(mix(ambient_ground.rgb, ambient_sky.rgb, 0.5 + 0.5 * n.z), vec3(2.5), emit);
  v_sun = sun_color.rgb * max(dot(n, sun_dir.xyz), 0.0) * (1.0 - emit);
#ifdef GLOSSY
  vec3 r = reflect(-v, n);
  vec3 mirrored = mix(sky_horizon.rgb, sky_zenith.rgb, clamp(r.z, 0.0, 1.0));
#ifndef FACADES
  // The sun's glint on wet roads and car bodies: (r.sun)^256 by squaring.
  float glint = max(dot(r, sun_dir.xyz), 0.0);
  glint *= glint;
  glint *= glint;
  glint *= glint;
  glint *= glint;
  glint *= glint;
  glint *= glint;
  glint *= glint;
  glint *= glint;
  mirrored += sun_color.rgb * glint;
#endif
  // Schlick's Fresnel: mirrors show most at grazing angles, as wet streets do.
  float facing = 1.0 - max(dot(n, v), 0.0);
  float f2 = facing * facing;
  v_mirror = vec4(mirrored, gloss * (0.04 + 0.96 * f2 * f2 * facing));
#endif
  v_albedo = albedo;
  v_shadow = (shadow_matrix * vec4(world, 1.0)).xyz;  // the matrix holds the depth bias
  v_uv = a_uv;
  v_fog = visibility(dist);
  v_surface = surface;
  gl_Position = view_proj * vec4(world, 1.0);
}
)";

const char* kSceneFragment = R"(
in vec3 v_albedo;
in vec3 v_ambient;
in vec3 v_sun;
in vec3 v_shadow;
in vec2 v_uv;
in float v_fog;
flat in int v_surface;
#ifdef GLOSSY
in vec4 v_mirror;
#endif
uniform sampler2DShadow u_shadow;
#ifdef TEXTURED
uniform sampler2D u_atlas;
#endif
out vec4 frag;

void main() {
  vec3 albedo = v_albedo;
  float gloss = 1.0;
  int s = v_surface;
#ifdef TEXTURED
  vec3 t = texture(u_atlas, v_uv).rgb;
  albedo = t * t;
#endif
#ifdef FACADES
  gloss = 0.0;
  if (s >= S_BRICK && s <= S_GLASS_FACADE) {
    vec2 cell = fract(v_uv);
    vec2 lo = s == S_BRICK ? vec2(0.30, 0.28) : (s == S_PLASTER ? vec2(0.22, 0.30) : vec2(0.05, 0.10));
    vec2 hi = s == S_BRICK ? vec2(0.70, 0.80) : (s == S_PLASTER ? vec2(0.78, 0.76) : vec2(0.95, 0.94));
    if (v_uv.y < 1.0 && s != S_GLASS_FACADE) { lo = vec2(0.10, 0.06); hi = vec2(0.90, 0.72); }
    vec2 inside = step(lo, cell) * step(cell, hi);
    // Windows smaller than about two pixels fade to their average, so far facades do not shimmer.
    vec2 fw = fwidth(v_uv);
    float window = mix(inside.x * inside.y, (hi.x - lo.x) * (hi.y - lo.y),
                       smoothstep(0.25, 0.6, max(fw.x, fw.y)));
    float h = fract(dot(floor(v_uv), vec2(0.3183, 0.6180)) * 7.13);
    albedo = mix(albedo, vec3(0.020, 0.028, 0.040) + vec3(0.03, 0.035, 0.04) * h, window);
    gloss = 0.35 * window;
  }
#endif
#ifdef SLABS
  if (s == S_SIDEWALK) {
    vec2 slab = abs(fract(v_uv * 0.6667) - 0.5);
    vec2 fw = fwidth(v_uv * 0.6667);
    float joint = step(0.47, max(slab.x, slab.y)) * (1.0 - smoothstep(0.05, 0.2, max(fw.x, fw.y)));
    albedo *= 1.0 - 0.25 * joint;
  }
#endif
  float lit = mix(1.0, texture(u_shadow, vec3(v_shadow.xy, min(v_shadow.z, 1.0))), sun_dir.w);
  vec3 color = albedo * (v_ambient + v_sun * lit);
#ifdef GLOSSY
  color = mix(color, v_mirror.rgb, v_mirror.a * gloss);
#endif
  frag = vec4(to_display(mix(fog_color.rgb, color, v_fog)), 1.0);
}
)";

const char* kDepthVertex = R"(
void main() {
  gl_Position = view_proj * vec4(a_position, 1.0);
}
)";

const char* kDepthFragment = R"(#version 330 core
void main() {}
)";

// Vehicles' shadow polygons (vehicle_shadows.hpp), multiplied onto what the pass drew beneath:
// the factor takes a lit grey road to the colour it has in the town's shadows, and is 1 where the
// shadow map already shades the ground, so nothing darkens twice.
const char* kVehicleShadowVertex = R"(
layout(location = 0) in vec3 a_position;
out vec3 v_shadow;
out vec3 v_factor;
void main() {
  vec3 albedo = vec3(0.1);  // about the roads'
  vec3 sun = sun_color.rgb * max(sun_dir.z, 0.0);
  float fog = visibility(length(cam_pos.xyz - a_position));
  // As the ground shader shades that grey, lit and in shadow, haze included.
  vec3 lit = to_display(mix(fog_color.rgb, albedo * (ambient_sky.rgb + sun), fog));
  vec3 shaded = to_display(mix(fog_color.rgb, albedo * (ambient_sky.rgb + sun * (1.0 - sun_dir.w)), fog));
  v_factor = shaded / max(lit, vec3(1e-4));
  v_shadow = (shadow_matrix * vec4(a_position, 1.0)).xyz;
  gl_Position = view_proj * vec4(a_position, 1.0);
}
)";

const char* kVehicleShadowFragment = R"(
in vec3 v_shadow;
in vec3 v_factor;
uniform sampler2DShadow u_shadow;
out vec4 frag;
void main() {
  frag = vec4(mix(vec3(1.0), v_factor, texture(u_shadow, vec3(v_shadow.xy, min(v_shadow.z, 1.0)))), 1.0);
}
)";

const char* kSkyVertex = R"(
// A grid over the viewport on the far plane. The gradient, the sun's glow, the haze and the cloud
// colour change slowly across the sky, so they are evaluated per grid vertex; the pixels only look
// up the clouds and draw the sun's disc.
const int COLS = 16, ROWS = 10;  // kSkyColumns, kSkyRows
out vec3 v_dir;
out vec3 v_clear;   // sky without clouds, hazed
out vec3 v_cloud;   // cloud colour, hazed
out vec3 v_clouds;  // xy: cloud layer coordinates, z: how much cloud shows there
void main() {
  int quad = gl_VertexID / 6, corner = gl_VertexID % 6;
  int cx = (corner == 1 || corner == 2 || corner == 4) ? 1 : 0;
  int cy = (corner == 2 || corner == 4 || corner == 5) ? 1 : 0;
  vec2 p = vec2(float(quad % COLS + cx) / float(COLS), float(quad / COLS + cy) / float(ROWS));
  p = p * 2.0 - 1.0;
  vec4 far = inv_view_proj * vec4(p, 1.0, 1.0);
  vec3 dir = normalize(far.xyz / far.w - cam_pos.xyz);
  float up = dir.z;
  float cloudiness = sky_zenith.w;
  vec3 sky = mix(sky_horizon.rgb, sky_zenith.rgb, sqrt(clamp(up, 0.0, 1.0)));
  float sun = max(dot(dir, sun_dir.xyz), 0.0);
  sky += sun_color.rgb * 0.06 * pow(sun, 6.0) * (1.0 - cloudiness);
  vec3 cloud = mix(vec3(1.0), vec3(0.55), cloudiness) * (ambient_sky.rgb + 0.35 * sun_color.rgb);
  // Pure fog colour at the horizon, where distant streets fade into it.
  float haze = exp(-max(up, 0.0) * 14.0);
  v_dir = dir;
  v_clear = mix(sky, fog_color.rgb, haze);
  v_cloud = mix(cloud, fog_color.rgb, haze);
  v_clouds = vec3(dir.xy / max(up, 0.04) * 0.09,
                  smoothstep(0.0, 0.12, up) * (0.55 + 0.45 * cloudiness));
  gl_Position = vec4(p, 1.0, 1.0);
}
)";

const char* kSkyFragment = R"(
in vec3 v_dir;
in vec3 v_clear;
in vec3 v_cloud;
in vec3 v_clouds;
uniform sampler2D u_noise;
out vec4 frag;
void main() {
  float cloudiness = sky_zenith.w;
  float noise = texture(u_noise, v_clouds.xy).r;
  float cover = smoothstep(0.6 - 0.35 * cloudiness, 0.85 - 0.25 * cloudiness, noise) * v_clouds.z;
  // Thicker cloud is darker underneath.
  vec3 sky = mix(v_clear, v_cloud * (1.25 - 0.5 * noise), cover);
  // The sun's disc, sun^1024 by squaring.
  float disc = max(dot(v_dir, sun_dir.xyz), 0.0);
  disc *= disc;
  disc *= disc;
  disc *= disc;
  disc *= disc;
  disc *= disc;
  disc *= disc;
  disc *= disc;
  disc *= disc;
  disc *= disc;
  disc *= disc;
  sky += sun_color.rgb * 2.0 * disc * (1.0 - cover) * (1.0 - cloudiness);
  frag = vec4(to_display(sky), 1.0);
}
)";

std::string define(bool on, const char* name) {
  return on ? std::string("#define ") + name + "\n" : std::string();
}

}  // namespace

// The variant's switches, shared by its vertex and fragment shader.
std::string defines(SceneProgram p) {
  const bool wet = p == SceneProgram::kWetGround || p == SceneProgram::kWetSidewalks;
  const bool slabs = p == SceneProgram::kSidewalks || p == SceneProgram::kWetSidewalks;
  const bool glossy = p == SceneProgram::kStructures || p == SceneProgram::kVehicles || wet;
  return define(p == SceneProgram::kVehicles, "INSTANCED") +
         define(p == SceneProgram::kStructures, "FACADES") + define(slabs, "SLABS") +
         define(wet, "WET") + define(glossy, "GLOSSY") +
         define(p == SceneProgram::kSigns, "TEXTURED");
}

std::string scene_vertex_source(SceneProgram program) {
  return std::string(kCommon) + defines(program) + kVertexInputs + kSceneVertex;
}

std::string scene_fragment_source(SceneProgram program) {
  return std::string(kCommon) + defines(program) + kSceneFragment;
}

std::string depth_vertex_source() {
  return std::string(kCommon) + kVertexInputs + kDepthVertex;
}

std::string depth_fragment_source() {
  return kDepthFragment;
}

std::string vehicle_shadow_vertex_source() {
  return std::string(kCommon) + kVehicleShadowVertex;
}

std::string vehicle_shadow_fragment_source() {
  return std::string(kCommon) + kVehicleShadowFragment;
}

std::string sky_vertex_source() {
  return std::string(kCommon) + kSkyVertex;
}

std::string sky_fragment_source() {
  return std::string(kCommon) + kSkyFragment;
}

}  // namespace e2e::render
