#include "core/world/episode_config.hpp"

namespace e2e::world {

int default_vehicle_count(const std::string& town) {
  const bool second = town == "town2" || town.find("Town02") != std::string::npos;
  return second ? 15 : 20;
}

}  // namespace e2e::world
