#pragma once
// CARLA leaderboard scoring: a route's score is its completion times a penalty that starts at 1
// and is multiplied per infraction (vehicle collision 0.60, static collision 0.65, red light 0.70,
// pedestrian collision 0.50, stop sign 0.80); the driving score is the mean route score. Towns here
// have no pedestrians or stop signs, so those factors are defined but never incurred.
#include <vector>

#include "core/world/infraction.hpp"

namespace e2e::world {

inline constexpr double kPenaltyVehicle = 0.60;
inline constexpr double kPenaltyStatic = 0.65;
inline constexpr double kPenaltyRedLight = 0.70;
inline constexpr double kPenaltyPedestrian = 0.50;
inline constexpr double kPenaltyStopSign = 0.80;

// The penalty factor of an episode's infractions.
double infraction_penalty(const InfractionCounters& counters);
// completion in [0, 1] times the penalty, in [0, 1].
double route_score(double completion, const InfractionCounters& counters);
// Mean of route scores; 0 for none.
double driving_score(const std::vector<double>& route_scores);

}  // namespace e2e::world
