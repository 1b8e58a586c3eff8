#include "core/world/weather.hpp"

#include <string>

#include "core/base/error.hpp"

namespace e2e::world {

namespace {

std::string valid_names() {
  std::string names;
  for (const WeatherPreset& w : kWeatherPresets) {
    if (!names.empty()) names += ", ";
    names += w.name;
  }
  return names;
}

}  // namespace

const WeatherPreset& weather_by_name(std::string_view name) {
  for (const WeatherPreset& w : kWeatherPresets) {
    if (w.name == name) return w;
  }
  fail(ErrorCode::kInvalidArg,
       "weather: unknown name '" + std::string(name) + "' (valid: " + valid_names() + ")");
}

const WeatherPreset& weather_by_id(int id) {
  for (const WeatherPreset& w : kWeatherPresets) {
    if (w.id == id) return w;
  }
  fail(ErrorCode::kInvalidArg,
       "weather: unknown id " + std::to_string(id) + " (valid: 1..14, CARLA 0.8's ids)");
}

}  // namespace e2e::world
