// check_document: the consistency rules that XML syntax cannot express.
#include <cmath>
#include <sstream>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

#include "core/base/error.hpp"
#include "core/map/odr_lookup.hpp"
#include "core/map/opendrive_loader.hpp"

namespace e2e::map {
namespace {

std::string num(double v) {
  std::ostringstream out;
  out.precision(10);
  out << v;
  return out.str();
}

std::string q(const std::string& s) {
  std::string out(1, '"');
  out.append(s, 0, 40);
  out.push_back('"');
  return out;
}

constexpr double kProfileEndToleranceM = 0.01;

class Checker {
 public:
  // Without `tolerated`, the faults that other loaders read past are errors as any other.
  Checker(const odr::Document& doc, const std::string& source,
          std::vector<ToleratedFault>* tolerated)
      : doc_(doc), source_(source), tolerated_(tolerated) {}

  void run() {
    index_ids();
    double lane_metres = 0, road_metres = 0;
    for (const odr::Road& road : doc_.roads) {
      lane_metres += check_road(road);
      road_metres += road.length;
    }
    if (road_metres > kMaxTotalRoadLengthM)
      bad(0, "the network is too large: " + num(road_metres) + " m of roads (at most " +
                 num(kMaxTotalRoadLengthM) + ")");
    if (lane_metres > kMaxTotalLaneLengthM)
      bad(0, "the network is too large: " + num(lane_metres) + " m of lanes (at most " +
                 num(kMaxTotalLaneLengthM) + ")");
    for (std::size_t r = 0; r < doc_.roads.size(); ++r) check_links(r);
    for (std::size_t j = 0; j < doc_.junctions.size(); ++j) check_junction(j);
    for (const odr::Road& road : doc_.roads)
      for (const odr::SignalReference& r : road.signal_references)
        if (!signals_.count(r.id))
          bad(r.source_line, "<signalReference> in road " + q(road.id) +
                                 ": attribute 'id' names no signal: " + q(r.id));
    for (const odr::Controller& c : doc_.controllers)
      for (const odr::Control& k : c.controls)
        if (!signals_.count(k.signal_id))
          bad(k.source_line ? k.source_line : c.source_line,
              "<control> of controller " + q(c.id) +
                  ": attribute 'signalId' names no signal: " + q(k.signal_id));
  }

 private:
  std::string located(int line, const std::string& what) const {
    std::string msg = source_;
    if (line > 0) msg.append(":").append(std::to_string(line));
    return msg.append(": ").append(what);
  }

  [[noreturn]] void bad(int line, const std::string& what) const {
    fail(ErrorCode::kFormat, located(line, what));
  }

  // A fault other loaders read past: kept for repair_document when asked to, else an error.
  void tolerate(ToleratedFault fault, int line, const std::string& what) const {
    if (!tolerated_) bad(line, what);
    fault.message = located(line, what);
    tolerated_->push_back(std::move(fault));
  }

  // Ids repeated among one road's signals (or objects): the first keeps the id. Signal ids must
  // also be unique across roads, since references and controllers name signals by id alone.
  template <typename Item>
  void index_own_ids(std::size_t road, const std::vector<Item>& items, ToleratedFault::Kind kind,
                     const char* element, std::unordered_set<std::string>* across_roads) {
    std::unordered_map<std::string_view, int> first_line;
    const odr::Road& r = doc_.roads[road];
    for (std::size_t k = 0; k < items.size(); ++k) {
      const Item& item = items[k];
      auto [first, fresh] = first_line.emplace(item.id, item.source_line);
      if (!fresh) {
        ToleratedFault f;
        f.kind = kind;
        f.road = road;
        f.index = k;
        const std::string earlier = first->second > 0
                                        ? "that of the " + std::string(element) + " at line " +
                                              std::to_string(first->second)
                                        : "an earlier " + std::string(element) + "'s";
        tolerate(std::move(f), item.source_line,
                 "<" + std::string(element) + "> of road " + q(r.id) + ": attribute 'id' repeats " +
                     earlier + " on the same road: " + q(item.id));
        continue;
      }
      if (across_roads && !across_roads->insert(item.id).second)
        bad(item.source_line, "<" + std::string(element) + "> attribute 'id' repeats an earlier " +
                                  element + "'s: " + q(item.id));
    }
  }

