#include "core/map/town_spec.hpp"

#include <cmath>

#include "core/base/seeded_random.hpp"

namespace e2e::map {

double junction_half_size(const TownSpec& spec) {
  return spec.lane_width_m + spec.shoulder_width_m + spec.sidewalk_width_m +
         spec.corner_clearance_m;
}

std::optional<BuiltinTown> builtin_town(std::string_view name) {
  if (name == "town1") {
    TownSpec spec;  // the defaults describe town1
    spec.name = "town1";
    return BuiltinTown{spec, 20200729};
  }
  if (name == "town2") {
    TownSpec spec;
    spec.name = "town2";
    spec.columns = 4;
    spec.rows = 4;
    spec.width_m = 200;
    spec.height_m = 200;
    spec.spacing_jitter = 0.2;
    spec.removed_streets = 2;
    spec.min_junctions = 8;
    spec.lane_width_m = 3.5;
    spec.sidewalk_width_m = 2.5;
    spec.corner_radius_m = 18;
    return BuiltinTown{spec, 20171110};
  }
  return std::nullopt;
}

TownSpec generated_town_spec(std::uint64_t seed) {
  // A separate stream from the one that lays out the streets, so that the spec and the layout do
  // not depend on each other's number of draws.
  SeededRandom random(seed ^ 0x5EEDC0DE5EEDC0DEull);
  TownSpec spec;
  spec.name = "gen:" + std::to_string(seed);
  spec.columns = 3 + static_cast<int>(random.index(4));  // 3..6
  spec.rows = 3 + static_cast<int>(random.index(3));     // 3..5
  const double block = random.uniform(70, 100);
  spec.width_m = std::round(block * (spec.columns - 1));
  spec.height_m = std::round(random.uniform(70, 100) * (spec.rows - 1));
  spec.spacing_jitter = random.uniform(0.1, 0.3);
  const int interior_edges = 2 * spec.columns * spec.rows - spec.columns - spec.rows;
  spec.removed_streets =
      static_cast<int>(random.index(static_cast<std::size_t>(interior_edges / 5) + 1));
  spec.min_junctions = 4;
  spec.lane_width_m = 3.5 + 0.05 * static_cast<double>(random.index(11));     // 3.5..4.0
  spec.sidewalk_width_m = 2.0 + 0.25 * static_cast<double>(random.index(5));  // 2..3
  spec.corner_radius_m = random.uniform(15, 25);
  return spec;
}

}  // namespace e2e::map
