#include "core/map/town_lanes.hpp"

namespace e2e::map {
namespace {

odr::Lane lane(int id, odr::LaneType type, double width, const odr::RoadMark& mark) {
  odr::Lane l;
  l.id = id;
  l.type = type;
  l.level = type == odr::LaneType::kSidewalk;
  odr::LaneWidth w;
  w.poly.a = width;
  l.widths.push_back(w);
  l.marks.push_back(mark);
  return l;
}

odr::RoadMark no_mark() {
  return road_mark(0, odr::MarkType::kNone, odr::MarkColor::kStandard, 0);
}

odr::RoadMark curb() {
  return road_mark(0, odr::MarkType::kCurb, odr::MarkColor::kStandard, 0.15);
}

odr::Lane centre_lane() {
  odr::Lane centre;
  centre.id = 0;
  centre.type = odr::LaneType::kNone;
  return centre;
}

}  // namespace

odr::RoadMark road_mark(double s_offset, odr::MarkType type, odr::MarkColor color, double width) {
  odr::RoadMark m;
  m.s_offset = s_offset;
  m.type = type;
  m.color = color;
  m.width = width;
  return m;
}

odr::LaneSection street_section(const CrossSection& cross, double road_length, double approach_m) {
  odr::LaneSection section;
  section.center = centre_lane();
  const odr::RoadMark solid_yellow =
      road_mark(0, odr::MarkType::kSolid, odr::MarkColor::kYellow, 0.15);
  section.center.marks.push_back(solid_yellow);
  // A broken stretch only where it is long enough to see a few dashes.
  if (road_length > 2 * approach_m + 20) {
    section.center.marks.push_back(
        road_mark(approach_m, odr::MarkType::kBroken, odr::MarkColor::kWhite, 0.15));
    odr::RoadMark end = solid_yellow;
    end.s_offset = road_length - approach_m;
    section.center.marks.push_back(end);
  }
  const odr::RoadMark edge_line = road_mark(0, odr::MarkType::kSolid, odr::MarkColor::kWhite, 0.15);
  for (int side : {1, -1}) {
    auto& lanes = side > 0 ? section.left : section.right;
    lanes.push_back(lane(side * kDrivingLane, odr::LaneType::kDriving, cross.lane, edge_line));
    lanes.push_back(lane(side * kShoulderLane, odr::LaneType::kShoulder, cross.shoulder, curb()));
    lanes.push_back(
        lane(side * kSidewalkLane, odr::LaneType::kSidewalk, cross.sidewalk, no_mark()));
  }
  return section;
}

odr::LaneSection connecting_section(const CrossSection& cross) {
  odr::LaneSection section;
  section.center = centre_lane();
  section.center.marks.push_back(no_mark());
  section.right.push_back(lane(-kDrivingLane, odr::LaneType::kDriving, cross.lane, no_mark()));
  return section;
}

odr::LaneSection corner_section(const CrossSection& cross) {
  odr::LaneSection section;
  section.center = centre_lane();
  section.center.marks.push_back(no_mark());
  section.right.push_back(lane(-1, odr::LaneType::kShoulder, cross.shoulder, curb()));
  section.right.push_back(lane(-2, odr::LaneType::kSidewalk, cross.sidewalk, no_mark()));
  return section;
}

}  // namespace e2e::map
