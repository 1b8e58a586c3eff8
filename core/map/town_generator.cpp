#include "core/map/town_generator.hpp"

#include <algorithm>
#include <limits>
#include <map>

#include "core/base/seeded_random.hpp"
#include "core/map/town_build_parts.hpp"
#include "core/map/town_junction_builder.hpp"
#include "core/map/town_speed_zones.hpp"
#include "core/map/town_street_layout.hpp"
#include "core/map/town_street_road.hpp"

namespace e2e::map {
namespace {

void set_header(const TownSpec& spec, const StreetLayout& layout, odr::Document& document) {
  double west = std::numeric_limits<double>::max(), south = west;
  double east = std::numeric_limits<double>::lowest(), north = east;
  const auto neighbours = layout.neighbours();
  for (std::size_t p = 0; p < layout.points.size(); ++p) {
    if (neighbours[p].empty()) continue;
    west = std::min(west, layout.points[p].x());
    east = std::max(east, layout.points[p].x());
    south = std::min(south, layout.points[p].y());
    north = std::max(north, layout.points[p].y());
  }
  const double margin = CrossSection(spec).half_width();
  document.header.rev_major = 1;
  document.header.rev_minor = 4;
  document.header.name = spec.name;
  document.header.version = std::string("1");  // not a literal: GCC 12 -Wrestrict false positive
  document.header.vendor = "e2edrive";
  document.header.west = west - margin;
  document.header.east = east + margin;
  document.header.south = south - margin;
  document.header.north = north + margin;
}

}  // namespace

odr::Document generate_town(const TownSpec& spec, std::uint64_t seed) {
  SeededRandom random(seed);
  const StreetLayout layout = make_street_layout(spec, random);
  const auto streets = trace_streets(layout);
  const auto neighbours = layout.neighbours();

  odr::Document document;
  set_header(spec, layout, document);
  IdSource ids;
  std::vector<std::string> street_ids;
  for (std::size_t i = 0; i < streets.size(); ++i) street_ids.push_back(ids.take());
  std::map<int, std::string> junction_ids;  // by layout point
  for (std::size_t p = 0; p < neighbours.size(); ++p) {
    if (neighbours[p].size() >= 3) junction_ids[static_cast<int>(p)] = ids.take();
  }

  std::map<int, std::vector<JunctionArm>> arms;
  for (std::size_t i = 0; i < streets.size(); ++i) {
    const auto& street = streets[i];
    std::vector<Eigen::Vector2d> points;
    for (int p : street) points.push_back(layout.points[static_cast<std::size_t>(p)]);
    document.roads.push_back(make_street_road(street_ids[i], points,
                                              junction_ids.at(street.front()),
                                              junction_ids.at(street.back()), spec));
    const std::size_t n = points.size();
    arms[street.front()].push_back(
        {i, odr::ContactPoint::kStart, (points[1] - points[0]).normalized()});
    arms[street.back()].push_back(
        {i, odr::ContactPoint::kEnd, (points[n - 2] - points[n - 1]).normalized()});
  }
  for (const auto& [point, junction_arms] : arms) {
    build_junction(junction_ids.at(point), layout.points[static_cast<std::size_t>(point)],
                   junction_arms, spec, ids, document);
  }
  assign_speed_zones(document, streets.size(), spec, random, ids);
  return document;
}

}  // namespace e2e::map
