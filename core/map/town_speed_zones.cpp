#include "core/map/town_speed_zones.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <string>
#include <vector>

namespace e2e::map {
namespace {

constexpr double kSignFromJunction = 5.0;
// A 90 zone drawn from the seed needs a straight stretch this long.
constexpr double kMinFastStretch = 120.0;

// Fast zones belong on long straights, not on streets that bend round corners.
double longest_straight(const odr::Road& road) {
  double longest = 0;
  for (const odr::Geometry& g : road.plan_view) {
    if (g.kind == odr::GeometryKind::kLine) longest = std::max(longest, g.length);
  }
  return longest;
}

odr::RoadType town_type(int zone_kmh) {
  odr::RoadType type;
  type.s = 0;
  type.type = "town";
  type.has_speed = true;
  type.max_speed_mps = zone_kmh / 3.6;
  return type;
}

odr::Signal speed_sign(const std::string& id, int zone_kmh, double s, int side,
                       const CrossSection& cross_section) {
  odr::Signal sign;
  sign.id = id;
  sign.name = "Speed_" + std::to_string(zone_kmh);
  sign.type = "274";
  sign.subtype = "-1";
  sign.country = "DE";
  sign.unit = "km/h";
  sign.value = zone_kmh;
  sign.dynamic = false;
  sign.s = s;
  sign.t = side * cross_section.sidewalk_middle();
  sign.z_offset = 1.8;
  sign.height = 0.6;
  sign.width = 0.6;
  // Lane -1 (right of the reference line) drives along s, lane +1 against it.
  sign.orientation = side < 0 ? '+' : '-';
  sign.validity.push_back({side * kDrivingLane, side * kDrivingLane});
  return sign;
}

}  // namespace

void assign_speed_zones(odr::Document& document, std::size_t street_count, const TownSpec& spec,
                        SeededRandom& random, IdSource& ids) {
  std::vector<std::size_t> by_straight(street_count);
  std::iota(by_straight.begin(), by_straight.end(), std::size_t{0});
  std::stable_sort(by_straight.begin(), by_straight.end(), [&](std::size_t a, std::size_t b) {
    return longest_straight(document.roads[a]) > longest_straight(document.roads[b]);
  });
  std::vector<int> zone(street_count, 30);
  for (std::size_t rank = 0; rank < by_straight.size(); ++rank) {
    const std::size_t street = by_straight[rank];
    const double draw = random.unit();
    if (rank == 0) {
      zone[street] = 90;
    } else if (rank == 1) {
      zone[street] = 60;
    } else if (rank + 1 == by_straight.size()) {
      zone[street] = 30;
    } else if (draw < 0.45) {
      zone[street] = 30;
    } else if (longest_straight(document.roads[street]) >= kMinFastStretch && draw >= 0.8) {
      zone[street] = 90;
    } else {
      zone[street] = 60;
    }
  }
  const CrossSection cross_section(spec);
  std::map<std::string, int> zone_of_road;
  for (std::size_t street = 0; street < street_count; ++street) {
    odr::Road& road = document.roads[street];
    zone_of_road[road.id] = zone[street];
    road.types.push_back(town_type(zone[street]));
    road.signals.push_back(
        speed_sign(ids.take(), zone[street], kSignFromJunction, -1, cross_section));
    road.signals.push_back(
        speed_sign(ids.take(), zone[street], road.length - kSignFromJunction, 1, cross_section));
  }
  for (std::size_t i = street_count; i < document.roads.size(); ++i) {
    odr::Road& road = document.roads[i];
    road.types.push_back(town_type(zone_of_road.at(road.predecessor.id)));
  }
}

}  // namespace e2e::map
