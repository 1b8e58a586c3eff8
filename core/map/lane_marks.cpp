// build_marks: lane marks as polylines along lane borders (OpenDRIVE puts a lane's roadMark on
// its outer border, the centre lane's on the lane offset line), and kerb lines where a sidewalk
// meets a lane that is not a sidewalk.
#include <algorithm>
#include <cmath>

#include "core/map/lane_cross_section.hpp"
#include "core/map/lane_sampling.hpp"
#include "core/map/odr_lookup.hpp"
#include "core/map/road_network_data.hpp"
#include "core/map/road_profile.hpp"

namespace e2e::map {
namespace {

void add_lane_marks(RoadNetwork::Data& d, std::size_t r, std::size_t k, const odr::Lane& lane) {
  const odr::Road& road = d.doc.roads[r];
  const odr::LaneSection& sec = road.sections[k];
  const double sec_end = section_end(road, k);
  std::vector<double> breaks;
  const std::vector<odr::Lane>& side = lane.id > 0 ? sec.left : sec.right;
  for (std::size_t i = 0; i < static_cast<std::size_t>(std::abs(lane.id)) && i < side.size(); ++i)
    for (const odr::LaneWidth& w : side[i].widths) breaks.push_back(sec.s + w.s_offset);
  for (std::size_t m = 0; m < lane.marks.size(); ++m) {
    const odr::RoadMark& mark = lane.marks[m];
    if (mark.type == odr::MarkType::kNone) continue;
    const double a = sec.s + mark.s_offset;
    const double b = m + 1 < lane.marks.size() ? sec.s + lane.marks[m + 1].s_offset : sec_end;
    if (!(b - a > 1e-6) || a >= sec_end) continue;
    auto t_at = [&](double s) {
      return lane.id == 0 ? lane_offset(road, s) : lane_borders(road, k, lane.id, s).outer;
    };
    const double t_max = std::max(std::abs(t_at(a)), std::abs(t_at(std::min(b, sec_end))));
    MarkLine line;
    line.type = mark.type;
    line.color = mark.color;
    line.width = mark.width;
    line.road = static_cast<int>(r);
    line.section = static_cast<int>(k);
    line.odr_lane = lane.id;
    const bool relief = road_has_relief(road);
    for (double s : sample_stations(d.ref_lines[r], road, a, std::min(b, sec_end), t_max, breaks)) {
      line.points.push_back(offset_point(d.ref_lines[r].at(s), t_at(s)));
      if (relief) line.z.push_back(road_height(road, s) + t_at(s) * std::sin(road_roll(road, s)));
    }
    d.marks.push_back(std::move(line));
  }
}

bool is_walkway(odr::LaneType t) {
  return t == odr::LaneType::kSidewalk;
}

}  // namespace

void build_marks(RoadNetwork::Data& d) {
  for (std::size_t r = 0; r < d.doc.roads.size(); ++r) {
    const odr::Road& road = d.doc.roads[r];
    for (std::size_t k = 0; k < road.sections.size(); ++k) {
      const odr::LaneSection& sec = road.sections[k];
      add_lane_marks(d, r, k, sec.center);
      for (const odr::Lane& lane : sec.left) add_lane_marks(d, r, k, lane);
      for (const odr::Lane& lane : sec.right) add_lane_marks(d, r, k, lane);
    }
  }
  // A lane's left border is the one toward the centre lane (right-hand traffic).
  for (const Lane& lane : d.lanes) {
    if (!is_walkway(lane.type)) continue;
    auto kerb_toward = [&](LaneId neighbour, bool left) {
      if (neighbour == kNoLane || is_walkway(d.lanes[static_cast<std::size_t>(neighbour)].type))
        return;
      CurbLine curb;
      curb.sidewalk = lane.id;
      for (const LanePoint& p : lane.samples) curb.points.push_back(left ? p.left : p.right);
      d.curbs.push_back(std::move(curb));
    };
    kerb_toward(lane.left, true);
    kerb_toward(lane.right, false);
  }
}

}  // namespace e2e::map
