#pragma once
// Turns the ego's motion, contacts and route state into infraction events, once per control step.
//
// Debouncing (one touch is one event, not one per step):
// - lane-line and curb touches: the footprint meeting any painted line of a road outside junctions
//   (inside junctions every path crosses other paths' lines) / any curb line, after it had met
//   none for kRetouchGapS (one touch of a line split into pieces is one event);
// - opposite lane and off-road: an event when the state begins after it had been off for
//   kRetouchGapS (the ego's centre on a lane outside junctions that runs against its heading by
//   more than 90 degrees / the centre on no drivable lane);
// - collisions: per other body, a new event when it had not touched that body for kRetouchGapS;
//   a static collision that the ego does not recover from (moving kRecoverDistanceM away and out of
//   contact within kRecoverTimeS) adds a kStaticNoRecovery event;
// - red-light run: the ego's centre crossing a stop line, in its lane's direction, while red
//   (yellow is legal);
// - stuck: no kProgressEpsM of route progress for stuck_after_s (one event);
// - route deviation / ignored command / completion: when the route follower first reports them.
// What is already true at reset (a recovery start across a line) is primed, not reported.
#include <cstdint>
#include <vector>

#include "core/map/route_follower.hpp"
#include "core/world/infraction.hpp"
#include "core/world/physics_world.hpp"
#include "core/world/polyline_index.hpp"
#include "core/world/traffic.hpp"
#include "core/world/traffic_light_controller.hpp"

namespace e2e::world {

inline constexpr double kRetouchGapS = 1.0;
inline constexpr double kRecoverTimeS = 10.0;
inline constexpr double kRecoverDistanceM = 3.0;
inline constexpr double kProgressEpsM = 1.0;

// The ego at the end of a control step.
struct EgoSample {
  double time_s = 0;
  std::uint64_t step = 0;
  double x = 0, y = 0, yaw = 0, speed_kmh = 0;
  double z = 0;                   // of the ground point under the centre
  bool has_relief = false;        // the network has height: lines are matched by level
  double prev_x = 0, prev_y = 0;  // centre one step ago
  double footprint[4][2] = {};
  map::Location location;  // of the centre among drivable lanes, with yaw
};

// Marks and curbs as indexed polylines, built once per network.
struct RoadLines {
  explicit RoadLines(const map::RoadNetwork& network);
  PolylineIndex marks;  // ids index RoadNetwork::marks(); only painted lines
  PolylineIndex curbs;  // ids index RoadNetwork::curbs()
};

class InfractionMonitor {
 public:
  InfractionMonitor(const map::RoadNetwork& network, const RoadLines& lines, double stuck_after_s);

  void reset(const EgoSample& start);
  void update(const EgoSample& ego, const std::vector<EgoContact>& contacts, const Traffic& traffic,
              const TrafficLightController& lights, const map::RouteState& route);

  const std::vector<InfractionEvent>& events() const { return events_; }
  const InfractionCounters& counters() const { return counters_; }
  bool stuck() const { return stuck_reported_; }

 private:
  void emit(InfractionEvent e);
  InfractionEvent base(const EgoSample& ego, InfractionKind kind, Severity severity) const;
  void touch_lines(const EgoSample& ego, bool prime);
  void lane_states(const EgoSample& ego, bool prime);
  void collisions(const EgoSample& ego, const std::vector<EgoContact>& contacts,
                  const Traffic& traffic);
  void red_lights(const EgoSample& ego, const TrafficLightController& lights);
  void route_events(const EgoSample& ego, const map::RouteState& route);

  const map::RoadNetwork& network_;
  const RoadLines& lines_;
  double stuck_after_s_;
  std::vector<InfractionEvent> events_;
  InfractionCounters counters_;
  double mark_touch_ = -1e9, curb_touch_ = -1e9;  // last time any line / curb was touched
  std::vector<int> touching_;                     // scratch
  double opposite_since_ = -1e9, opposite_off_since_ = -1e9;
  bool opposite_ = false, offroad_ = false;
  double offroad_off_since_ = -1e9;
  struct Contact {
    int kind, index;
    double last;
  };
  std::vector<Contact> contacts_seen_;
  struct Pending {
    std::size_t event;
    double time, x, y;
  };
  std::vector<Pending> pending_recovery_;
  // Per light, when this monitor first saw it red: kNotRed, kRedBeforeStart (red at the
  // episode's first update) or that update's time. Empty until the first update of an episode.
  static constexpr double kNotRed = -1, kRedBeforeStart = -2;
  std::vector<double> red_since_;
  double best_progress_ = 0, progress_time_ = 0;
  bool stuck_reported_ = false, deviation_reported_ = false, completed_reported_ = false;
};

}  // namespace e2e::world
