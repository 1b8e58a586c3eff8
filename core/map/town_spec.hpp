#pragma once
// What a generated town looks like before the seed picks the details: the size of its street grid,
// how irregular it is, and the cross-section of its roads. The built-in towns are fixed specs with
// fixed seeds; `gen:<seed>` draws a spec from the seed.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace e2e::map {

struct TownSpec {
  std::string name = "town";
  int columns = 5;                       // north-south grid streets
  int rows = 4;                          // east-west grid streets
  double width_m = 400, height_m = 300;  // between the outermost street centre lines
  double spacing_jitter = 0.35;          // each block's side varies by up to this share of the mean
  int removed_streets = 4;  // grid edges removed: T junctions, larger and L-shaped blocks
  int min_junctions = 12;
  double lane_width_m = 3.75;
  double shoulder_width_m = 0.3;  // gutter between the lane's edge line and the curb
  double sidewalk_width_m = 3.0;
  // Inner radius of a junction's sidewalk corner; sets the junction's size and its turn radii.
  double corner_clearance_m = 4.0;
  double corner_radius_m = 22.0;   // centre-line radius where a street bends without a junction
  double approach_marking_m = 15;  // solid centre line this far before a junction
};

// The distance from a junction's centre to where its roads begin.
double junction_half_size(const TownSpec& spec);

struct BuiltinTown {
  TownSpec spec;
  std::uint64_t seed = 0;
};

// "town1" (training, about 400 x 300 m) and "town2" (testing, about 200 x 200 m); nullopt else.
std::optional<BuiltinTown> builtin_town(std::string_view name);
// The spec of `gen:<seed>`: grid size and cross-section drawn from the seed.
TownSpec generated_town_spec(std::uint64_t seed);

}  // namespace e2e::map