  void index_ids() {
    for (std::size_t i = 0; i < doc_.roads.size(); ++i) {
      const odr::Road& r = doc_.roads[i];
      if (!roads_.emplace(r.id, &r).second)
        bad(r.source_line, "<road> attribute 'id' repeats an earlier road's: " + q(r.id));
      index_own_ids(i, r.signals, ToleratedFault::Kind::kRepeatedSignal, "signal", &signals_);
      index_own_ids(i, r.objects, ToleratedFault::Kind::kRepeatedObject, "object", nullptr);
    }
    for (const odr::Junction& j : doc_.junctions)
      if (!junctions_.emplace(j.id, &j).second)
        bad(j.source_line, "<junction> attribute 'id' repeats an earlier junction's: " + q(j.id));
    for (const odr::Controller& c : doc_.controllers)
      if (!controllers_.insert(c.id).second)
        bad(c.source_line,
            "<controller> attribute 'id' repeats an earlier controller's: " + q(c.id));
  }

  void check_geometry(const odr::Road& road, const odr::Geometry& g, const odr::Geometry* prev) {
    const int line = g.source_line ? g.source_line : road.source_line;
    const std::string where = "<geometry> of road " + q(road.id);
    if (!(g.length > 0))
      bad(line, where + ": attribute 'length' must be positive: " + num(g.length));
    if (g.s < 0) bad(line, where + ": attribute 's' must not be negative: " + num(g.s));
    if (prev && !(g.s > prev->s))
      bad(line,
          where + ": attribute 's' does not increase: " + num(g.s) + " after " + num(prev->s));
    if (g.s >= road.length)
      bad(line, where + ": attribute 's' = " + num(g.s) + " lies beyond the road's length " +
                    num(road.length));
    // Files round lengths, so a record may overshoot the road's end a little, but not by much.
    if (g.s + g.length > road.length * 1.01 + 1)
      bad(line, where + ": attribute 'length' = " + num(g.length) +
                    " runs past the road's end at " + num(road.length));
    if (std::abs(g.x) > kMaxCoordinateM || std::abs(g.y) > kMaxCoordinateM)
      bad(line, where + ": position out of range (|x|, |y| at most " + num(kMaxCoordinateM) + ")");
    const double k =
        std::max({std::abs(g.curvature), std::abs(g.curv_start), std::abs(g.curv_end)});
    if (k > kMaxCurvature)
      bad(line, where + ": curvature " + num(k) + " is beyond " + num(kMaxCurvature) + " 1/m");
    if (g.kind == odr::GeometryKind::kPoly3 || g.kind == odr::GeometryKind::kParamPoly3) {
      const odr::Poly3* polys[] = {&g.poly3, &g.u, &g.v};
      for (const odr::Poly3* p : polys)
        for (double c : {p->a, p->b, p->c, p->d})
          if (std::abs(c) > kMaxCoordinateM)
            bad(line, where + ": polynomial coefficient out of range: " + num(c));
    }
  }

  void check_side(const odr::Road& road, const odr::LaneSection& sec,
                  const std::vector<odr::Lane>& side, int sign) {
    for (std::size_t i = 0; i < side.size(); ++i) {
      const odr::Lane& lane = side[i];
      const int line = lane.source_line ? lane.source_line : sec.source_line;
      const int expected = sign * static_cast<int>(i + 1);
      if (lane.id != expected)
        bad(line, "<lane> attribute 'id' = " + std::to_string(lane.id) + " in road " + q(road.id) +
                      ": lanes on the " + (sign > 0 ? "left" : "right") + " must be numbered " +
                      (sign > 0 ? "1, 2, ..." : "-1, -2, ...") + " (expected " +
                      std::to_string(expected) + ")");
      if (lane.widths.empty())
        bad(line,
            "<lane> " + std::to_string(lane.id) + " of road " + q(road.id) + " has no <width>");
      for (std::size_t w = 0; w < lane.widths.size(); ++w) {
        const double so = lane.widths[w].s_offset;
        if (so < 0 || (w > 0 && so < lane.widths[w - 1].s_offset))
          bad(line, "<width> of lane " + std::to_string(lane.id) + " of road " + q(road.id) +
                        ": attribute 'sOffset' is negative or decreasing: " + num(so));
      }
      check_marks(road, lane, line);
    }
  }

