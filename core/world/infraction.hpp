#pragma once
// What the infraction monitor reports: events with time, place and details, their severity in the
// paper's scale, and per-episode counters.
//
// Severities (the paper's, plus our classification of the events it does not name):
//   minor        lane-line touch; curb touch (the road's edge)
//   moderate     low-speed rear-end (ego below kLowSpeedRearEndKmh), being rear-ended, any static
//                object collision
//   severe       static collision without recovery (kStaticNoRecovery; the collision's moderate is
//                then counted as severe instead), faster rear-end, side collision, ignored HLC
//                (wrong turn), route deviation, off-road
//   catastrophic opposite-lane entry, red-light run, collision with oncoming traffic
//   none         stuck, route completed (outcomes, not failures)
#include <array>
#include <cstdint>

#include "core/map/odr_model.hpp"
#include "core/map/road_network.hpp"

namespace e2e::world {

inline constexpr double kLowSpeedRearEndKmh = 20.0;

enum class InfractionKind : std::uint8_t {
  kLaneLineTouch,
  kCurbTouch,
  kOppositeLane,
  kOffRoad,
  kVehicleCollision,
  kStaticCollision,
  kStaticNoRecovery,
  kStuck,
  kRedLightRun,
  kRouteDeviation,
  kIgnoredCommand,
  kRouteCompleted,
};
inline constexpr int kInfractionKinds = 12;

enum class Severity : std::uint8_t { kNone, kMinor, kModerate, kSevere, kCatastrophic };

enum class CollisionType : std::uint8_t {
  kNone,
  kRearEnd,    // the ego ran into the back of a vehicle going its way
  kRearEnded,  // a vehicle going the ego's way ran into the ego's back
  kOncoming,   // head-on with a vehicle coming the other way
  kSide,       // any other angle
};

struct InfractionEvent {
  InfractionKind kind = InfractionKind::kLaneLineTouch;
  Severity severity = Severity::kNone;
  double time_s = 0;
  std::uint64_t step = 0;
  double x = 0, y = 0;  // where (the contact point for collisions, else the ego's centre)
  double ego_speed_kmh = 0;
  // Details, by kind:
  map::odr::MarkType mark_type = map::odr::MarkType::kNone;  // lane-line touch
  map::odr::MarkColor mark_color = map::odr::MarkColor::kStandard;
  int other = -1;  // mark / curb index, vehicle id, static primitive index, light index, or for
                   // kStaticNoRecovery the index in the event stream of the collision it upgrades
  int static_kind = -1;  // BodyKind of the static object hit
  CollisionType collision = CollisionType::kNone;
  double impulse = 0;           // N s, collisions
  double relative_heading = 0;  // other vehicle's yaw minus the ego's, rad
  map::LaneId lane = map::kNoLane;
  // Red-light run: how long the light had been red when the ego crossed its stop line (to one
  // monitor step; 0: it turned red in that step), -1 when it was red before the episode began.
  // Most of our models' red lights are run a fraction of a second after yellow (the paper's input
  // marks red only), which this tells apart from a light ignored for seconds.
  double light_red_s = -1;
};

struct FailureCounts {
  int minor = 0, moderate = 0, severe = 0, catastrophic = 0;
};

struct InfractionCounters {
  std::array<int, kInfractionKinds> by_kind{};
  FailureCounts failures;
  int count(InfractionKind k) const { return by_kind[static_cast<int>(k)]; }
};

// How a vehicle collision happened, from the other vehicle's heading relative to the ego's
// (oncoming beyond 135 degrees, same way within 45) and where the contact lies along the ego
// (ahead of its centre: the ego ran into it), and its severity at the ego's speed.
CollisionType classify_vehicle_collision(double ego_x, double ego_y, double ego_yaw,
                                         double contact_x, double contact_y, double other_yaw);
Severity vehicle_collision_severity(CollisionType type, double ego_speed_kmh);

// "lane_line_touch", "curb_touch", ... (stable names for JSON); "none", "minor", ...
const char* infraction_name(InfractionKind kind);
const char* severity_name(Severity severity);
const char* collision_type_name(CollisionType type);

}  // namespace e2e::world
