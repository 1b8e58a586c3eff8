// build_speed_limits: speed signs, the lanes each rules, and the speed zones of every lane, by
// the rule documented in road_network.hpp (nearest sign upstream along the lane graph, then the
// road type's speed, then kDefaultSpeedLimitKmh).
#include <algorithm>
#include <charconv>
#include <queue>
#include <tuple>

#include "core/map/lane_cross_section.hpp"
#include "core/map/road_network_data.hpp"

namespace e2e::map {
namespace {

constexpr double kMphToKmh = 1.609344;

// CARLA's speed-sign objects are named Speed_<kmh>.
bool object_speed(const odr::Object& o, double* kmh) {
  constexpr std::string_view kPrefix = "Speed_";
  std::string_view name = o.name;
  if (name.substr(0, kPrefix.size()) != kPrefix) return false;
  name.remove_prefix(kPrefix.size());
  int value = 0;
  auto [end, ec] = std::from_chars(name.data(), name.data() + name.size(), value);
  if (ec != std::errc() || end == name.data() || value <= 0) return false;
  *kmh = value;
  return true;
}

// OpenDRIVE's (German) catalogue code 274 is a maximum-speed sign; its value is in its unit,
// km/h when the file names none.
bool signal_speed(const odr::Signal& s, double* kmh) {
  if (s.type != "274" || !(s.value > 0)) return false;
  if (s.unit.empty() || s.unit == "km/h") {
    *kmh = s.value;
  } else if (s.unit == "mph") {
    *kmh = s.value * kMphToKmh;
  } else if (s.unit == "m/s") {
    *kmh = s.value * 3.6;
  } else {
    return false;
  }
  return true;
}

bool side_matches(char orientation, bool forward) {
  if (orientation == '+') return forward;
  if (orientation == '-') return !forward;
  return true;
}

bool in_validity(const std::vector<odr::LaneValidity>& validity, int odr_id) {
  bool restricts = false;
  for (const odr::LaneValidity& v : validity) {
    if (v.from_lane == 0 && v.to_lane == 0) continue;
    restricts = true;
    if (odr_id >= std::min(v.from_lane, v.to_lane) && odr_id <= std::max(v.from_lane, v.to_lane))
      return true;
  }
  return !restricts;
}

// The drivable lanes of the section at s for which `keep(lane)` holds.
template <typename Keep>
std::vector<LaneId> lanes_at(const RoadNetwork::Data& d, int road, double s, Keep keep) {
  const SectionLanes& sl = d.sections[static_cast<std::size_t>(road)][section_of(d, road, s)];
  std::vector<LaneId> out;
  for (LaneId id = sl.base; id < sl.base + sl.left + sl.right; ++id) {
    const Lane& lane = d.lanes[static_cast<std::size_t>(id)];
    if (lane.drivable && keep(lane)) out.push_back(id);
  }
  return out;
}

void collect_signs(RoadNetwork::Data& d) {
  for (std::size_t r = 0; r < d.doc.roads.size(); ++r) {
    const odr::Road& road = d.doc.roads[r];
    const int ri = static_cast<int>(r);
    auto place = [&](SpeedSign sign) {
      sign.position = offset_point(d.ref_lines[r].at(sign.s), sign.t);
      d.speed_signs.push_back(std::move(sign));
    };
    for (const odr::Signal& s : road.signals) {
      SpeedSign sign;
      if (!signal_speed(s, &sign.kmh)) continue;
      sign.id = s.id;
      sign.road = ri;
      sign.s = s.s;
      sign.t = s.t;
      sign.source_line = s.source_line;
      sign.lanes = lanes_at(d, ri, s.s, [&](const Lane& l) {
        return side_matches(s.orientation, l.forward) && in_validity(s.validity, l.odr_id);
      });
      place(std::move(sign));
    }
    for (const odr::Object& o : road.objects) {
      SpeedSign sign;
      if (!object_speed(o, &sign.kmh)) continue;
      sign.id = o.id;
      sign.road = ri;
      sign.s = o.s;
      sign.t = o.t;
      sign.is_object = true;
      sign.source_line = o.source_line;
      const double centre = lane_offset(road, std::clamp(o.s, 0.0, road.length));
      constexpr double kOnCentre = 0.05;
      char side = o.orientation;
      if (o.t < centre - kOnCentre) side = '+';
      if (o.t > centre + kOnCentre) side = '-';
      sign.lanes =
          lanes_at(d, ri, o.s, [&](const Lane& l) { return side_matches(side, l.forward); });
      place(std::move(sign));
    }
  }
}

// Zones from the road type records along the whole lane, starting at its entry.
std::vector<SpeedZone> road_type_zones(const RoadNetwork::Data& d, const Lane& lane) {
  const odr::Road& road = d.doc.roads[static_cast<std::size_t>(lane.road)];
  std::vector<SpeedZone> zones;
  auto kmh_of = [&](std::size_t i) {
    const odr::RoadType& t = road.types[i];
    return t.has_speed ? t.max_speed_mps * 3.6 : kDefaultSpeedLimitKmh;
  };
  // The record in force at the lane's entry, then every record that starts inside the lane.
  const double entry_s = lane.forward ? lane.s_begin : lane.s_end;
  double entry_kmh = kDefaultSpeedLimitKmh;
  for (std::size_t i = 0; i < road.types.size(); ++i)
    if (lane.forward ? road.types[i].s <= entry_s : road.types[i].s < entry_s)
      entry_kmh = kmh_of(i);
  zones.push_back({0, entry_kmh, -1});
  std::vector<SpeedZone> inner;
  for (std::size_t i = 0; i < road.types.size(); ++i) {
    const double s = road.types[i].s;
    if (s <= lane.s_begin || s >= lane.s_end) continue;
    if (lane.forward) {
      inner.push_back({lane_dist_at(lane, s), kmh_of(i), -1});
    } else {
      // Driving against s, the record before this one rules from s downward.
      inner.push_back({lane_dist_at(lane, s), i > 0 ? kmh_of(i - 1) : kDefaultSpeedLimitKmh, -1});
    }
  }
  std::sort(inner.begin(), inner.end(),
            [](const SpeedZone& a, const SpeedZone& b) { return a.dist < b.dist; });
  zones.insert(zones.end(), inner.begin(), inner.end());
  return zones;
}

}  // namespace

void build_speed_limits(RoadNetwork::Data& d) {
  collect_signs(d);
  const std::size_t n = d.lanes.size();
  std::vector<std::vector<SpeedZone>> in_lane(n);
  for (std::size_t i = 0; i < d.speed_signs.size(); ++i)
    for (LaneId id : d.speed_signs[i].lanes) {
      const Lane& lane = d.lanes[static_cast<std::size_t>(id)];
      in_lane[static_cast<std::size_t>(id)].push_back(
          {lane_dist_at(lane, d.speed_signs[i].s), d.speed_signs[i].kmh, static_cast<int>(i)});
    }
  for (auto& zones : in_lane)
    std::sort(zones.begin(), zones.end(), [](const SpeedZone& a, const SpeedZone& b) {
      return a.dist < b.dist || (a.dist == b.dist && a.kmh < b.kmh);
    });

  // Multi-source Dijkstra over lane entries: the key is the driving distance from the sign.
  using Item = std::tuple<double, double, LaneId, int>;  // distance, kmh, lane, sign
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  std::vector<bool> done(n, false);
  std::vector<SpeedZone> entry(n);
  auto push_successors = [&](const Lane& lane, double distance, double kmh, int sign) {
    for (LaneId next : lane.successors)
      if (d.lanes[static_cast<std::size_t>(next)].drivable)
        queue.emplace(distance, kmh, next, sign);
  };
  for (std::size_t i = 0; i < n; ++i)
    if (d.lanes[i].drivable && !in_lane[i].empty()) {
      const SpeedZone& last = in_lane[i].back();
      push_successors(d.lanes[i], d.lanes[i].length - last.dist, last.kmh, last.sign);
    }
  while (!queue.empty()) {
    auto [distance, kmh, id, sign] = queue.top();
    queue.pop();
    const std::size_t i = static_cast<std::size_t>(id);
    if (done[i]) continue;
    done[i] = true;
    entry[i] = {0, kmh, sign};
    if (in_lane[i].empty()) push_successors(d.lanes[i], distance + d.lanes[i].length, kmh, sign);
  }

  for (std::size_t i = 0; i < n; ++i) {
    Lane& lane = d.lanes[i];
    std::vector<SpeedZone> zones =
        done[i] ? std::vector<SpeedZone>{entry[i]} : road_type_zones(d, lane);
    if (!in_lane[i].empty()) {
      // Signs override whatever held before them.
      const double first = in_lane[i].front().dist;
      std::erase_if(zones, [&](const SpeedZone& z) { return z.dist >= first && z.dist > 0; });
      zones.insert(zones.end(), in_lane[i].begin(), in_lane[i].end());
    }
    lane.speed = std::move(zones);
  }
}

}  // namespace e2e::map
