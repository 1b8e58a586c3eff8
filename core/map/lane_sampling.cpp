#include "core/map/lane_sampling.hpp"

#include <algorithm>
#include <cmath>

#include "core/map/lane_cross_section.hpp"
#include "core/map/odr_lookup.hpp"
#include "core/map/road_profile.hpp"

namespace e2e::map {

std::vector<double> sample_stations(const ReferenceLine& ref, const odr::Road& road, double s0,
                                    double s1, double t_max, std::vector<double> breaks) {
  for (double s : ref.record_starts()) breaks.push_back(s);
  for (const odr::LaneOffset& o : road.lane_offsets) breaks.push_back(o.s);
  // Height records break the sampling only where they shape the road (zero records change
  // nothing, and flat towns keep their stations).
  if (road_has_relief(road)) {
    for (const odr::ProfileRecord& r : road.elevation) breaks.push_back(r.s);
    for (const odr::ProfileRecord& r : road.superelevation) breaks.push_back(r.s);
  }
  breaks.push_back(s0);
  breaks.push_back(s1);
  std::erase_if(breaks, [&](double s) { return s < s0 || s > s1; });
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(
      std::unique(breaks.begin(), breaks.end(), [](double a, double b) { return b - a < 1e-9; }),
      breaks.end());
  // Keep both ends, even of a section too short for the tolerance above.
  if (breaks.size() < 2) breaks = {s0, s1};
  breaks.back() = s1;

  std::vector<double> out;
  out.push_back(breaks.front());
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    const double a = breaks[i], b = breaks[i + 1];
    double k = 0;
    for (double s : {a, (a + b) / 2, b}) k = std::max(k, std::abs(ref.at(s).curvature));
    // The offset curve at distance t from a curve of curvature k has curvature k / (1 - k t).
    const double k_eff = k / std::max(0.2, 1 - k * std::abs(t_max));
    double step = kMaxSampleStepM;
    if (k_eff > 0) step = std::min(step, std::sqrt(8 * kChordToleranceM / k_eff));
    step = std::max(step, kMinSampleStepM);
    const int n = std::max(1, static_cast<int>(std::ceil((b - a) / step - 1e-9)));
    for (int j = 1; j < n; ++j) out.push_back(a + (b - a) * j / n);
    out.push_back(b);
  }
  return out;
}

std::vector<LanePoint> sample_lane(const ReferenceLine& ref, const odr::Road& road,
                                   std::size_t section, int odr_id, bool forward) {
  const odr::LaneSection& sec = road.sections[section];
  const double s0 = sec.s, s1 = section_end(road, section);
  std::vector<double> breaks;
  const std::vector<odr::Lane>& side = odr_id > 0 ? sec.left : sec.right;
  const std::size_t n = static_cast<std::size_t>(std::abs(odr_id));
  for (std::size_t i = 0; i < n && i < side.size(); ++i)
    for (const odr::LaneWidth& w : side[i].widths) breaks.push_back(s0 + w.s_offset);
  const LaneBorders b0 = lane_borders(road, section, odr_id, s0);
  const LaneBorders b1 = lane_borders(road, section, odr_id, s1);
  const double t_max =
      std::max({std::abs(b0.inner), std::abs(b0.outer), std::abs(b1.inner), std::abs(b1.outer)});
  std::vector<double> stations = sample_stations(ref, road, s0, s1, t_max, breaks);
  if (!forward) std::reverse(stations.begin(), stations.end());
  std::vector<LanePoint> out;
  out.reserve(stations.size());
  for (double s : stations) {
    LanePoint p = cross_section(ref, road, section, odr_id, forward, s);
    if (!out.empty())
      p.dist = out.back().dist +
               std::hypot(p.center.x - out.back().center.x, p.center.y - out.back().center.y);
    out.push_back(p);
  }
  return out;
}

}  // namespace e2e::map
