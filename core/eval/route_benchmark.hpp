#pragma once
// The closed-loop route benchmark: N episodes of an agent on a town's route, cycling weathers,
// each with its own seed, and the paper's numbers for each (route completion, failures by
// severity, infractions by type) plus CARLA's driving score (completion x leaderboard penalty).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/base/progress.hpp"
#include "core/eval/driving_agent.hpp"
#include "core/map/route.hpp"
#include "core/world/episode_config.hpp"
#include "core/world/infraction.hpp"
#include "core/world/world.hpp"

namespace e2e::eval {

// The paper's training weathers (CARLA 0.8 ids 1, 2, 8, 9).
inline const std::vector<std::string> kPaperWeathers{"ClearNoon", "CloudyNoon", "ClearSunset",
                                                     "CloudySunset"};

struct BenchmarkConfig {
  std::string town = "town2";
  world::RouteChoice route = world::RouteChoice::kDefault;
  double random_route_length_m = 1000.0;  // RouteChoice::kRandom, a new route per run
  int runs = 10;
  int vehicles = -1;  // -1: the town's default
  std::uint64_t seed = 0;
  std::vector<std::string> weathers = kPaperWeathers;  // run i gets weathers[i % size]
  double time_limit_s = 0;                             // 0: the world's automatic limit
  double stuck_after_s = 90.0;
  bool end_on_collision = false;
};

struct RunResult {
  int index = 0;
  std::uint64_t seed = 0;
  std::string weather;
  world::EpisodeStatus status = world::EpisodeStatus::kRunning;
  bool completed = false;
  double route_completion = 0;  // 0..1
  double route_length_m = 0;
  double penalty = 1;        // leaderboard factor
  double driving_score = 0;  // route_completion x penalty
  double duration_s = 0;     // simulated
  std::uint64_t steps = 0;
  world::FailureCounts failures;
  std::array<int, world::kInfractionKinds> infractions{};
  // The ego's path: x, y (m) at the start, every kTrajectoryEveryS of simulated time and at the
  // end, as x0, y0, x1, y1, ...
  std::vector<float> trajectory;
  // Every infraction of the run, in order (the world's event stream): where each failure
  // happened, at what speed, which is what a researcher reads after the counts.
  std::vector<world::InfractionEvent> events;
};

inline constexpr double kTrajectoryEveryS = 0.5;

struct MeanStd {
  double mean = 0, std = 0;  // std of the population of runs
};

struct BenchmarkSummary {
  int runs = 0, completions = 0;
  MeanStd route_completion;
  MeanStd minor, moderate, severe, catastrophic;  // failures per run
  double driving_score_mean = 0;
  std::array<double, world::kInfractionKinds> infractions_per_run{};
};

struct BenchmarkResult {
  std::vector<RunResult> runs;
  BenchmarkSummary summary;
  std::vector<map::Route> routes;  // each run's route (sharing the town's network), for drawing
};

// Sees every episode as it is driven (a top-down video, a recorder).
class EpisodeObserver {
 public:
  virtual ~EpisodeObserver() = default;
  virtual void begin(const world::World& world, int run) = 0;
  virtual void frame(const world::World& world, int run) = 0;  // after every step
  virtual void end(const world::World& world, int run) = 0;
};

// Seed of run `index`: SplitMix64 of the base seed and the index, so neighbouring base seeds give
// unrelated runs.
std::uint64_t run_seed(std::uint64_t base, int index);

// The episode of run `index` of the config.
world::EpisodeConfig run_episode(const BenchmarkConfig& config, int index);

// Runs the benchmark. Error(kInvalidArg) for runs < 1, no weathers or a bad episode setting
// (unknown town or weather, ...); progress reports "evaluate" with done/total in runs and a message
// per run, and cancels with Error(kBadState, "cancelled").
BenchmarkResult run_route_benchmark(const BenchmarkConfig& config, DrivingAgent& agent,
                                    const ProgressFn& progress = {},
                                    EpisodeObserver* observer = nullptr);

BenchmarkSummary summarize(const std::vector<RunResult>& runs);

}  // namespace e2e::eval
