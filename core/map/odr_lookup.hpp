#pragma once
// Small look-ups into the raw model shared by the checks and the derived network.
#include <algorithm>
#include <vector>

#include "core/map/odr_model.hpp"

namespace e2e::map {

// The lane with an OpenDRIVE id in a section whose sides are ordered outward with consecutive
// ids (check_document guarantees that); nullptr when there is none.
inline const odr::Lane* find_odr_lane(const odr::LaneSection& sec, int id) {
  if (id == 0) return &sec.center;
  const std::vector<odr::Lane>& side = id > 0 ? sec.left : sec.right;
  const long index = (id > 0 ? static_cast<long>(id) : -static_cast<long>(id)) - 1;
  if (index >= static_cast<long>(side.size())) return nullptr;
  const odr::Lane& lane = side[static_cast<std::size_t>(index)];
  return lane.id == id ? &lane : nullptr;
}

// Lanes that vehicles drive: driving, entry, exit and ramp lanes.
inline bool is_drivable(odr::LaneType t) {
  switch (t) {
    case odr::LaneType::kDriving:
    case odr::LaneType::kEntry:
    case odr::LaneType::kExit:
    case odr::LaneType::kOnRamp:
    case odr::LaneType::kOffRamp:
    case odr::LaneType::kConnectingRamp:
      return true;
    default:
      return false;
  }
}

// Index of the record in force at `s` among records sorted by a non-decreasing key: the last one
// whose key is <= s, or 0 before the first.
template <typename T, typename Key>
std::size_t record_at(const std::vector<T>& records, double s, Key key) {
  auto it = std::upper_bound(records.begin(), records.end(), s,
                             [&](double value, const T& r) { return value < key(r); });
  return it == records.begin() ? 0 : static_cast<std::size_t>(it - records.begin()) - 1;
}

inline std::size_t section_index_at(const odr::Road& road, double s) {
  return record_at(road.sections, s, [](const odr::LaneSection& sec) { return sec.s; });
}

// Road s where a section ends: the next section's start, or the road's end.
inline double section_end(const odr::Road& road, std::size_t k) {
  return k + 1 < road.sections.size() ? road.sections[k + 1].s : road.length;
}

}  // namespace e2e::map
