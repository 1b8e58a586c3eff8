#pragma once
// Shared by the tests of the built-in towns, the writer, routes and drawing: every town the
// tests use, built once per test program. CARLA's towns are skipped when absent
// (E2E_REQUIRE_TOWN from map_test_support.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "core/map/road_network.hpp"
#include "core/map/town_catalog.hpp"
#include "tests/map/map_test_support.hpp"

namespace e2e::map::test {

// "town1", "town2", "gen:<seed>" or one of CARLA's "Town01", "Town02".
inline const RoadNetwork& network_of(const std::string& name) {
  static std::map<std::string, RoadNetwork> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    const bool carla = name.rfind("Town", 0) == 0;
    it = cache.emplace(name, carla ? town(name) : open_town(name)).first;
  }
  return it->second;
}

inline const std::vector<std::string>& builtin_names() {
  static const std::vector<std::string> names{"town1", "town2"};
  return names;
}

inline double distance(const Point2& a, const Point2& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

}  // namespace e2e::map::test

// For tests parameterised over towns: skips CARLA's when they are absent.
#define E2E_REQUIRE_ANY_TOWN(name)                 \
  do {                                             \
    if (std::string(name).rfind("Town", 0) == 0) { \
      E2E_REQUIRE_TOWN(name);                      \
    }                                              \
  } while (0)
