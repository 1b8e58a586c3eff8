#include "core/map/high_level_command.hpp"

#include <cmath>

namespace e2e::map {

Hlc classify_turn(double heading_change) {
  if (heading_change > kTurnThresholdRad) return Hlc::kLeft;
  if (heading_change < -kTurnThresholdRad) return Hlc::kRight;
  return Hlc::kStraight;
}

const char* hlc_name(Hlc command) {
  switch (command) {
    case Hlc::kFollowLane:
      return "follow_lane";
    case Hlc::kLeft:
      return "left";
    case Hlc::kRight:
      return "right";
    case Hlc::kStraight:
      return "straight";
  }
  return "follow_lane";
}

double wrap_angle(double angle) {
  return std::remainder(angle, 2.0 * 3.14159265358979323846);
}

}  // namespace e2e::map
