#include "core/render/weather_look.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>

namespace e2e::render {
namespace {

TEST(WeatherLook, EveryPresetHasADistinctLook) {
  std::set<std::tuple<float, float, float, float, float>> seen;
  for (const world::WeatherPreset& p : world::kWeatherPresets) {
    const WeatherLook w = weather_look(p);
    const auto& d = w.sun_direction;
    EXPECT_NEAR(std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), 1.0f, 1e-5f) << p.name;
    EXPECT_GT(d[2], 0.0f) << p.name;
    EXPECT_GT(w.fog_density, 0.0f) << p.name;
    seen.insert({w.sun_color[0], w.cloudiness, w.wetness, w.fog_density, w.sky_horizon[2]});
  }
  EXPECT_EQ(seen.size(), world::kWeatherPresets.size());
}

TEST(WeatherLook, PaperWeathersDifferAsTheirNamesSay) {
  const WeatherLook clear = weather_look(world::weather_by_name("ClearNoon"));
  const WeatherLook cloudy = weather_look(world::weather_by_name("CloudyNoon"));
  const WeatherLook sunset = weather_look(world::weather_by_name("ClearSunset"));
  const WeatherLook wet = weather_look(world::weather_by_name("WetNoon"));
  EXPECT_GT(clear.sun_color[0], 2 * cloudy.sun_color[0]);
  EXPECT_GT(cloudy.cloudiness, clear.cloudiness);
  EXPECT_LT(sunset.sun_direction[2], 0.3f);                    // a low sun
  EXPECT_GT(sunset.sun_color[0], 1.5f * sunset.sun_color[2]);  // and an orange one
  EXPECT_GT(wet.wetness, 0.5f);
  EXPECT_EQ(clear.wetness, 0.0f);
  EXPECT_GT(clear.shadow_strength, 0.9f);
  EXPECT_EQ(weather_look(world::weather_by_name("HardRainNoon")).shadow_strength, 0.0f);
}

}  // namespace
}  // namespace e2e::render
