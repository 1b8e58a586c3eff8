#pragma once
// A road's height and roll from its <elevationProfile> and <lateralProfile>: the reference line's
// z at s, its slope dz/ds, and the superelevation (roll about the reference line, + falling to
// the right), so that a point at lateral t lies at z(s) + t sin(roll). Roads without records are
// flat at z = 0; before the first record the first one is extended.
#include "core/map/odr_model.hpp"

namespace e2e::map {

double road_height(const odr::Road& road, double s, double* slope = nullptr);
double road_roll(const odr::Road& road, double s);
// True when a record of either profile is not identically zero (CARLA writes zero records on
// flat towns: those towns stay flat and take the planar paths).
bool road_has_relief(const odr::Road& road);

}  // namespace e2e::map
