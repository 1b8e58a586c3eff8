#include "core/world/traffic_light_controller.hpp"

#include <algorithm>
#include <cmath>

#include "core/base/error.hpp"
#include "core/base/seeded_random.hpp"

namespace e2e::world {

namespace {

// Junction lanes that the incoming lanes of a light lead into.
std::vector<map::LaneId> movements(const map::RoadNetwork& network, int light) {
  std::vector<map::LaneId> out;
  for (map::LaneId in : network.traffic_lights()[light].incoming) {
    for (map::LaneId next : network.lane(in).successors) {
      if (network.lane(next).junction >= 0) out.push_back(next);
    }
  }
  return out;
}

bool lights_conflict(const map::RoadNetwork& network, const JunctionConflicts& conflicts, int a,
                     int b) {
  for (map::LaneId la : movements(network, a)) {
    for (map::LaneId lb : movements(network, b)) {
      if (conflicts.conflict(la, lb)) return true;
    }
  }
  return false;
}

bool phases_valid(const map::RoadNetwork& network, const JunctionConflicts& conflicts,
                  const map::JunctionInfo& j) {
  std::vector<int> seen;
  for (const auto& phase : j.phases) {
    for (std::size_t i = 0; i < phase.size(); ++i) {
      seen.push_back(phase[i]);
      for (std::size_t k = i + 1; k < phase.size(); ++k) {
        if (lights_conflict(network, conflicts, phase[i], phase[k])) return false;
      }
    }
  }
  std::vector<int> lights = j.lights;
  std::sort(seen.begin(), seen.end());
  std::sort(lights.begin(), lights.end());
  return !j.phases.empty() && seen == lights;
}

std::vector<std::vector<int>> derive_phases(const map::RoadNetwork& network,
                                            const JunctionConflicts& conflicts,
                                            const std::vector<int>& lights) {
  std::vector<std::vector<int>> phases;
  for (int light : lights) {
    auto fits = [&](const std::vector<int>& phase) {
      return std::none_of(phase.begin(), phase.end(), [&](int other) {
        return lights_conflict(network, conflicts, light, other);
      });
    };
    auto it = std::find_if(phases.begin(), phases.end(), fits);
    if (it == phases.end()) {
      phases.push_back({light});
    } else {
      it->push_back(light);
    }
  }
  return phases;
}

}  // namespace

TrafficLightController::TrafficLightController(const map::RoadNetwork& network,
                                               const JunctionConflicts& conflicts,
                                               const LightTiming& timing)
    : timing_(timing) {
  require(std::isfinite(timing.green_s) && timing.green_s > 0,
          "light timing: green_s must be positive");
  require(std::isfinite(timing.yellow_s) && timing.yellow_s > 0,
          "light timing: yellow_s must be positive");
  require(std::isfinite(timing.all_red_s) && timing.all_red_s >= 0,
          "light timing: all_red_s must be zero or positive");
  const auto& lights = network.traffic_lights();
  const auto& junctions = network.junctions();
  junction_group_.assign(junctions.size(), -1);
  light_group_.assign(lights.size(), -1);
  light_phase_.assign(lights.size(), -1);
  for (std::size_t j = 0; j < junctions.size(); ++j) {
    if (junctions[j].lights.empty()) continue;
    Group g;
    if (phases_valid(network, conflicts, junctions[j])) {
      g.phases = junctions[j].phases;
    } else {
      g.phases = derive_phases(network, conflicts, junctions[j].lights);
      g.derived = true;
    }
    junction_group_[j] = static_cast<int>(groups_.size());
    groups_.push_back(std::move(g));
  }
  for (std::size_t i = 0; i < lights.size(); ++i) {
    if (lights[i].junction >= 0 && junction_group_[lights[i].junction] >= 0) continue;
    Group g;
    g.phases = {{static_cast<int>(i)}};
    groups_.push_back(std::move(g));
  }
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    for (std::size_t p = 0; p < groups_[g].phases.size(); ++p) {
      for (int light : groups_[g].phases[p]) {
        light_group_[light] = static_cast<int>(g);
        light_phase_[light] = static_cast<int>(p);
      }
    }
  }
  lane_light_.assign(network.lanes().size(), -1);
  for (std::size_t i = 0; i < lights.size(); ++i) {
    for (map::LaneId lane : lights[i].incoming) lane_light_[lane] = static_cast<int>(i);
  }
  states_.assign(lights.size(), LightState::kRed);
  reset(0);
}

void TrafficLightController::reset(std::uint64_t seed) {
  SeededRandom random(seed ^ 0x11647500C0DEull);
  const double slot = timing_.green_s + timing_.yellow_s + timing_.all_red_s;
  for (Group& g : groups_) {
    g.offset = random.uniform(0.0, slot * static_cast<double>(g.phases.size()));
  }
  time_ = 0;
  update_states();
}

void TrafficLightController::advance(double dt) {
  time_ += dt;
  update_states();
}

void TrafficLightController::update_states() {
  const double slot = timing_.green_s + timing_.yellow_s + timing_.all_red_s;
  for (std::size_t i = 0; i < states_.size(); ++i) {
    if (light_group_[i] < 0) continue;
    const Group& g = groups_[light_group_[i]];
    const double cycle = slot * static_cast<double>(g.phases.size());
    const double t = std::fmod(time_ + g.offset, cycle);
    const int active = static_cast<int>(t / slot);
    const double in_slot = t - active * slot;
    LightState s = LightState::kRed;
    if (active == light_phase_[i]) {
      if (in_slot < timing_.green_s) {
        s = LightState::kGreen;
      } else if (in_slot < timing_.green_s + timing_.yellow_s) {
        s = LightState::kYellow;
      }
    }
    states_[i] = s;
  }
}

double TrafficLightController::time_to_change(int light) const {
  const Group& g = groups_[light_group_[light]];
  const double slot = timing_.green_s + timing_.yellow_s + timing_.all_red_s;
  const double cycle = slot * static_cast<double>(g.phases.size());
  const double t = std::fmod(time_ + g.offset, cycle);
  const double start = slot * light_phase_[light];
  switch (states_[light]) {
    case LightState::kGreen:
      return start + timing_.green_s - t;
    case LightState::kYellow:
      return start + timing_.green_s + timing_.yellow_s - t;
    default:
      return std::fmod(start - t + cycle, cycle);
  }
}

}  // namespace e2e::world
