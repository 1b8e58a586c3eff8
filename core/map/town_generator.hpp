#pragma once
// Generated towns: an irregular street grid turned into an OpenDRIVE description with two-way
// streets (one driving lane each way, shoulder, curb, sidewalk), T and four-way junctions with a
// connecting road for every movement, a traffic light per entering lane, controllers, and speed
// zones of 30, 60 and 90 km/h. The same spec and seed always give the same document.
#include <cstdint>

#include "core/map/odr_model.hpp"
#include "core/map/town_spec.hpp"

namespace e2e::map {

// Error(kInvalidArg) if the spec is inconsistent or cannot give a usable street plan.
odr::Document generate_town(const TownSpec& spec, std::uint64_t seed);

}  // namespace e2e::map
