#include "core/world/town_assets.hpp"

namespace e2e::world {

TownAssets::TownAssets(map::RoadNetwork network_in, std::string name_in, std::uint64_t seed)
    : name(std::move(name_in)),
      scene_seed(seed),
      network(std::move(network_in)),
      scene(build_static_scene(network, seed)),
      colliders(std::make_shared<StaticColliders>(scene)),
      conflicts(network),
      lanes(network, conflicts),
      lines(network) {}

}  // namespace e2e::world