  void check_marks(const odr::Road& road, const odr::Lane& lane, int line) const {
    for (std::size_t m = 0; m < lane.marks.size(); ++m) {
      const double so = lane.marks[m].s_offset;
      if (so < 0 || (m > 0 && so < lane.marks[m - 1].s_offset))
        bad(line, "<roadMark> of lane " + std::to_string(lane.id) + " of road " + q(road.id) +
                      ": attribute 'sOffset' is negative or decreasing: " + num(so));
      if (!(lane.marks[m].width >= 0) || lane.marks[m].width > 10)
        bad(line, "<roadMark> of lane " + std::to_string(lane.id) + " of road " + q(road.id) +
                      ": attribute 'width' out of range: " + num(lane.marks[m].width));
    }
  }

  // Height and roll records: in s order, within the road, and of a size a road can have (the
  // parser has already refused non-finite numbers).
  void check_profile(const odr::Road& road, const std::vector<odr::ProfileRecord>& records,
                     const char* element, double max_start_value) const {
    for (std::size_t i = 0; i < records.size(); ++i) {
      const odr::ProfileRecord& r = records[i];
      const int line = r.source_line ? r.source_line : road.source_line;
      const std::string where = std::string("<") + element + "> of road " + q(road.id);
      // A record a rounding error past the end is never in force and harmless: only one that
      // lies clearly outside the road is a fault.
      if (r.s < 0 || r.s > road.length + kProfileEndToleranceM)
        bad(line, where + ": attribute 's' = " + num(r.s) + " lies outside the road [0, " +
                      num(road.length) + "]");
      if (i > 0 && r.s < records[i - 1].s)
        bad(line,
            where + ": attribute 's' decreases: " + num(r.s) + " after " + num(records[i - 1].s));
      if (std::abs(r.poly.a) > max_start_value)
        bad(line,
            where + ": attribute 'a' = " + num(r.poly.a) + " is beyond " + num(max_start_value));
    }
  }

  // Returns the lane-metres the road contributes.
  double check_road(const odr::Road& road) {
    const int line = road.source_line;
    const std::string where = "<road> " + q(road.id);
    if (!(road.length > 0))
      bad(line, where + ": attribute 'length' must be positive: " + num(road.length));
    if (road.length > kMaxRoadLengthM)
      bad(line, where + ": attribute 'length' = " + num(road.length) + " is beyond " +
                    num(kMaxRoadLengthM) + " m");
    if (road.junction != "-1" && !junctions_.count(road.junction))
      bad(line, where + ": attribute 'junction' names no junction: " + q(road.junction));
    if (road.plan_view.empty()) bad(line, where + " has no <geometry> in its <planView>");
    for (std::size_t i = 0; i < road.plan_view.size(); ++i)
      check_geometry(road, road.plan_view[i], i ? &road.plan_view[i - 1] : nullptr);
    for (std::size_t i = 1; i < road.lane_offsets.size(); ++i)
      if (road.lane_offsets[i].s < road.lane_offsets[i - 1].s)
        bad(line, "<laneOffset> of road " + q(road.id) +
                      ": attribute 's' decreases: " + num(road.lane_offsets[i].s));
    check_profile(road, road.elevation, "elevation", kMaxElevationM);
    check_profile(road, road.superelevation, "superelevation", kMaxSuperelevationRad);
    for (std::size_t i = 1; i < road.types.size(); ++i)
      if (road.types[i].s < road.types[i - 1].s)
        bad(line,
            "<type> of road " + q(road.id) + ": attribute 's' decreases: " + num(road.types[i].s));
    if (road.sections.empty()) bad(line, where + " has no <laneSection>");
    double lane_metres = 0;
    for (std::size_t k = 0; k < road.sections.size(); ++k) {
      const odr::LaneSection& sec = road.sections[k];
      const int sl = sec.source_line ? sec.source_line : line;
      if (sec.s < 0) bad(sl, "<laneSection> of road " + q(road.id) + ": attribute 's' is negative");
      if (k > 0 && !(sec.s > road.sections[k - 1].s))
        bad(sl, "<laneSection> of road " + q(road.id) + ": attribute 's' does not increase: " +
                    num(sec.s) + " after " + num(road.sections[k - 1].s));
      if (sec.s >= road.length)
        bad(sl, "<laneSection> of road " + q(road.id) + ": attribute 's' = " + num(sec.s) +
                    " lies beyond the road's length " + num(road.length));
      if (sec.center.id != 0)
        bad(sec.center.source_line ? sec.center.source_line : sl,
            "<lane> in <center> of road " + q(road.id) + " must have id 0");
      check_marks(road, sec.center, sl);
      check_side(road, sec, sec.left, +1);
      check_side(road, sec, sec.right, -1);
      lane_metres +=
          (section_end(road, k) - sec.s) * static_cast<double>(sec.left.size() + sec.right.size());
    }
    return lane_metres;
  }

