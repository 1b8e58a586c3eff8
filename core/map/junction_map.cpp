// build_junctions: members, entries and exits of each junction, and its outline (the convex hull
// of everything its lanes cover) for drawing and for the point-in-junction test.
#include <algorithm>

#include "core/map/road_network_data.hpp"

namespace e2e::map {
namespace {

double cross(const Point2& o, const Point2& a, const Point2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Andrew's monotone chain; counter-clockwise, without repeating the first point.
std::vector<Point2> convex_hull(std::vector<Point2> pts) {
  std::sort(pts.begin(), pts.end(), [](const Point2& a, const Point2& b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  });
  if (pts.size() < 3) return pts;
  std::vector<Point2> hull(2 * pts.size());
  std::size_t k = 0;
  for (const Point2& p : pts) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = pts.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);
  return hull;
}

Point2 centroid(const std::vector<Point2>& poly) {
  double a = 0, cx = 0, cy = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Point2& p = poly[i];
    const Point2& q = poly[(i + 1) % poly.size()];
    const double w = p.x * q.y - q.x * p.y;
    a += w;
    cx += (p.x + q.x) * w;
    cy += (p.y + q.y) * w;
  }
  if (std::abs(a) > 1e-12) return {cx / (3 * a), cy / (3 * a)};
  Point2 mean;
  for (const Point2& p : poly) {
    mean.x += p.x / static_cast<double>(poly.size());
    mean.y += p.y / static_cast<double>(poly.size());
  }
  return mean;
}

}  // namespace

void build_junctions(RoadNetwork::Data& d) {
  d.junctions.resize(d.doc.junctions.size());
  std::vector<std::vector<Point2>> points(d.junctions.size());
  for (std::size_t j = 0; j < d.junctions.size(); ++j) d.junctions[j].id = d.doc.junctions[j].id;
  auto add_lane = [&](std::vector<Point2>& pts, const Lane& lane) {
    for (const LanePoint& p : lane.samples) {
      pts.push_back(p.left);
      pts.push_back(p.right);
    }
  };
  for (const Lane& lane : d.lanes) {
    if (lane.junction >= 0) {
      JunctionInfo& info = d.junctions[static_cast<std::size_t>(lane.junction)];
      if (lane.drivable) info.lanes.push_back(lane.id);
      add_lane(points[static_cast<std::size_t>(lane.junction)], lane);
      continue;
    }
    if (!lane.drivable) continue;
    auto enters = [&](const std::vector<LaneId>& next, std::vector<LaneId> JunctionInfo::*list) {
      std::vector<int> seen;
      for (LaneId n : next) {
        const Lane& other = d.lanes[static_cast<std::size_t>(n)];
        if (other.junction < 0 || !other.drivable) continue;
        if (std::find(seen.begin(), seen.end(), other.junction) != seen.end()) continue;
        seen.push_back(other.junction);
        (d.junctions[static_cast<std::size_t>(other.junction)].*list).push_back(lane.id);
      }
    };
    enters(lane.successors, &JunctionInfo::incoming);
    enters(lane.predecessors, &JunctionInfo::outgoing);
  }
  for (std::size_t j = 0; j < d.junctions.size(); ++j) {
    JunctionInfo& info = d.junctions[j];
    std::vector<Point2>& pts = points[j];
    if (pts.empty()) {
      // A junction without connecting roads of its own: outline it by where its roads meet.
      for (LaneId id : info.incoming)
        pts.push_back(d.lanes[static_cast<std::size_t>(id)].samples.back().center);
      for (LaneId id : info.outgoing)
        pts.push_back(d.lanes[static_cast<std::size_t>(id)].samples.front().center);
    }
    info.outline = convex_hull(std::move(pts));
    info.center = centroid(info.outline);
  }
}

int junction_containing(const RoadNetwork::Data& d, double x, double y) {
  const Point2 p{x, y};
  for (std::size_t j = 0; j < d.junctions.size(); ++j) {
    const std::vector<Point2>& poly = d.junctions[j].outline;
    if (poly.size() < 3) continue;
    bool inside = true;
    for (std::size_t i = 0; i < poly.size() && inside; ++i)
      inside = cross(poly[i], poly[(i + 1) % poly.size()], p) >= 0;
    if (inside) return static_cast<int>(j);
  }
  return -1;
}

}  // namespace e2e::map
