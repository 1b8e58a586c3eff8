// build_traffic_lights: which incoming lanes each traffic light stops, where their stop lines are,
// and how the lights of a junction group into phases (rule in road_network.hpp).
#include <algorithm>
#include <map>
#include <unordered_map>

#include "core/map/lane_cross_section.hpp"
#include "core/map/road_network_data.hpp"

namespace e2e::map {
namespace {

// A light on an incoming road may stand some way before the lane that enters the junction.
constexpr double kLookAheadM = 200;

struct Placement {
  int road;
  double s;
  char orientation;
  const std::vector<odr::LaneValidity>* validity;
};

bool restricts(const std::vector<odr::LaneValidity>& validity) {
  return std::any_of(validity.begin(), validity.end(),
                     [](const odr::LaneValidity& v) { return v.from_lane != 0 || v.to_lane != 0; });
}

bool selects(const Placement& p, const Lane& lane) {
  if (restricts(*p.validity)) {
    for (const odr::LaneValidity& v : *p.validity)
      if (lane.odr_id >= std::min(v.from_lane, v.to_lane) &&
          lane.odr_id <= std::max(v.from_lane, v.to_lane))
        return true;
    return false;
  }
  if (p.orientation == '+') return lane.forward;
  if (p.orientation == '-') return !lane.forward;
  return true;
}

class LightMapper {
 public:
  explicit LightMapper(RoadNetwork::Data& d) : d_(d) {}

  void run() {
    collect_lights();
    std::vector<std::vector<Placement>> placements(d_.lights.size());
    for (std::size_t r = 0; r < d_.doc.roads.size(); ++r)
      for (const odr::SignalReference& ref : d_.doc.roads[r].signal_references) {
        auto it = light_by_id_.find(ref.id);
        if (it != light_by_id_.end())
          placements[it->second].push_back(
              {static_cast<int>(r), ref.s, ref.orientation, &ref.validity});
      }
    for (std::size_t i = 0; i < d_.lights.size(); ++i) {
      TrafficLight& light = d_.lights[i];
      if (placements[i].empty())
        placements[i].push_back(
            {light.road, light.s, signal_of_[i]->orientation, &signal_of_[i]->validity});
      for (const Placement& p : placements[i]) govern(light, p);
      for (LaneId id : light.incoming) {
        const LanePoint& exit = d_.lanes[static_cast<std::size_t>(id)].samples.back();
        light.stop_lines.push_back({id, exit.left, exit.right, exit.center, exit.heading});
      }
    }
    assign_junctions();
    build_phases();
  }

 private:
  void collect_lights() {
    for (std::size_t r = 0; r < d_.doc.roads.size(); ++r)
      for (const odr::Signal& s : d_.doc.roads[r].signals) {
        if (!s.dynamic || s.type != "1000001") continue;
        TrafficLight light;
        light.id = s.id;
        light.road = static_cast<int>(r);
        light.s = s.s;
        light.t = s.t;
        const RefPoint ref = d_.ref_lines[r].at(s.s);
        light.position = offset_point(ref, s.t);
        light.heading = ref.hdg + s.h_offset;
        light.source_line = s.source_line;
        light_by_id_.emplace(s.id, d_.lights.size());
        signal_of_.push_back(&s);
        d_.lights.push_back(light);
      }
  }

  void add_incoming(TrafficLight& light, LaneId id) {
    if (std::find(light.incoming.begin(), light.incoming.end(), id) == light.incoming.end())
      light.incoming.push_back(id);
  }

  bool enters_junction(const Lane& lane) const {
    return std::any_of(lane.successors.begin(), lane.successors.end(), [&](LaneId n) {
      const Lane& next = d_.lanes[static_cast<std::size_t>(n)];
      return next.drivable && next.junction >= 0;
    });
  }

  void govern(TrafficLight& light, const Placement& p) {
    const SectionLanes& sl =
        d_.sections[static_cast<std::size_t>(p.road)][section_of(d_, p.road, p.s)];
    for (LaneId id = sl.base; id < sl.base + sl.left + sl.right; ++id) {
      const Lane& lane = d_.lanes[static_cast<std::size_t>(id)];
      if (!lane.drivable || !selects(p, lane)) continue;
      if (lane.junction >= 0)
        govern_from_inside(light, lane);
      else
        govern_from_outside(light, lane);
    }
  }

  // The lanes that lead into this junction lane from outside, through any chain of lanes of
  // the same junction.
  void govern_from_inside(TrafficLight& light, const Lane& start) {
    std::vector<LaneId> stack{start.id}, seen{start.id};
    while (!stack.empty()) {
      const Lane& lane = d_.lanes[static_cast<std::size_t>(stack.back())];
      stack.pop_back();
      for (LaneId p : lane.predecessors) {
        const Lane& prev = d_.lanes[static_cast<std::size_t>(p)];
        if (!prev.drivable || std::find(seen.begin(), seen.end(), p) != seen.end()) continue;
        seen.push_back(p);
        if (prev.junction < 0)
          add_incoming(light, p);
        else if (prev.junction == start.junction)
          stack.push_back(p);
      }
    }
  }

