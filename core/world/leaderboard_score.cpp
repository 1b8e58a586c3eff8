#include "core/world/leaderboard_score.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace e2e::world {

double infraction_penalty(const InfractionCounters& counters) {
  return std::pow(kPenaltyVehicle, counters.count(InfractionKind::kVehicleCollision)) *
         std::pow(kPenaltyStatic, counters.count(InfractionKind::kStaticCollision)) *
         std::pow(kPenaltyRedLight, counters.count(InfractionKind::kRedLightRun));
}

double route_score(double completion, const InfractionCounters& counters) {
  return std::clamp(completion, 0.0, 1.0) * infraction_penalty(counters);
}

double driving_score(const std::vector<double>& route_scores) {
  if (route_scores.empty()) return 0.0;
  return std::accumulate(route_scores.begin(), route_scores.end(), 0.0) /
         static_cast<double>(route_scores.size());
}

}  // namespace e2e::world
