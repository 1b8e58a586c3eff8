#include "core/world/infraction.hpp"

#include <cmath>
#include <numbers>

#include "core/world/angle.hpp"

namespace e2e::world {

CollisionType classify_vehicle_collision(double ego_x, double ego_y, double ego_yaw,
                                         double contact_x, double contact_y, double other_yaw) {
  const double rel = std::abs(wrap_angle(other_yaw - ego_yaw));
  if (rel > 0.75 * std::numbers::pi) return CollisionType::kOncoming;
  if (rel >= 0.25 * std::numbers::pi) return CollisionType::kSide;
  const double ahead =
      (contact_x - ego_x) * std::cos(ego_yaw) + (contact_y - ego_y) * std::sin(ego_yaw);
  return ahead > 0 ? CollisionType::kRearEnd : CollisionType::kRearEnded;
}

Severity vehicle_collision_severity(CollisionType type, double ego_speed_kmh) {
  switch (type) {
    case CollisionType::kOncoming:
      return Severity::kCatastrophic;
    case CollisionType::kRearEnd:
      return ego_speed_kmh < kLowSpeedRearEndKmh ? Severity::kModerate : Severity::kSevere;
    case CollisionType::kRearEnded:
      return Severity::kModerate;
    case CollisionType::kSide:
    case CollisionType::kNone:
      return Severity::kSevere;
  }
  return Severity::kSevere;
}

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
