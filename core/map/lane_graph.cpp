// build_lanes: one Lane per lane of every lane section, sampled, with its neighbours.
#include <cmath>

#include "core/base/error.hpp"
#include "core/map/lane_sampling.hpp"
#include "core/map/odr_lookup.hpp"
#include "core/map/road_network_data.hpp"

namespace e2e::map {
namespace {

// Lanes wider than this, or samples beyond this many metres from the origin, come from broken
// width polynomials; refusing them keeps the grid index bounded.
constexpr double kMaxLaneWidthM = 100;
constexpr double kMaxSampleCoordinateM = 2e7;
constexpr std::size_t kMaxSamples = 3'000'000;

void check_samples(const RoadNetwork::Data& d, const odr::Road& road, const odr::Lane& lane,
                   const std::vector<LanePoint>& samples) {
  for (const LanePoint& p : samples) {
    const bool finite = std::isfinite(p.left.x) && std::isfinite(p.left.y) &&
                        std::isfinite(p.right.x) && std::isfinite(p.right.y) &&
                        std::isfinite(p.heading);
    const char* what = nullptr;
    if (!finite || std::abs(p.left.x) > kMaxSampleCoordinateM ||
        std::abs(p.left.y) > kMaxSampleCoordinateM || std::abs(p.right.x) > kMaxSampleCoordinateM ||
        std::abs(p.right.y) > kMaxSampleCoordinateM)
      what = "lies out of range";
    else if (p.width > kMaxLaneWidthM)
      what = "is wider than 100 m";
    if (what) {
      const int line = lane.source_line ? lane.source_line : road.source_line;
      std::string msg = d.source_name;
      if (line) msg.append(":").append(std::to_string(line));
      msg.append(": <lane> ").append(std::to_string(lane.id)).append(" of road \"");
      msg.append(road.id).append("\" ").append(what).append(" at s=").append(std::to_string(p.s));
      fail(ErrorCode::kFormat, msg);
    }
  }
}

void set_neighbours(Lane& lane, const SectionLanes& sl) {
  // Inward and outward in OpenDRIVE numbering, skipping the centre lane.
  const int k = lane.odr_id;
  const int toward_plus = k == -1 ? 1 : k + 1;
  const int toward_minus = k == 1 ? -1 : k - 1;
  // Driving along +s, left is toward +t (higher ids); against s, left is toward -t.
  const int left = lane.forward ? toward_plus : toward_minus;
  const int right = lane.forward ? toward_minus : toward_plus;
  lane.left = sl.find(left);
  lane.right = sl.find(right);
  lane.left_same_direction = lane.left != kNoLane && ((left < 0) == lane.forward);
  lane.right_same_direction = lane.right != kNoLane && ((right < 0) == lane.forward);
}

}  // namespace

void build_lanes(RoadNetwork::Data& d) {
  const odr::Document& doc = d.doc;
  d.ref_lines.reserve(doc.roads.size());
  for (const odr::Road& road : doc.roads) d.ref_lines.emplace_back(road);
  std::size_t total_samples = 0;
  d.sections.resize(doc.roads.size());
  for (std::size_t r = 0; r < doc.roads.size(); ++r) {
    const odr::Road& road = doc.roads[r];
    const int junction = road.junction == "-1" ? -1 : d.junction_by_id.at(road.junction);
    for (std::size_t k = 0; k < road.sections.size(); ++k) {
      const odr::LaneSection& sec = road.sections[k];
      SectionLanes sl;
      sl.base = static_cast<LaneId>(d.lanes.size());
      sl.right = static_cast<int>(sec.right.size());
      sl.left = static_cast<int>(sec.left.size());
      d.sections[r].push_back(sl);
      auto add = [&](const odr::Lane& ol) {
        Lane lane;
        lane.id = static_cast<LaneId>(d.lanes.size());
        lane.road = static_cast<int>(r);
        lane.section = static_cast<int>(k);
        lane.odr_id = ol.id;
        lane.type = ol.type;
        lane.drivable = is_drivable(ol.type);
        lane.forward = ol.id < 0;
        lane.junction = junction;
        lane.s_begin = sec.s;
        lane.s_end = section_end(road, k);
        lane.samples = sample_lane(d.ref_lines[r], road, k, ol.id, lane.forward);
        check_samples(d, road, ol, lane.samples);
        total_samples += lane.samples.size();
        if (total_samples > kMaxSamples)
          fail(ErrorCode::kFormat, d.source_name + ": the network is too large to sample (over " +
                                       std::to_string(kMaxSamples) + " lane samples)");
        lane.length = lane.samples.back().dist;
        d.lanes.push_back(std::move(lane));
      };
      for (auto it = sec.right.rbegin(); it != sec.right.rend(); ++it) add(*it);
      for (const odr::Lane& ol : sec.left) add(ol);
    }
  }
  for (Lane& lane : d.lanes)
    set_neighbours(
        lane,
        d.sections[static_cast<std::size_t>(lane.road)][static_cast<std::size_t>(lane.section)]);
}

}  // namespace e2e::map
