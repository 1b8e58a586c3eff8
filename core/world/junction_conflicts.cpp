#include "core/world/junction_conflicts.hpp"

#include <algorithm>
#include <cmath>

namespace e2e::world {

namespace {

// Two car widths and a little: closer than this, two cars side by side would touch.
constexpr double kClearanceM = 2.2;

double segment_distance(const map::Point2& a, const map::Point2& b, const map::Point2& p) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double u = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  u = std::clamp(u, 0.0, 1.0);
  return std::hypot(a.x + u * dx - p.x, a.y + u * dy - p.y);
}

// Closest approach of two centre lines, sampled at their points against the other's segments.
double min_distance(const map::Lane& a, const map::Lane& b) {
  double best = 1e300;
  for (int pass = 0; pass < 2; ++pass) {
    const map::Lane& p = pass == 0 ? a : b;
    const map::Lane& q = pass == 0 ? b : a;
    for (const map::LanePoint& s : p.samples) {
      for (std::size_t i = 0; i + 1 < q.samples.size(); ++i) {
        best = std::min(best,
                        segment_distance(q.samples[i].center, q.samples[i + 1].center, s.center));
      }
    }
  }
  return best;
}

bool shares(const std::vector<map::LaneId>& a, const std::vector<map::LaneId>& b) {
  for (map::LaneId x : a) {
    if (std::find(b.begin(), b.end(), x) != b.end()) return true;
  }
  return false;
}

}  // namespace

JunctionConflicts::JunctionConflicts(const map::RoadNetwork& network)
    : conflicts_(network.lanes().size()), entry_(network.lanes().size(), map::kNoLane) {
  const auto& lanes = network.lanes();
  for (const map::Lane& lane : lanes) {
    if (lane.junction < 0 || !lane.drivable) continue;
    map::LaneId at = lane.id;
    for (int guard = 0; guard < 16 && at != map::kNoLane; ++guard) {
      const map::Lane& l = lanes[at];
      if (l.junction < 0) break;
      at = l.predecessors.empty() ? map::kNoLane : l.predecessors.front();
    }
    entry_[lane.id] = at;
  }
  for (const map::JunctionInfo& j : network.junctions()) {
    for (std::size_t i = 0; i < j.lanes.size(); ++i) {
      for (std::size_t k = i + 1; k < j.lanes.size(); ++k) {
        const map::Lane& a = lanes[j.lanes[i]];
        const map::Lane& b = lanes[j.lanes[k]];
        if (entry_[a.id] != map::kNoLane && entry_[a.id] == entry_[b.id]) continue;
        if (shares(a.successors, {b.id}) || shares(b.successors, {a.id})) continue;
        const bool merge = shares(a.successors, b.successors);
        if (merge || min_distance(a, b) < kClearanceM) {
          conflicts_[a.id].push_back(b.id);
          conflicts_[b.id].push_back(a.id);
        }
      }
    }
  }
}

bool JunctionConflicts::conflict(map::LaneId a, map::LaneId b) const {
  const auto& c = conflicts_[a];
  return std::find(c.begin(), c.end(), b) != c.end();
}

}  // namespace e2e::world
