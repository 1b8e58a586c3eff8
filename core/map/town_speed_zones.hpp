#pragma once
// Speed zones of a generated town.
#include <cstddef>

#include "core/base/seeded_random.hpp"
#include "core/map/odr_model.hpp"
#include "core/map/town_build_parts.hpp"
#include "core/map/town_spec.hpp"

namespace e2e::map {

inline constexpr int kSpeedZonesKmh[] = {30, 60, 90};

// Gives each street (the first `street_count` roads of `document`) a zone of 30, 60 or 90 km/h.
// Ranked by their longest straight stretch, the first street is a 90 zone, the second a 60 zone,
// the last a 30 zone, and the others are drawn from the seed (30 most often, 90 only on long
// straights). A street's zone is its road type speed
// and is posted by a speed sign (signal type 274, value in km/h) on the right sidewalk a few
// metres after each junction, for each direction. Junction roads take the zone of the street
// they leave, so the speed a sign posts holds until the next sign.
void assign_speed_zones(odr::Document& document, std::size_t street_count, const TownSpec& spec,
                        SeededRandom& random, IdSource& ids);

}  // namespace e2e::map
