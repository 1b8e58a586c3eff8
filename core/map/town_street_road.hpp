#pragma once
// The road of one street of a generated town: from the edge of one junction to the edge of the
// next, rounding the corners it passes, with the street cross-section.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/map/odr_model.hpp"
#include "core/map/town_spec.hpp"

namespace e2e::map {

// `points` runs from one junction centre through the street's corners and aligned points to the
// other junction centre; the road starts and ends junction_half_size(spec) from those centres.
odr::Road make_street_road(const std::string& id, const std::vector<Eigen::Vector2d>& points,
                           const std::string& start_junction, const std::string& end_junction,
                           const TownSpec& spec);

}  // namespace e2e::map
