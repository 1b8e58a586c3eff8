// RoadNetwork: runs the builders in order and answers queries on what they made.
#include "core/map/road_network.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "core/base/error.hpp"
#include "core/map/lane_cross_section.hpp"
#include "core/map/odr_lookup.hpp"
#include "core/map/opendrive_loader.hpp"
#include "core/map/road_network_data.hpp"
#include "core/map/road_profile.hpp"

namespace e2e::map {
namespace {

double lerp(double a, double b, double u) {
  return a + u * (b - a);
}
Point2 lerp(const Point2& a, const Point2& b, double u) {
  return {lerp(a.x, b.x, u), lerp(a.y, b.y, u)};
}
double wrap(double a) {
  return std::remainder(a, 2 * std::numbers::pi);
}

LanePoint lerp(const LanePoint& a, const LanePoint& b, double u) {
  LanePoint p;
  p.s = lerp(a.s, b.s, u);
  p.dist = lerp(a.dist, b.dist, u);
  p.center = lerp(a.center, b.center, u);
  p.left = lerp(a.left, b.left, u);
  p.right = lerp(a.right, b.right, u);
  p.heading = wrap(a.heading + u * wrap(b.heading - a.heading));
  p.width = lerp(a.width, b.width, u);
  p.z = lerp(a.z, b.z, u);
  p.z_left = lerp(a.z_left, b.z_left, u);
  p.z_right = lerp(a.z_right, b.z_right, u);
  p.grade = lerp(a.grade, b.grade, u);
  return p;
}

// Index i of the samples bracketing a value of `key` (monotone along the samples, either way).
template <typename Key>
std::size_t bracket(const std::vector<LanePoint>& samples, double value, Key key) {
  if (samples.size() < 2) return 0;
  const bool rising = key(samples.back()) >= key(samples.front());
  auto it = std::upper_bound(
      samples.begin() + 1, samples.end() - 1, value,
      [&](double v, const LanePoint& p) { return rising ? v < key(p) : v > key(p); });
  return static_cast<std::size_t>(it - samples.begin()) - 1;
}

double fraction(double a, double b, double v) {
  return b != a ? std::clamp((v - a) / (b - a), 0.0, 1.0) : 0.0;
}

}  // namespace

std::size_t section_of(const RoadNetwork::Data& d, int road, double s) {
  const odr::Road& r = d.doc.roads[static_cast<std::size_t>(road)];
  return section_index_at(r, std::clamp(s, 0.0, r.length));
}

double lane_s_at(const Lane& lane, double dist) {
  const auto& smp = lane.samples;
  if (smp.size() < 2) return smp.empty() ? lane.s_begin : smp.front().s;
  const std::size_t i = bracket(smp, dist, [](const LanePoint& p) { return p.dist; });
  return lerp(smp[i].s, smp[i + 1].s, fraction(smp[i].dist, smp[i + 1].dist, dist));
}

double lane_dist_at(const Lane& lane, double s) {
  const auto& smp = lane.samples;
  if (smp.size() < 2) return 0;
  const std::size_t i = bracket(smp, s, [](const LanePoint& p) { return p.s; });
  return lerp(smp[i].dist, smp[i + 1].dist, fraction(smp[i].s, smp[i + 1].s, s));
}

RoadNetwork::RoadNetwork(odr::Document doc, const std::string& source_name,
                         std::vector<std::string> warnings) {
  check_document(doc, source_name);
  auto d = std::make_shared<Data>();
  d->doc = std::move(doc);
  d->source_name = source_name;
  d->warnings = std::move(warnings);
  for (std::size_t i = 0; i < d->doc.roads.size(); ++i)
    d->road_by_id.emplace(d->doc.roads[i].id, static_cast<int>(i));
  for (std::size_t i = 0; i < d->doc.junctions.size(); ++i)
    d->junction_by_id.emplace(d->doc.junctions[i].id, static_cast<int>(i));
  for (const odr::Road& road : d->doc.roads) d->has_relief = d->has_relief || road_has_relief(road);
  build_lanes(*d);
  link_lanes(*d);
  build_junctions(*d);
  build_speed_limits(*d);
  build_traffic_lights(*d);
  build_marks(*d);
  d->drivable_locator.build(d->lanes, true);
  d->all_locator.build(d->lanes, false);
  build_stats(*d);
  build_connectivity(*d);
  data_ = std::move(d);
}

RoadNetwork RoadNetwork::load(const std::string& path, const LoadOptions& options) {
  std::vector<std::string> warnings;
  odr::Document doc = load_opendrive_file(path, options, &warnings);
  return RoadNetwork(std::move(doc), std::filesystem::path(path).filename().string(),
                     std::move(warnings));
}

const odr::Document& RoadNetwork::document() const {
  return data_->doc;
}
const std::string& RoadNetwork::source_name() const {
  return data_->source_name;
}
const std::vector<std::string>& RoadNetwork::warnings() const {
  return data_->warnings;
}

int RoadNetwork::road_index(std::string_view id) const {
  auto it = data_->road_by_id.find(id);
  return it == data_->road_by_id.end() ? -1 : it->second;
}

int RoadNetwork::junction_index(std::string_view id) const {
  auto it = data_->junction_by_id.find(id);
  return it == data_->junction_by_id.end() ? -1 : it->second;
}

const std::vector<Lane>& RoadNetwork::lanes() const {
  return data_->lanes;
}

const Lane& RoadNetwork::lane(LaneId id) const {
  require(id >= 0 && static_cast<std::size_t>(id) < data_->lanes.size(),
          "lane id " + std::to_string(id) + " is not in [0, " +
              std::to_string(data_->lanes.size()) + ")");
  return data_->lanes[static_cast<std::size_t>(id)];
}

LaneId RoadNetwork::find_lane(int road, int odr_lane, double s) const {
  if (road < 0 || static_cast<std::size_t>(road) >= data_->doc.roads.size()) return kNoLane;
  return data_->sections[static_cast<std::size_t>(road)][section_of(*data_, road, s)].find(
      odr_lane);
}

RefPoint RoadNetwork::reference_at(int road, double s) const {
  require(road >= 0 && static_cast<std::size_t>(road) < data_->doc.roads.size(),
          "road index " + std::to_string(road) + " is out of range");
  return data_->ref_lines[static_cast<std::size_t>(road)].at(s);
}

double RoadNetwork::lane_offset_at(int road, double s) const {
  require(road >= 0 && static_cast<std::size_t>(road) < data_->doc.roads.size(),
          "road index " + std::to_string(road) + " is out of range");
  return map::lane_offset(data_->doc.roads[static_cast<std::size_t>(road)], s);
}

LanePoint RoadNetwork::lane_point_at_s(LaneId id, double s) const {
  const Lane& l = lane(id);
  const std::size_t r = static_cast<std::size_t>(l.road);
  s = std::clamp(s, l.s_begin, l.s_end);
  LanePoint p = cross_section(data_->ref_lines[r], data_->doc.roads[r],
                              static_cast<std::size_t>(l.section), l.odr_id, l.forward, s);
  p.dist = lane_dist_at(l, s);
  return p;
}

LanePoint RoadNetwork::lane_point(LaneId id, double dist) const {
  const Lane& l = lane(id);
  const auto& smp = l.samples;
  if (smp.size() < 2) return smp.front();
  const std::size_t i = bracket(smp, dist, [](const LanePoint& p) { return p.dist; });
  return lerp(smp[i], smp[i + 1], fraction(smp[i].dist, smp[i + 1].dist, dist));
}

double RoadNetwork::road_s(LaneId id, double dist) const {
  return lane_s_at(lane(id), dist);
}
double RoadNetwork::dist_at_s(LaneId id, double s) const {
  return lane_dist_at(lane(id), s);
}

std::vector<Point2> RoadNetwork::lane_outline(LaneId id) const {
  const Lane& l = lane(id);
  std::vector<Point2> out;
  out.reserve(2 * l.samples.size());
  for (const LanePoint& p : l.samples) out.push_back(p.left);
  for (auto it = l.samples.rbegin(); it != l.samples.rend(); ++it) out.push_back(it->right);
  return out;
}

const std::vector<MarkLine>& RoadNetwork::marks() const {
  return data_->marks;
}
const std::vector<CurbLine>& RoadNetwork::curbs() const {
  return data_->curbs;
}

namespace {

Location to_location(const RoadNetwork::Data& d, const LocatorHit& hit, const double* yaw) {
  Location loc;
  if (hit.lane == kNoLane) return loc;
  const Lane& lane = d.lanes[static_cast<std::size_t>(hit.lane)];
  const LanePoint& a = lane.samples[hit.sample];
  const LanePoint& b = lane.samples[hit.sample + 1];
  loc.lane = hit.lane;
  loc.road = lane.road;
  loc.road_id = d.doc.roads[static_cast<std::size_t>(lane.road)].id;
  loc.odr_lane = lane.odr_id;
  loc.s = lerp(a.s, b.s, hit.u);
  loc.dist = lerp(a.dist, b.dist, hit.u);
  loc.offset = hit.offset;
  loc.heading_error = yaw ? wrap(*yaw - hit.heading) : 0.0;
  loc.width = 2 * hit.half_width;
  loc.on_lane = hit.inside;
  loc.z = hit.z;
  loc.in_junction = lane.junction >= 0;
  loc.junction = lane.junction;
  const std::vector<SpeedZone>& zones = lane.speed;
  loc.speed_limit_kmh = kDefaultSpeedLimitKmh;
  for (const SpeedZone& z : zones) {
    if (z.dist > loc.dist) break;
    loc.speed_limit_kmh = z.kmh;
  }
  return loc;
}

}  // namespace

Location RoadNetwork::locate(double x, double y, double yaw, LaneSet set) const {
  const LaneLocator& index =
      set == LaneSet::kDrivable ? data_->drivable_locator : data_->all_locator;
  return to_location(*data_, index.find(x, y, &yaw), &yaw);
}

Location RoadNetwork::locate(double x, double y, LaneSet set) const {
  const LaneLocator& index =
      set == LaneSet::kDrivable ? data_->drivable_locator : data_->all_locator;
  return to_location(*data_, index.find(x, y, nullptr), nullptr);
}

Location RoadNetwork::locate_3d(double x, double y, double z, double yaw, LaneSet set) const {
  const LaneLocator& index =
      set == LaneSet::kDrivable ? data_->drivable_locator : data_->all_locator;
  return to_location(*data_, index.find(x, y, &yaw, &z), &yaw);
}

Location RoadNetwork::locate_3d(double x, double y, double z, LaneSet set) const {
  const LaneLocator& index =
      set == LaneSet::kDrivable ? data_->drivable_locator : data_->all_locator;
  return to_location(*data_, index.find(x, y, nullptr, &z), nullptr);
}

bool RoadNetwork::has_relief() const {
  return data_->has_relief;
}

int RoadNetwork::junction_at(double x, double y) const {
  return junction_containing(*data_, x, y);
}

double RoadNetwork::speed_limit_kmh(LaneId id, double dist) const {
  double kmh = kDefaultSpeedLimitKmh;
  for (const SpeedZone& z : lane(id).speed) {
    if (z.dist > dist) break;
    kmh = z.kmh;
  }
  return kmh;
}

const std::vector<SpeedSign>& RoadNetwork::speed_signs() const {
  return data_->speed_signs;
}
const std::vector<TrafficLight>& RoadNetwork::traffic_lights() const {
  return data_->lights;
}
const std::vector<JunctionInfo>& RoadNetwork::junctions() const {
  return data_->junctions;
}
const NetworkStats& RoadNetwork::stats() const {
  return data_->stats;
}
const Connectivity& RoadNetwork::connectivity() const {
  return data_->connectivity;
}

}  // namespace e2e::map
