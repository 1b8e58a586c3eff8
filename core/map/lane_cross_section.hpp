#pragma once
// Where a lane lies across its road at a given s: the lateral positions (t) of its borders from
// the lane offset and the width polynomials of the lanes between it and the centre lane, and the
// resulting cross-section in the world.
#include <cmath>

#include "core/map/odr_model.hpp"
#include "core/map/reference_line.hpp"
#include "core/map/road_network.hpp"

namespace e2e::map {

// t of a lane's borders and their derivatives along s. inner is the border toward the centre
// lane. Negative widths count as zero: such a lane has no area there.
struct LaneBorders {
  double inner = 0, outer = 0, d_inner = 0, d_outer = 0;
};

double lane_offset(const odr::Road& road, double s, double* slope = nullptr);
double lane_width(const odr::Lane& lane, double ds_in_section, double* slope = nullptr);
LaneBorders lane_borders(const odr::Road& road, std::size_t section, int odr_id, double s);

// The lane's cross-section at s, seen in its driving direction (dist left at 0).
LanePoint cross_section(const ReferenceLine& ref, const odr::Road& road, std::size_t section,
                        int odr_id, bool forward, double s);

// A point at lateral position t off the reference line.
inline Point2 offset_point(const RefPoint& r, double t) {
  return {r.x - std::sin(r.hdg) * t, r.y + std::cos(r.hdg) * t};
}

}  // namespace e2e::map
