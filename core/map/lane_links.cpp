// link_lanes: the directed edges of the lane graph. Every OpenDRIVE link (lane links between
// sections, road links, junction connections with their lane links) says that two lane ends
// touch; the touch becomes an edge when one end is the exit of its lane and the other the entry
// of its lane, which orients the graph by driving direction whichever way the roads run.
#include <algorithm>
#include <cmath>
#include <utility>

#include "core/map/road_network_data.hpp"

namespace e2e::map {
namespace {

struct LaneEnd {
  LaneId lane = kNoLane;
  bool at_s_end = false;
};

class Linker {
 public:
  explicit Linker(RoadNetwork::Data& d) : d_(d) {}

  void run() {
    for (std::size_t r = 0; r < d_.doc.roads.size(); ++r) {
      link_sections(r);
      link_road(r, d_.doc.roads[r].predecessor, false);
      link_road(r, d_.doc.roads[r].successor, true);
    }
    for (const odr::Junction& j : d_.doc.junctions)
      for (const odr::Connection& c : j.connections) link_connection(j, c);
    std::sort(edges_.begin(), edges_.end());
    edges_.erase(std::unique(edges_.begin(), edges_.end()), edges_.end());
    for (auto [from, to] : edges_) {
      d_.lanes[static_cast<std::size_t>(from)].successors.push_back(to);
      d_.lanes[static_cast<std::size_t>(to)].predecessors.push_back(from);
    }
  }

 private:
  LaneId lane_of(std::size_t road, std::size_t section, int odr_id) const {
    return d_.sections[road][section].find(odr_id);
  }

  void touch(LaneEnd a, LaneEnd b) {
    if (a.lane == kNoLane || b.lane == kNoLane) return;
    const bool a_exit = a.at_s_end == d_.lanes[static_cast<std::size_t>(a.lane)].forward;
    const bool b_exit = b.at_s_end == d_.lanes[static_cast<std::size_t>(b.lane)].forward;
    if (a_exit && !b_exit) edges_.emplace_back(a.lane, b.lane);
    if (!a_exit && b_exit) edges_.emplace_back(b.lane, a.lane);
  }

  void link_sections(std::size_t r) {
    const odr::Road& road = d_.doc.roads[r];
    for (std::size_t k = 0; k + 1 < road.sections.size(); ++k) {
      for (const auto* side : {&road.sections[k].left, &road.sections[k].right})
        for (const odr::Lane& l : *side)
          if (l.has_successor)
            touch({lane_of(r, k, l.id), true}, {lane_of(r, k + 1, l.successor), false});
      for (const auto* side : {&road.sections[k + 1].left, &road.sections[k + 1].right})
        for (const odr::Lane& l : *side)
          if (l.has_predecessor)
            touch({lane_of(r, k, l.predecessor), true}, {lane_of(r, k + 1, l.id), false});
    }
  }

  void link_road(std::size_t r, const odr::Link& link, bool successor) {
    if (!link.present || link.type != odr::ElementType::kRoad) return;
    const odr::Road& road = d_.doc.roads[r];
    const std::size_t other = static_cast<std::size_t>(d_.road_by_id.at(link.id));
    const bool other_end = link.contact == odr::ContactPoint::kEnd;
    const std::size_t other_sec = other_end ? d_.doc.roads[other].sections.size() - 1 : 0;
    const std::size_t sec = successor ? road.sections.size() - 1 : 0;
    for (const auto* side : {&road.sections[sec].left, &road.sections[sec].right})
      for (const odr::Lane& l : *side) {
        if (successor ? !l.has_successor : !l.has_predecessor) continue;
        touch({lane_of(r, sec, l.id), successor},
              {lane_of(other, other_sec, successor ? l.successor : l.predecessor), other_end});
      }
  }

  // Which end of the incoming road touches the junction: the end linked to it, or, when the
  // links do not say (both ends or neither), the end nearer the connecting road's contact point.
  bool incoming_at_end(std::size_t in, std::size_t conn, const odr::Junction& j,
                       odr::ContactPoint contact) const {
    const odr::Road& road = d_.doc.roads[in];
    auto links_here = [&](const odr::Link& l) {
      return l.present && l.type == odr::ElementType::kJunction && l.id == j.id;
    };
    const bool start = links_here(road.predecessor), end = links_here(road.successor);
    if (start != end) return end;
    const odr::Road& c = d_.doc.roads[conn];
    const RefPoint p = d_.ref_lines[conn].at(contact == odr::ContactPoint::kEnd ? c.length : 0);
    const RefPoint a = d_.ref_lines[in].at(0), b = d_.ref_lines[in].at(road.length);
    return std::hypot(b.x - p.x, b.y - p.y) < std::hypot(a.x - p.x, a.y - p.y);
  }

  void link_connection(const odr::Junction& j, const odr::Connection& c) {
    const std::size_t in = static_cast<std::size_t>(d_.road_by_id.at(c.incoming_road));
    const std::size_t conn = static_cast<std::size_t>(d_.road_by_id.at(c.connecting_road));
    const bool in_end = incoming_at_end(in, conn, j, c.contact);
    const std::size_t in_sec = in_end ? d_.doc.roads[in].sections.size() - 1 : 0;
    const bool conn_end = c.contact == odr::ContactPoint::kEnd;
    const std::size_t conn_sec = conn_end ? d_.doc.roads[conn].sections.size() - 1 : 0;
    for (const odr::LaneLink& l : c.lane_links)
      touch({lane_of(in, in_sec, l.from), in_end}, {lane_of(conn, conn_sec, l.to), conn_end});
  }

  RoadNetwork::Data& d_;
  std::vector<std::pair<LaneId, LaneId>> edges_;
};

}  // namespace

void link_lanes(RoadNetwork::Data& d) {
  Linker(d).run();
}

}  // namespace e2e::map
