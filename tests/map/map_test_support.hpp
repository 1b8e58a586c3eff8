#pragma once
// Shared by the map tests: CARLA's towns (beside the repository, skipped when absent) and the
// hand-made network in tests/data/map.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include "core/base/file_read.hpp"
#include "core/map/opendrive_loader.hpp"
#include "core/map/road_network.hpp"

namespace e2e::map::test {

inline std::string town_path(const std::string& name) {
  return std::string(E2E_SHARED_MAPS_DIR) + "/" + name + ".xodr";
}

inline bool have_town(const std::string& name) {
  return std::filesystem::exists(town_path(name));
}

// Loaded once per test program: several tests read the same town.
inline const RoadNetwork& town(const std::string& name) {
  static std::map<std::string, RoadNetwork> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, RoadNetwork::load(town_path(name))).first;
  return it->second;
}

inline std::string mini_town_xml() {
  return read_file(std::string(E2E_TEST_DATA_DIR) + "/map/mini_town.xodr");
}

inline RoadNetwork mini_town() {
  return RoadNetwork(parse_opendrive(mini_town_xml(), "mini_town.xodr"), "mini_town.xodr");
}

}  // namespace e2e::map::test

#define E2E_REQUIRE_TOWN(name)                                                        \
  do {                                                                                \
    if (!::e2e::map::test::have_town(name))                                           \
      GTEST_SKIP() << "CARLA map " << ::e2e::map::test::town_path(name) << " absent"; \
  } while (0)
