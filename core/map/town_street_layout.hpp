#pragma once
// The abstract street plan of a generated town: grid points joined by straight street pieces,
// before any road geometry exists. A point where three or four pieces meet becomes a junction, a
// point with two perpendicular pieces a curved corner, one with two aligned pieces nothing at all.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "core/base/seeded_random.hpp"
#include "core/map/town_spec.hpp"

namespace e2e::map {

struct StreetLayout {
  std::vector<Eigen::Vector2d> points;
  std::vector<std::array<int, 2>> pieces;  // indices into points

  std::vector<std::vector<int>> neighbours() const;  // per point, the points it is joined to
};

// An irregular grid: the spec's columns and rows with jittered spacing, less up to
// spec.removed_streets pieces, chosen so that the plan stays connected, has no dead end, keeps at
// least spec.min_junctions junctions and leaves room for every junction and corner.
// Error(kInvalidArg) if the spec cannot give such a plan.
StreetLayout make_street_layout(const TownSpec& spec, SeededRandom& random);

// A street: the points from one junction to another (or back to the same), with only corners or
// aligned points in between. Every piece of the layout lies on exactly one street.
std::vector<std::vector<int>> trace_streets(const StreetLayout& layout);

}  // namespace e2e::map
