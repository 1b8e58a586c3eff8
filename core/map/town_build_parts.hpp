#pragma once
// Pieces shared by the builders of a generated town: the road cross-section, how a road meets a
// junction, and the id source that numbers every element of the file once.
#include <cstddef>
#include <string>

#include <Eigen/Core>

#include "core/map/odr_model.hpp"
#include "core/map/town_spec.hpp"

namespace e2e::map {

// Every street has, on each side of its centre line: one driving lane, a shoulder (the gutter,
// whose outer edge is the curb) and a sidewalk. OpenDRIVE lane ids 1..3 on the left, -1..-3 on
// the right; a road mark lies on the outer edge of its lane.
struct CrossSection {
  double lane = 3.5, shoulder = 0.3, sidewalk = 2.5;

  explicit CrossSection(const TownSpec& spec)
      : lane(spec.lane_width_m), shoulder(spec.shoulder_width_m), sidewalk(spec.sidewalk_width_m) {}
  double curb_offset() const { return lane + shoulder; }
  double sidewalk_middle() const { return lane + shoulder + 0.5 * sidewalk; }
  double half_width() const { return lane + shoulder + sidewalk; }
};

inline constexpr int kDrivingLane = 1, kShoulderLane = 2, kSidewalkLane = 3;

// A street road's end at a junction. `outward` points from the junction centre along the road.
// At a road's end (contact kEnd) traffic on lane -1 enters the junction, at its start lane +1 does.
struct JunctionArm {
  std::size_t road = 0;  // index into Document::roads
  odr::ContactPoint contact = odr::ContactPoint::kStart;
  Eigen::Vector2d outward{1, 0};

  // The sign of the lane ids on the side where traffic enters the junction from this arm.
  int entry_side() const { return contact == odr::ContactPoint::kEnd ? -1 : 1; }
  // ... and on the side where traffic leaves the junction along this arm.
  int exit_side() const { return -entry_side(); }
};

// Numbers roads, junctions, signals and controllers from one counter, as CARLA's files do, so that
// no two elements share an id.
class IdSource {
 public:
  std::string take() { return std::to_string(next_++); }

 private:
  int next_ = 0;
};

}  // namespace e2e::map