  const odr::Road* road_named(const odr::Link& link, int line, const std::string& what) const {
    auto it = roads_.find(link.id);
    if (it == roads_.end()) bad(line, what + " attribute 'elementId' names no road: " + q(link.id));
    return it->second;
  }

  static const odr::LaneSection& contact_section(const odr::Road& road, odr::ContactPoint c) {
    return c == odr::ContactPoint::kEnd ? road.sections.back() : road.sections.front();
  }

  // The <predecessor> (pred) or <successor> of lane `lane` of section `section` of road `road`
  // must name a lane of `target`, a section of `target_road`.
  void check_lane_link(std::size_t road, std::size_t section, const odr::Lane& lane, bool pred,
                       const odr::LaneSection& target, int line, const std::string& what,
                       const std::string& target_road) const {
    const int lane_id = pred ? lane.predecessor : lane.successor;
    if (lane_id != 0 && find_odr_lane(target, lane_id)) return;
    ToleratedFault f;
    f.kind = ToleratedFault::Kind::kLaneLink;
    f.road = road;
    f.section = section;
    f.lane = lane.id;
    f.predecessor = pred;
    tolerate(std::move(f), line,
             what + " names lane " + std::to_string(lane_id) + ", which road " + q(target_road) +
                 " does not have there");
  }

  void check_links(std::size_t r) const {
    const odr::Road& road = doc_.roads[r];
    const odr::Link* links[] = {&road.predecessor, &road.successor};
    for (const odr::Link* link : links) {
      if (!link->present) continue;
      const bool pred = link == &road.predecessor;
      const int line = link->source_line ? link->source_line : road.source_line;
      const std::string what =
          std::string("<") + (pred ? "predecessor" : "successor") + "> of road " + q(road.id);
      if (link->type == odr::ElementType::kJunction) {
        if (!junctions_.count(link->id))
          bad(line, what + " attribute 'elementId' names no junction: " + q(link->id));
        continue;
      }
      const odr::Road* other = road_named(*link, line, what);
      const std::size_t k = pred ? 0 : road.sections.size() - 1;
      const odr::LaneSection& theirs = contact_section(*other, link->contact);
      for (const auto* side : {&road.sections[k].left, &road.sections[k].right})
        for (const odr::Lane& lane : *side) {
          const bool has = pred ? lane.has_predecessor : lane.has_successor;
          if (has)
            check_lane_link(r, k, lane, pred, theirs, lane.source_line ? lane.source_line : line,
                            "<lane> " + std::to_string(lane.id) + " of road " + q(road.id) +
                                ": its <" + (pred ? "predecessor" : "successor") + ">",
                            other->id);
        }
    }
    for (std::size_t k = 0; k < road.sections.size(); ++k)
      for (const auto* side : {&road.sections[k].left, &road.sections[k].right})
        for (const odr::Lane& lane : *side) {
          const std::string what = "<lane> " + std::to_string(lane.id) + " of road " + q(road.id);
          if (k > 0 && lane.has_predecessor)
            check_lane_link(r, k, lane, true, road.sections[k - 1], lane.source_line,
                            what + ": its <predecessor> in the previous section", road.id);
          if (k + 1 < road.sections.size() && lane.has_successor)
            check_lane_link(r, k, lane, false, road.sections[k + 1], lane.source_line,
                            what + ": its <successor> in the next section", road.id);
        }
  }

