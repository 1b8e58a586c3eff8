#include "core/world/infraction.hpp"

namespace e2e::world {

const char* infraction_name(InfractionKind kind) {
  switch (kind) {
    case InfractionKind::kLaneLineTouch:
      return "lane_line_touch";
    case InfractionKind::kCurbTouch:
      return "curb_touch";
    case InfractionKind::kOppositeLane:
      return "opposite_lane";
    case InfractionKind::kOffRoad:
      return "off_road";
    case InfractionKind::kVehicleCollision:
      return "vehicle_collision";
    case InfractionKind::kStaticCollision:
      return "static_collision";
    case InfractionKind::kStaticNoRecovery:
      return "static_no_recovery";
    case InfractionKind::kStuck:
      return "stuck";
    case InfractionKind::kRedLightRun:
      return "red_light_run";
    case InfractionKind::kRouteDeviation:
      return "route_deviation";
    case InfractionKind::kIgnoredCommand:
      return "ignored_command";
    case InfractionKind::kRouteCompleted:
      return "route_completed";
  }
  return "unknown";
}

const char* severity_name(Severity severity) {
  switch (severity) {
    case Severity::kNone:
      return "none";
    case Severity::kMinor:
      return "minor";
    case Severity::kModerate:
      return "moderate";
    case Severity::kSevere:
      return "severe";
    case Severity::kCatastrophic:
      return "catastrophic";
  }
  return "none";
}

const char* collision_type_name(CollisionType type) {
  switch (type) {
    case CollisionType::kNone:
      return "none";
    case CollisionType::kRearEnd:
      return "rear_end";
    case CollisionType::kRearEnded:
      return "rear_ended";
    case CollisionType::kOncoming:
      return "oncoming";
    case CollisionType::kSide:
      return "side";
  }
  return "none";
}

}  // namespace e2e::world
