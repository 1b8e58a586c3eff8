#pragma once
// The spatial index behind RoadNetwork::locate: every pair of consecutive lane samples is a
// quadrilateral cell of its lane, bounded by the two cross-section lines, and a uniform grid lists
// the quadrilaterals whose bounding box touches each grid cell. A point inside a lane is always in
// a quadrilateral listed in its own grid cell, so the common case scans one short list.
#include <cstdint>
#include <vector>

#include "core/map/road_network.hpp"

namespace e2e::map {

struct LocatorHit {
  LaneId lane = kNoLane;
  std::uint32_t sample = 0;  // the quadrilateral between samples `sample` and `sample + 1`
  double u = 0;              // fraction from the first to the second sample
  double offset = 0;         // + left of the driving direction
  double half_width = 0;
  double heading = 0;
  double z = 0;  // the lane surface's height at the point
  bool inside = false;
};

class LaneLocator {
 public:
  void build(const std::vector<Lane>& lanes, bool drivable_only);
  // `yaw` may be null: then the lane the point is most central in wins among overlapping lanes.
  // `z` may be null (planar); otherwise, when some lane has height, lanes more than kSameLevelM
  // above or below z do not contain the point, and off every lane the nearest is nearest in 3D.
  LocatorHit find(double x, double y, const double* yaw, const double* z = nullptr) const;

 private:
  struct Quad {
    double ax, ay, qax, qay;  // first centre sample and the unit forward normal of its cross-line
    double bx, by, qbx, qby;
    double hwa, hwb, ha, hb;  // half widths and headings at the two samples
    double za, zb, la, lb;    // centre heights and the rise per metre to the left (roll)
    LaneId lane;
    std::uint32_t sample;
  };
  // Where p falls against a quadrilateral; `outside` is 0 inside, else the distance beyond it.
  LocatorHit probe(const Quad& q, double x, double y, double* outside) const;
  void scan_cell(int cx, int cy, double x, double y, const double* z, LocatorHit* best,
                 double* best_outside) const;
  // How far beyond kSameLevelM the lane's surface at the hit lies from z (0 without heights).
  double level_gap(const LocatorHit& hit, const double* z) const;

  std::vector<Quad> quads_;
  std::vector<std::uint32_t>
      cell_start_;  // CSR over cells: items of cell c in [start[c], start[c+1])
  std::vector<std::uint32_t> cell_items_;
  double x0_ = 0, y0_ = 0, cell_ = 2;
  int nx_ = 0, ny_ = 0;
  bool has_height_ = false;  // some sample is off z = 0: only then does a query's z matter
};

}  // namespace e2e::map
