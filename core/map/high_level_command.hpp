#pragma once
// High-level commands (HLC), numbered as in the paper's recorded data, and how a junction
// manoeuvre's geometry decides its command.
#include <cstdint>

namespace e2e::map {

enum class Hlc : std::int32_t { kFollowLane = 0, kLeft = 1, kRight = 2, kStraight = 3 };

// A manoeuvre turns left when the heading changes by more than this across the junction, right
// when it changes by less than minus this, and goes straight otherwise. 30 degrees sits well
// between the 0 and 90 degrees of grid junctions and tolerates skewed or slightly bent roads.
inline constexpr double kTurnThresholdRad = 30.0 * 3.14159265358979323846 / 180.0;

// heading_change: exit heading minus entry heading, wrapped to [-pi, pi], + to the left.
Hlc classify_turn(double heading_change);

// "follow_lane", "left", "right", "straight".
const char* hlc_name(Hlc command);

// An angle wrapped to [-pi, pi].
double wrap_angle(double angle);

}  // namespace e2e::map
