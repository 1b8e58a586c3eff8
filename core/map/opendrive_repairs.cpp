// repair_document: mends the faults that other loaders read past, as they read them. A dangling
// lane link leads to no lane, so dropping it loses no route; of signals or objects sharing an id
// on one road, libOpenDRIVE keeps the first (and warns), and so do we.
#include "core/map/opendrive_repairs.hpp"

#include <algorithm>
#include <functional>
#include <string_view>
#include <unordered_map>
#include <utility>

#include "core/base/error.hpp"
#include "core/map/odr_lookup.hpp"

namespace e2e::map {
namespace {

const char* action_of(ToleratedFault::Kind kind) {
  switch (kind) {
    case ToleratedFault::Kind::kLaneLink:
    case ToleratedFault::Kind::kJunctionLaneLink:
      return "the link is dropped";
    case ToleratedFault::Kind::kRepeatedSignal:
      return "this signal is dropped, the first one with the id is kept";
    case ToleratedFault::Kind::kRepeatedObject:
      return "this object is dropped, the first one with the id is kept";
  }
  return "";
}

// A warning is one line, also where an id in it holds a line break (written as &#10; in the file).
std::string one_line(std::string text) {
  std::replace_if(
      text.begin(), text.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
  return text;
}

void drop_lane_link(odr::Document& doc, const ToleratedFault& f) {
  odr::LaneSection& sec = doc.roads[f.road].sections[f.section];
  for (odr::Lane& lane : f.lane > 0 ? sec.left : sec.right) {
    if (lane.id != f.lane) continue;
    if (f.predecessor) {
      lane.has_predecessor = false;
      lane.predecessor = 0;
    } else {
      lane.has_successor = false;
      lane.successor = 0;
    }
  }
}

// Erases the listed elements of each list, from the back so that earlier indices stay valid; a
// <laneLink> whose two ends both dangle is listed twice and erased once.
template <typename T>
void erase_listed(std::vector<std::pair<std::vector<T>*, std::size_t>> listed) {
  std::sort(listed.begin(), listed.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? std::less<>{}(a.first, b.first) : a.second > b.second;
  });
  listed.erase(std::unique(listed.begin(), listed.end()), listed.end());
  for (const auto& [list, index] : listed)
    list->erase(list->begin() + static_cast<std::ptrdiff_t>(index));
}

// Whether any lane link still joins a driving lane to another lane: a lane <predecessor> or
// <successor> of a driving lane, or a junction <laneLink> into a driving lane.
bool keeps_a_driving_lane_link(const odr::Document& doc) {
  std::unordered_map<std::string_view, const odr::Road*> roads;
  for (const odr::Road& road : doc.roads) {
    roads.emplace(road.id, &road);
    for (const odr::LaneSection& sec : road.sections)
      for (const auto* side : {&sec.left, &sec.right})
        for (const odr::Lane& lane : *side)
          if (is_drivable(lane.type) && (lane.has_predecessor || lane.has_successor)) return true;
  }
  for (const odr::Junction& j : doc.junctions)
    for (const odr::Connection& c : j.connections) {
      auto it = roads.find(c.connecting_road);
      if (it == roads.end() || it->second->sections.empty()) continue;
      const odr::Road& road = *it->second;
      const odr::LaneSection& sec =
          c.contact == odr::ContactPoint::kEnd ? road.sections.back() : road.sections.front();
      for (const odr::LaneLink& l : c.lane_links) {
        const odr::Lane* lane = find_odr_lane(sec, l.to);
        if (lane && is_drivable(lane->type)) return true;
      }
    }
  return false;
}

}  // namespace

std::vector<std::string> repair_document(odr::Document& doc,
                                         const std::vector<ToleratedFault>& faults,
                                         const std::string& source_name) {
  std::vector<std::string> warnings;
  std::vector<std::pair<std::vector<odr::LaneLink>*, std::size_t>> lane_links;
  std::vector<std::pair<std::vector<odr::Signal>*, std::size_t>> signals;
  std::vector<std::pair<std::vector<odr::Object>*, std::size_t>> objects;
  std::size_t dropped_links = 0;
  const ToleratedFault* first_link = nullptr;
  auto count_link = [&](const ToleratedFault& f) {
    if (!first_link) first_link = &f;
    ++dropped_links;
  };
  for (const ToleratedFault& f : faults) {
    warnings.push_back(one_line(f.message + "; " + action_of(f.kind)));
    switch (f.kind) {
      case ToleratedFault::Kind::kLaneLink:
        drop_lane_link(doc, f);
        count_link(f);
        break;
      case ToleratedFault::Kind::kJunctionLaneLink:
        lane_links.emplace_back(&doc.junctions[f.junction].connections[f.connection].lane_links,
                                f.index);
        count_link(f);
        break;
      case ToleratedFault::Kind::kRepeatedSignal:
        signals.emplace_back(&doc.roads[f.road].signals, f.index);
        break;
      case ToleratedFault::Kind::kRepeatedObject:
        objects.emplace_back(&doc.roads[f.road].objects, f.index);
        break;
    }
  }
  erase_listed(std::move(lane_links));
  erase_listed(std::move(signals));
  erase_listed(std::move(objects));
  if (first_link && !keeps_a_driving_lane_link(doc))
    fail(ErrorCode::kFormat,
         source_name + ": nothing is drivable: every lane link of the driving lanes names a lane " +
             "that does not exist (" + std::to_string(dropped_links) +
             " such links, the first: " + first_link->message + ")");
  return warnings;
}

}  // namespace e2e::map
