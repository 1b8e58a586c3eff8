#include "core/render/weather_look.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <string_view>

#include "core/base/error.hpp"

namespace e2e::render {

namespace {

struct Modifiers {
  float clouds = 0, wet = 0, rain = 0;
};

Rgbf scale(Rgbf c, float k) {
  return {c[0] * k, c[1] * k, c[2] * k};
}
Rgbf mix(Rgbf a, Rgbf b, float t) {
  return {a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t};
}

std::array<float, 3> direction(double elevation_deg, double azimuth_deg) {
  const double e = elevation_deg * std::numbers::pi / 180, a = azimuth_deg * std::numbers::pi / 180;
  return {static_cast<float>(std::cos(e) * std::cos(a)),
          static_cast<float>(std::cos(e) * std::sin(a)), static_cast<float>(std::sin(e))};
}

Modifiers modifiers_of(std::string_view prefix, std::string_view name) {
  if (prefix == "Clear") return {0.0f, 0.0f, 0.0f};
  if (prefix == "Cloudy") return {0.75f, 0.0f, 0.0f};
  if (prefix == "Wet") return {0.1f, 0.8f, 0.0f};
  if (prefix == "WetCloudy") return {0.75f, 0.8f, 0.0f};
  if (prefix == "SoftRain") return {0.85f, 0.9f, 0.3f};
  if (prefix == "MidRainy" || prefix == "MidRain") return {0.9f, 1.0f, 0.6f};
  if (prefix == "HardRain") return {1.0f, 1.0f, 1.0f};
  fail(ErrorCode::kInvalidArg, "weather '" + std::string(name) + "' has no look");
}

}  // namespace

WeatherLook weather_look(const world::WeatherPreset& preset) {
  const std::string_view name = preset.name;
  WeatherLook w;
  std::string_view prefix;
  if (name.ends_with("Noon")) {
    prefix = name.substr(0, name.size() - 4);
    // From the south (y is north); along a map axis, so that the shadow map's texels line up with
    // the edges of grid-aligned streets and cars and their shadows do not come out stair-stepped.
    w.sun_direction = direction(58, 270);
    w.sun_color = {2.35f, 2.25f, 2.05f};
    w.ambient_sky = {0.40f, 0.48f, 0.62f};
    w.ambient_ground = {0.16f, 0.15f, 0.13f};
    w.sky_zenith = {0.16f, 0.33f, 0.72f};
    w.sky_horizon = {0.62f, 0.74f, 0.90f};
    w.fog_color = {0.62f, 0.72f, 0.86f};
    w.fog_density = 0.0022f;
  } else if (name.ends_with("Sunset")) {
    prefix = name.substr(0, name.size() - 6);
    w.sun_direction = direction(9, 180);  // from the west
    w.sun_color = {2.6f, 1.45f, 0.70f};
    w.ambient_sky = {0.30f, 0.30f, 0.42f};
    w.ambient_ground = {0.16f, 0.11f, 0.08f};
    w.sky_zenith = {0.14f, 0.18f, 0.38f};
    w.sky_horizon = {0.95f, 0.58f, 0.32f};
    w.fog_color = {0.78f, 0.55f, 0.42f};
    w.fog_density = 0.0032f;
  } else {
    fail(ErrorCode::kInvalidArg, "weather '" + std::string(name) + "' has no look");
  }
  const Modifiers m = modifiers_of(prefix, name);

  // Clouds take the direct sun away and spread it into a grey, brighter ambient.
  const float direct = 1.0f - 0.85f * m.clouds - 0.1f * m.rain;
  w.sun_color = scale(w.sun_color, direct);
  const Rgbf overcast = {0.62f, 0.64f, 0.68f};
  w.ambient_sky = mix(w.ambient_sky, scale(overcast, 1.0f - 0.35f * m.rain), 0.8f * m.clouds);
  w.sky_zenith = mix(w.sky_zenith, scale(overcast, 0.85f - 0.3f * m.rain), m.clouds);
  w.sky_horizon = mix(w.sky_horizon, scale(overcast, 1.05f - 0.3f * m.rain), 0.85f * m.clouds);
  w.fog_color = mix(w.fog_color, scale(overcast, 1.0f - 0.3f * m.rain), 0.8f * m.clouds);
  w.shadow_strength = m.clouds >= 0.85f ? 0.0f : 1.0f - 0.75f * m.clouds;
  w.cloudiness = m.clouds;
  w.wetness = m.wet;
  // Rain is haze: the street ahead fades into the fog colour within a hundred metres.
  w.fog_density += 0.016f * m.rain;
  w.exposure = 1.35f * (1.0f + 0.25f * m.clouds);
  return w;
}

}  // namespace e2e::render
