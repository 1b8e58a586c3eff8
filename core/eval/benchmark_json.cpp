#include "core/eval/benchmark_json.hpp"

#include <cmath>
#include <cstdint>

#include "core/data/json_text.hpp"
#include "core/world/world.hpp"

namespace e2e::eval {
namespace {

using data::json_number;
using data::JsonObject;

// Positions and speeds to the precision a reader plots them at: centimetres, 0.01 s, 0.1 km/h
// (an evaluation of ten runs is then a few hundred kilobytes, not megabytes).
// Divided, not multiplied, back: k / 100 is the double nearest to the decimal, as Python's round()
// gives it (k * 0.01 may be one ulp off and print as 12.350000000000001).
double rounded(double v, double per_unit) {
  return std::round(v * per_unit) / per_unit;
}

// {"minor", "moderate", "severe", "catastrophic"}: a run's counts or the summary's means or stds.
template <typename T>
std::string by_severity(T minor, T moderate, T severe, T catastrophic) {
  return JsonObject()
      .add("minor", minor)
      .add("moderate", moderate)
      .add("severe", severe)
      .add("catastrophic", catastrophic)
      .str();
}

template <typename Counts>
std::string infractions_json(const Counts& by_kind) {
  JsonObject o;
  for (int k = 0; k < world::kInfractionKinds; ++k)
    o.add(world::infraction_name(static_cast<world::InfractionKind>(k)),
          by_kind[static_cast<std::size_t>(k)]);
  return o.str();
}

std::string trajectory_json(const std::vector<float>& xy) {
  // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "[" + string.
  std::string out = "[";
  for (std::size_t k = 0; k + 1 < xy.size(); k += 2) {
    if (k) out += ", ";
    out += '[';
    out += json_number(rounded(static_cast<double>(xy[k]), 100));
    out += ", ";
    out += json_number(rounded(static_cast<double>(xy[k + 1]), 100));
    out += ']';
  }
  out += ']';
  return out;
}

std::string event_json(const world::InfractionEvent& e) {
  JsonObject o;
  o.add("kind", world::infraction_name(e.kind))
      .add("severity", world::severity_name(e.severity))
      .add("time_s", rounded(e.time_s, 100))
      .add("step", static_cast<std::uint64_t>(e.step))
      .add("x", rounded(e.x, 100))
      .add("y", rounded(e.y, 100))
      .add("ego_speed_kmh", rounded(e.ego_speed_kmh, 10))
      .add("other", e.other)
      .add("collision", static_cast<int>(e.collision))
      .add("impulse", rounded(e.impulse, 10))
      .add("mark_type", static_cast<int>(e.mark_type))
      .add("lane", static_cast<int>(e.lane));
  if (e.kind == world::InfractionKind::kRedLightRun)
    o.add("light_red_s", rounded(e.light_red_s, 100));
  return o.str();
}

std::string run_json(const RunResult& r) {
  std::string events = "[";
  for (std::size_t i = 0; i < r.events.size(); ++i)
    events.append(i ? ", " : "").append(event_json(r.events[i]));
  events += "]";
  return JsonObject()
      .add("index", r.index)
      .add("seed", r.seed)
      .add("weather", r.weather)
      .add("status", world::episode_status_name(r.status))
      .add("completed", r.completed)
      .add("route_completion", r.route_completion)
      .add("route_length_m", r.route_length_m)
      .add("duration_s", r.duration_s)
      .add("steps", static_cast<std::uint64_t>(r.steps))
      .add_raw("failures", by_severity(r.failures.minor, r.failures.moderate, r.failures.severe,
                                       r.failures.catastrophic))
      .add_raw("infractions", infractions_json(r.infractions))
      .add("penalty", r.penalty)
      .add("driving_score", r.driving_score)
      .add_raw("trajectory", trajectory_json(r.trajectory))
      .add_raw("events", events)
      .str();
}

std::string summary_json(const BenchmarkSummary& s) {
  return JsonObject()
      .add("runs", s.runs)
      .add("completions", s.completions)
      .add("route_completion_mean", s.route_completion.mean)
      .add("route_completion_std", s.route_completion.std)
      .add_raw("failures_per_run",
               by_severity(s.minor.mean, s.moderate.mean, s.severe.mean, s.catastrophic.mean))
      .add_raw("failures_per_run_std",
               by_severity(s.minor.std, s.moderate.std, s.severe.std, s.catastrophic.std))
      .add_raw("infractions_per_run", infractions_json(s.infractions_per_run))
      .add("driving_score_mean", s.driving_score_mean)
      .str();
}

}  // namespace

std::string benchmark_result_json(const BenchmarkResult& result, int video_frames) {
  std::string runs = "[";
  for (std::size_t i = 0; i < result.runs.size(); ++i)
    runs.append(i ? ", " : "").append(run_json(result.runs[i]));
  runs += "]";
  JsonObject o;
  o.add_raw("runs", runs).add_raw("summary", summary_json(result.summary));
  if (video_frames >= 0) o.add("video_frames", video_frames);
  return o.str();
}

}  // namespace e2e::eval
