#pragma once
// The traffic lights of a town: one controller per junction that gives its phases green in turn,
// each phase green -> yellow -> all red, then the next phase. Defaults follow CARLA's (green 10 s,
// yellow 3 s) with a 1 s all-red clearance between phases.
//
// Phases come from the map (RoadNetwork's phases per junction) when they are complete (every light
// of the junction in exactly one phase) and conflict-free (no two lights of a phase release
// movements that conflict in JunctionConflicts). Otherwise they are derived from the geometry: each
// light joins the first phase none of whose movements conflict with its own (so opposite
// approaches without left turns share a phase, and any crossing movements never do). Lights that
// govern no junction cycle alone. The state is a pure function of time and each junction's offset
// (random from the episode seed), so nothing drifts.
#include <cstdint>
#include <vector>

#include "core/map/road_network.hpp"
#include "core/world/junction_conflicts.hpp"
#include "core/world/light_state.hpp"

namespace e2e::world {

struct LightTiming {
  double green_s = 10.0;
  double yellow_s = 3.0;
  double all_red_s = 1.0;
};

class TrafficLightController {
 public:
  // Error(kInvalidArg) for non-positive green or yellow or a negative all-red time.
  TrafficLightController(const map::RoadNetwork& network, const JunctionConflicts& conflicts,
                         const LightTiming& timing = {});

  // Restarts the clock at 0 with each junction's cycle shifted by a random offset from `seed`.
  void reset(std::uint64_t seed);
  void advance(double dt);

  LightState state(int light) const { return states_[light]; }
  const std::vector<LightState>& states() const { return states_; }
  // The light that stops an incoming lane, -1 if none.
  int light_of_lane(map::LaneId lane) const { return lane_light_[lane]; }
  // Seconds until the light's state changes.
  double time_to_change(int light) const;
  // The phases in use for a junction (light indices), and whether they were derived.
  const std::vector<std::vector<int>>& phases(int junction) const {
    return groups_[junction_group_[junction]].phases;
  }
  bool derived(int junction) const { return groups_[junction_group_[junction]].derived; }
  const LightTiming& timing() const { return timing_; }

 private:
  struct Group {
    std::vector<std::vector<int>> phases;
    double offset = 0;
    bool derived = false;
  };
  void update_states();

  LightTiming timing_;
  std::vector<Group> groups_;
  std::vector<int> junction_group_;  // per junction, -1 if it has no lights
  std::vector<int> light_group_, light_phase_;
  std::vector<int> lane_light_;
  std::vector<LightState> states_;
  double time_ = 0;
};

}  // namespace e2e::world
