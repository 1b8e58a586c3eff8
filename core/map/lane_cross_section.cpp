#include "core/map/lane_cross_section.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/map/odr_lookup.hpp"
#include "core/map/road_profile.hpp"

namespace e2e::map {

double lane_offset(const odr::Road& road, double s, double* slope) {
  if (road.lane_offsets.empty() || s < road.lane_offsets.front().s) {
    if (slope) *slope = 0;
    return 0;
  }
  const odr::LaneOffset& o = road.lane_offsets[record_at(
      road.lane_offsets, s, [](const odr::LaneOffset& r) { return r.s; })];
  if (slope) *slope = o.poly.slope(s - o.s);
  return o.poly.value(s - o.s);
}

double lane_width(const odr::Lane& lane, double ds, double* slope) {
  const odr::LaneWidth& w =
      lane.widths[record_at(lane.widths, ds, [](const odr::LaneWidth& r) { return r.s_offset; })];
  const double local = ds - w.s_offset;
  const double value = w.poly.value(local);
  if (value <= 0) {
    if (slope) *slope = 0;
    return 0;
  }
  if (slope) *slope = w.poly.slope(local);
  return value;
}

LaneBorders lane_borders(const odr::Road& road, std::size_t section, int odr_id, double s) {
  const odr::LaneSection& sec = road.sections[section];
  const double ds = s - sec.s;
  double d_offset = 0;
  const double offset = lane_offset(road, s, &d_offset);
  const std::vector<odr::Lane>& side = odr_id > 0 ? sec.left : sec.right;
  const double sign = odr_id > 0 ? 1.0 : -1.0;
  const std::size_t n = static_cast<std::size_t>(std::abs(odr_id));
  LaneBorders b;
  b.inner = offset;
  b.d_inner = d_offset;
  for (std::size_t i = 0; i < n && i < side.size(); ++i) {
    double dw = 0;
    const double w = lane_width(side[i], ds, &dw);
    if (i + 1 == n) {
      b.outer = b.inner + sign * w;
      b.d_outer = b.d_inner + sign * dw;
    } else {
      b.inner += sign * w;
      b.d_inner += sign * dw;
    }
  }
  return b;
}

LanePoint cross_section(const ReferenceLine& ref, const odr::Road& road, std::size_t section,
                        int odr_id, bool forward, double s) {
  const RefPoint r = ref.at(s);
  const LaneBorders b = lane_borders(road, section, odr_id, s);
  const double tc = (b.inner + b.outer) / 2, dtc = (b.d_inner + b.d_outer) / 2;
  LanePoint p;
  p.s = s;
  p.center = offset_point(r, tc);
  const double hi = std::max(b.inner, b.outer), lo = std::min(b.inner, b.outer);
  p.left = offset_point(r, forward ? hi : lo);
  p.right = offset_point(r, forward ? lo : hi);
  // d(point)/ds = T (1 - k t) + N t' for a point at lateral t.
  p.heading = r.hdg + std::atan2(dtc, 1 - r.curvature * tc) + (forward ? 0 : std::numbers::pi);
  p.heading = std::remainder(p.heading, 2 * std::numbers::pi);
  p.width = hi - lo;
  if (!road.elevation.empty() || !road.superelevation.empty()) {
    double slope = 0;
    const double h = road_height(road, s, &slope);
    const double lean = std::sin(road_roll(road, s));
    p.z = h + tc * lean;
    p.z_left = h + (forward ? hi : lo) * lean;
    p.z_right = h + (forward ? lo : hi) * lean;
    // Along the centre line a metre of s is (1 - k t) metres of lane.
    const double along = std::max(1e-3, 1 - r.curvature * tc);
    p.grade = (forward ? slope : -slope) / along;
  }
  return p;
}

}  // namespace e2e::map
