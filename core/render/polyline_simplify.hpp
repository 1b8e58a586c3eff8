#pragma once
// Fewer vertices for long straight-ish geometry: the map samples lanes every 0.5 m, which would
// cost the software rasteriser's vertex stage more than every pixel of a straight road. A sample
// is dropped when every dropped point stays within `tolerance` of the chord that replaces it, so
// the drawn edges stay where the physics' edges are.
#include <cstddef>
#include <vector>

#include "core/map/road_network.hpp"

namespace e2e::render {

// Indices of the lane samples to keep (first and last always), judged on both borders, with kept
// samples at most `max_gap` metres apart along the centre.
std::vector<std::size_t> simplify_lane(const std::vector<map::LanePoint>& samples, double tolerance,
                                       double max_gap);

// The same for a single polyline.
std::vector<std::size_t> simplify_polyline(const std::vector<map::Point2>& points, double tolerance,
                                           double max_gap);

}  // namespace e2e::render
