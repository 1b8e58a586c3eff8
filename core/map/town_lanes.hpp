#pragma once
// Lane sections of generated roads: the street cross-section with its marks, and the narrow
// sections of junction roads (one driving lane, or a corner's shoulder and sidewalk).
#include "core/map/odr_model.hpp"
#include "core/map/town_build_parts.hpp"

namespace e2e::map {

odr::RoadMark road_mark(double s_offset, odr::MarkType type, odr::MarkColor color,
                        double width = 0.15);

// Driving lane (solid white edge line), shoulder (curb on its outer edge) and sidewalk on both
// sides. The centre line is solid yellow for `approach_m` at each end, where a junction is near,
// and broken white between; short roads are solid yellow throughout.
odr::LaneSection street_section(const CrossSection& cross, double road_length, double approach_m);

// One driving lane (-1) without marks, right of a reference line that runs along the street
// centre lines it joins.
odr::LaneSection connecting_section(const CrossSection& cross);

// A junction corner: shoulder (-1, curb on its outer edge) and sidewalk (-2), right of a
// reference line that runs along the driving lanes' outer edge.
odr::LaneSection corner_section(const CrossSection& cross);

}  // namespace e2e::map