  // The lanes downstream (within kLookAheadM, outside junctions) that enter a junction.
  void govern_from_outside(TrafficLight& light, const Lane& start) {
    std::vector<std::pair<LaneId, double>> stack{{start.id, 0.0}};
    std::vector<LaneId> seen{start.id};
    while (!stack.empty()) {
      auto [id, before] = stack.back();
      stack.pop_back();
      const Lane& lane = d_.lanes[static_cast<std::size_t>(id)];
      if (enters_junction(lane)) {
        add_incoming(light, id);
        continue;
      }
      if (before + lane.length > kLookAheadM) continue;
      for (LaneId n : lane.successors) {
        const Lane& next = d_.lanes[static_cast<std::size_t>(n)];
        if (!next.drivable || next.junction >= 0) continue;
        if (std::find(seen.begin(), seen.end(), n) != seen.end()) continue;
        seen.push_back(n);
        stack.emplace_back(n, before + lane.length);
      }
    }
  }

  void assign_junctions() {
    std::unordered_map<std::string_view, std::string_view> controller_of_signal;
    for (const odr::Controller& c : d_.doc.controllers)
      for (const odr::Control& k : c.controls) controller_of_signal.emplace(k.signal_id, c.id);
    std::unordered_map<std::string_view, int> junction_of_controller;
    for (std::size_t j = 0; j < d_.doc.junctions.size(); ++j)
      for (const odr::JunctionController& c : d_.doc.junctions[j].controllers)
        junction_of_controller.emplace(c.id, static_cast<int>(j));
    for (std::size_t i = 0; i < d_.lights.size(); ++i) {
      TrafficLight& light = d_.lights[i];
      auto c = controller_of_signal.find(light.id);
      if (c != controller_of_signal.end()) {
        light.controller = c->second;
        auto j = junction_of_controller.find(c->second);
        if (j != junction_of_controller.end()) light.junction = j->second;
      }
      if (light.junction < 0) light.junction = junction_entered(light);
      if (light.junction >= 0)
        d_.junctions[static_cast<std::size_t>(light.junction)].lights.push_back(
            static_cast<int>(i));
    }
  }

  // The junction most of the light's incoming lanes enter.
  int junction_entered(const TrafficLight& light) const {
    std::map<int, int> votes;
    for (LaneId id : light.incoming)
      for (LaneId n : d_.lanes[static_cast<std::size_t>(id)].successors) {
        const int j = d_.lanes[static_cast<std::size_t>(n)].junction;
        if (j >= 0) ++votes[j];
      }
    int best = -1, best_votes = 0;
    for (auto [j, v] : votes)
      if (v > best_votes) best = j, best_votes = v;
    return best;
  }

  void build_phases() {
    std::unordered_map<std::string_view, std::uint32_t> top_sequence;
    for (const odr::Controller& c : d_.doc.controllers) top_sequence.emplace(c.id, c.sequence);
    for (std::size_t j = 0; j < d_.junctions.size(); ++j) {
      JunctionInfo& info = d_.junctions[j];
      std::unordered_map<std::string_view, std::uint32_t> sequence(top_sequence);
      for (const odr::JunctionController& c : d_.doc.junctions[j].controllers)
        sequence[c.id] = c.sequence;
      // Controlled lights grouped by controller in sequence order, then the others one by one.
      std::vector<std::pair<std::pair<std::uint32_t, std::string_view>, std::vector<int>>> groups;
      std::vector<std::vector<int>> singles;
      for (int li : info.lights) {
        const TrafficLight& light = d_.lights[static_cast<std::size_t>(li)];
        if (light.controller.empty()) {
          singles.push_back({li});
          continue;
        }
        const std::pair<std::uint32_t, std::string_view> key{sequence[light.controller],
                                                             light.controller};
        auto it = std::find_if(groups.begin(), groups.end(),
                               [&](const auto& g) { return g.first == key; });
        if (it == groups.end())
          groups.push_back({key, {li}});
        else
          it->second.push_back(li);
      }
      std::stable_sort(groups.begin(), groups.end(),
                       [](const auto& a, const auto& b) { return a.first < b.first; });
      for (auto& g : groups) info.phases.push_back(std::move(g.second));
      for (auto& s : singles) info.phases.push_back(std::move(s));
    }
  }

  RoadNetwork::Data& d_;
  std::unordered_map<std::string_view, std::size_t> light_by_id_;
  std::vector<const odr::Signal*> signal_of_;
};

}  // namespace

void build_traffic_lights(RoadNetwork::Data& d) {
  LightMapper(d).run();
}

}  // namespace e2e::map
