#pragma once
// Where the world tests find CARLA's maps (never copied into the repository).
#include <filesystem>
#include <string>

namespace e2e::world::testing {

inline std::string carla_map(const char* name) {
  return std::string(E2E_SHARED_MAPS_DIR) + "/" + name + ".xodr";
}
inline bool have_carla_map(const char* name) {
  return std::filesystem::exists(carla_map(name));
}

}  // namespace e2e::world::testing
