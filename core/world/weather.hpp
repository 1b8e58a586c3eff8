#pragma once
// The weather presets an episode can ask for, named and numbered as CARLA 0.8's (the paper's
// data used ClearNoon, CloudyNoon, ClearSunset and CloudySunset). The world only carries the
// choice; the renderer decides how each looks. This list is the one place that defines them.
#include <array>
#include <string_view>

namespace e2e::world {

struct WeatherPreset {
  int id;                 // CARLA 0.8's weather id
  std::string_view name;  // CARLA's name
};

inline constexpr std::array<WeatherPreset, 14> kWeatherPresets{{
    {1, "ClearNoon"},
    {2, "CloudyNoon"},
    {3, "WetNoon"},
    {4, "WetCloudyNoon"},
    {5, "MidRainyNoon"},
    {6, "HardRainNoon"},
    {7, "SoftRainNoon"},
    {8, "ClearSunset"},
    {9, "CloudySunset"},
    {10, "WetSunset"},
    {11, "WetCloudySunset"},
    {12, "MidRainSunset"},
    {13, "HardRainSunset"},
    {14, "SoftRainSunset"},
}};

inline constexpr std::string_view kDefaultWeather = "ClearNoon";

// The preset of a name (exact, case-sensitive). Error(kInvalidArg) naming the valid ones otherwise.
const WeatherPreset& weather_by_name(std::string_view name);
// The preset of a CARLA id; Error(kInvalidArg) for an unknown id.
const WeatherPreset& weather_by_id(int id);

}  // namespace e2e::world
