#include "core/map/road_profile.hpp"

#include "core/map/odr_lookup.hpp"

namespace e2e::map {
namespace {

double profile_at(const std::vector<odr::ProfileRecord>& records, double s, double* slope) {
  if (records.empty()) {
    if (slope) *slope = 0;
    return 0;
  }
  const odr::ProfileRecord& r =
      records[record_at(records, s, [](const odr::ProfileRecord& p) { return p.s; })];
  if (slope) *slope = r.poly.slope(s - r.s);
  return r.poly.value(s - r.s);
}

bool any_nonzero(const std::vector<odr::ProfileRecord>& records) {
  for (const odr::ProfileRecord& r : records)
    if (r.poly.a != 0 || r.poly.b != 0 || r.poly.c != 0 || r.poly.d != 0) return true;
  return false;
}

}  // namespace

double road_height(const odr::Road& road, double s, double* slope) {
  return profile_at(road.elevation, s, slope);
}

double road_roll(const odr::Road& road, double s) {
  return profile_at(road.superelevation, s, nullptr);
}

bool road_has_relief(const odr::Road& road) {
  return any_nonzero(road.elevation) || any_nonzero(road.superelevation);
}

}  // namespace e2e::map
