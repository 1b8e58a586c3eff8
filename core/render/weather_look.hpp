#pragma once
// How each of the world's weather presets (CARLA 0.8's fourteen) looks: sun, ambient light, sky,
// haze, shadows and wet roads. The look is composed from the preset's name: the time of day
// (Noon, Sunset) sets the sun and sky; the prefix (Clear, Cloudy, Wet, WetCloudy, SoftRain,
// MidRain(y), HardRain) adds cloud cover, wetness and rain haze. So every preset looks different
// and the four training weathers of the paper stay close to CARLA's.
//
// Colours are linear RGB; the shaders convert to sRGB at the end.
#include <array>

#include "core/world/weather.hpp"

namespace e2e::render {

using Rgbf = std::array<float, 3>;

struct WeatherLook {
  std::array<float, 3> sun_direction{0, 0, 1};  // unit, from the ground towards the sun
  Rgbf sun_color{1, 1, 1};
  Rgbf ambient_sky{0.5f, 0.5f, 0.5f};     // light from above
  Rgbf ambient_ground{0.2f, 0.2f, 0.2f};  // bounce light from below
  Rgbf sky_zenith{0.2f, 0.4f, 0.8f};
  Rgbf sky_horizon{0.7f, 0.8f, 0.9f};
  Rgbf fog_color{0.7f, 0.8f, 0.9f};
  float fog_density = 0.002f;    // per metre (exponential haze)
  float shadow_strength = 1.0f;  // 0: no sun shadows (the shadow pass is skipped), 1: full
  float wetness = 0.0f;          // 0 dry .. 1 soaked: darker road, sky reflections
  float cloudiness = 0.0f;       // 0 clear sky .. 1 overcast
  float exposure = 1.35f;        // multiplies the final linear colour before tone mapping
};

WeatherLook weather_look(const world::WeatherPreset& preset);

}  // namespace e2e::render