  void check_junction(std::size_t junction) const {
    const odr::Junction& j = doc_.junctions[junction];
    for (std::size_t ci = 0; ci < j.connections.size(); ++ci) {
      const odr::Connection& c = j.connections[ci];
      const int line = c.source_line ? c.source_line : j.source_line;
      const std::string what = "<connection> " + q(c.id) + " of junction " + q(j.id);
      auto in = roads_.find(c.incoming_road);
      if (in == roads_.end())
        bad(line, what + ": attribute 'incomingRoad' names no road: " + q(c.incoming_road));
      auto conn = roads_.find(c.connecting_road);
      if (conn == roads_.end())
        bad(line, what + ": attribute 'connectingRoad' names no road: " + q(c.connecting_road));
      const odr::Road& incoming = *in->second;
      const odr::LaneSection& to_sec = contact_section(*conn->second, c.contact);
      for (std::size_t li = 0; li < c.lane_links.size(); ++li) {
        const odr::LaneLink& l = c.lane_links[li];
        const int ll = l.source_line ? l.source_line : line;
        ToleratedFault f;
        f.kind = ToleratedFault::Kind::kJunctionLaneLink;
        f.junction = junction;
        f.connection = ci;
        f.index = li;
        const bool at_start = incoming.predecessor.present && incoming.predecessor.id == j.id &&
                              incoming.predecessor.type == odr::ElementType::kJunction;
        const bool at_end = incoming.successor.present && incoming.successor.id == j.id &&
                            incoming.successor.type == odr::ElementType::kJunction;
        const bool in_first = find_odr_lane(incoming.sections.front(), l.from) != nullptr;
        const bool in_last = find_odr_lane(incoming.sections.back(), l.from) != nullptr;
        const bool found = l.from != 0 && ((at_start && in_first) || (at_end && in_last) ||
                                           (!at_start && !at_end && (in_first || in_last)));
        if (!found)
          tolerate(f, ll,
                   "<laneLink> of " + what + ": attribute 'from' names lane " +
                       std::to_string(l.from) + ", which road " + q(incoming.id) +
                       " does not have at the junction");
        if (l.to == 0 || !find_odr_lane(to_sec, l.to))
          tolerate(f, ll,
                   "<laneLink> of " + what + ": attribute 'to' names lane " + std::to_string(l.to) +
                       ", which road " + q(conn->second->id) +
                       " does not have at its contact point");
      }
    }
    for (const odr::JunctionController& c : j.controllers)
      if (!controllers_.count(c.id))
        bad(c.source_line ? c.source_line : j.source_line,
            "<controller> in junction " + q(j.id) +
                ": attribute 'id' names no controller: " + q(c.id));
  }

  const odr::Document& doc_;
  const std::string& source_;
  std::vector<ToleratedFault>* tolerated_;
  std::unordered_map<std::string, const odr::Road*> roads_;
  std::unordered_map<std::string, const odr::Junction*> junctions_;
  std::unordered_set<std::string> signals_, controllers_;
};

}  // namespace

void check_document(const odr::Document& doc, const std::string& source_name,
                    std::vector<ToleratedFault>* tolerated) {
  Checker(doc, source_name, tolerated).run();
}

}  // namespace e2e::map
