#pragma once
// Dense sampling of lanes and lane borders: stations along s at most 0.5 m apart, closer where
// the curve is tight so that the chord between stations stays within 1 mm of the curve at the
// lane's outer border, and at every break (plan view record, lane offset or width record), so
// that straight-line interpolation between samples is as good as exact evaluation.
#include <vector>

#include "core/map/odr_model.hpp"
#include "core/map/reference_line.hpp"
#include "core/map/road_network.hpp"

namespace e2e::map {

inline constexpr double kMaxSampleStepM = 0.5;
inline constexpr double kMinSampleStepM = 0.05;
inline constexpr double kChordToleranceM = 1e-3;

// Road s stations over [s0, s1] (both included) for a line at most |t_max| off the reference
// line, breaking at plan view records, lane offsets and the `extra` breaks.
std::vector<double> sample_stations(const ReferenceLine& ref, const odr::Road& road, double s0,
                                    double s1, double t_max, std::vector<double> extra);

// The lane's samples from entry to exit, with dist filled in.
std::vector<LanePoint> sample_lane(const ReferenceLine& ref, const odr::Road& road,
                                   std::size_t section, int odr_id, bool forward);

}  // namespace e2e::map
