#include "core/eval/route_benchmark.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "core/base/error.hpp"
#include "core/base/seeded_random.hpp"
#include "core/world/leaderboard_score.hpp"
#include "core/world/weather.hpp"

namespace e2e::eval {
namespace {

// Progress inside a run, every this many steps (a 1 km route is some 2,000 steps).
constexpr std::uint64_t kProgressEverySteps = 200;

MeanStd mean_std(const std::vector<double>& v) {
  MeanStd r;
  if (v.empty()) return r;
  for (double x : v) r.mean += x;
  r.mean /= static_cast<double>(v.size());
  double ss = 0;
  for (double x : v) ss += (x - r.mean) * (x - r.mean);
  r.std = std::sqrt(ss / static_cast<double>(v.size()));
  return r;
}

class ProgressReporter {
 public:
  ProgressReporter(const ProgressFn& fn, std::uint64_t total)
      : fn_(fn), total_(total), start_(std::chrono::steady_clock::now()) {}
  void report(std::uint64_t done, const std::string& message) const {
    if (!fn_) return;
    Progress p;
    p.stage = "evaluate";
    p.done = done;
    p.total = total_;
    p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    p.message = message;
    if (!fn_(p)) fail(ErrorCode::kBadState, "cancelled");
  }

 private:
  const ProgressFn& fn_;
  std::uint64_t total_;
  std::chrono::steady_clock::time_point start_;
};

RunResult drive_run(const BenchmarkConfig& config, int index, DrivingAgent& agent,
                    const ProgressReporter& progress, EpisodeObserver* observer,
                    world::World& world) {
  const world::EpisodeConfig episode = run_episode(config, index);
  world.reset(episode);
  agent.reset(world, episode.seed);
  if (observer) observer->begin(world, index);
  const std::string label =
      "run " + std::to_string(index + 1) + "/" + std::to_string(config.runs) + " ";
  RunResult r;
  const auto trajectory_every = static_cast<std::uint64_t>(
      std::max(1.0, std::round(kTrajectoryEveryS / world.config().control_dt)));
  const auto record_position = [&] {
    r.trajectory.push_back(static_cast<float>(world.measurements().pose.position.x));
    r.trajectory.push_back(static_cast<float>(world.measurements().pose.position.y));
  };
  record_position();
  while (!world.done()) {
    world.step(agent.act(world));
    if (observer) observer->frame(world, index);
    if (world.done() || world.measurements().step % trajectory_every == 0) record_position();
    if (world.measurements().step % kProgressEverySteps == 0) {
      const double pct = 100.0 * world.measurements().route_progress;
      progress.report(static_cast<std::uint64_t>(index),
                      label + std::to_string(static_cast<int>(pct)) + "% of the route");
    }
  }
  if (observer) observer->end(world, index);

  r.index = index;
  r.seed = episode.seed;
  r.weather = episode.weather;
  r.status = world.status();
  r.completed = world.route_state().completed;
  r.route_completion = r.completed ? 1.0 : world.route_state().progress;
  r.route_length_m = world.route().length();
  r.penalty = world::infraction_penalty(world.counters());
  r.driving_score = world.route_score();
  r.duration_s = world.measurements().time_s;
  r.steps = world.measurements().step;
  r.failures = world.counters().failures;
  r.infractions = world.counters().by_kind;
  r.events = world.events();
  return r;
}

}  // namespace

std::uint64_t run_seed(std::uint64_t base, int index) {
  SeededRandom r(base ^ (0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(index + 1)));
  return r.next();
}

world::EpisodeConfig run_episode(const BenchmarkConfig& config, int index) {
  world::EpisodeConfig e;
  e.seed = run_seed(config.seed, index);
  e.town = config.town;
  e.route = config.route;
  e.random_route_length_m = config.random_route_length_m;
  e.weather = config.weathers[static_cast<std::size_t>(index) % config.weathers.size()];
  e.vehicles = config.vehicles;
  e.time_limit_s = config.time_limit_s;
  e.stuck_after_s = config.stuck_after_s;
  e.end_on_collision = config.end_on_collision;
  return e;
}

BenchmarkResult run_route_benchmark(const BenchmarkConfig& config, DrivingAgent& agent,
                                    const ProgressFn& progress, EpisodeObserver* observer) {
  require(config.runs >= 1,
          "evaluate: runs must be at least 1, got " + std::to_string(config.runs));
  require(!config.weathers.empty(), "evaluate: give at least one weather");
  for (const std::string& w : config.weathers) world::weather_by_name(w);

  const ProgressReporter reporter(progress, static_cast<std::uint64_t>(config.runs));
  world::World world;
  BenchmarkResult result;
  for (int i = 0; i < config.runs; ++i) {
    result.runs.push_back(drive_run(config, i, agent, reporter, observer, world));
    result.routes.push_back(world.route());
    const RunResult& r = result.runs.back();
    reporter.report(static_cast<std::uint64_t>(i + 1),
                    "run " + std::to_string(i + 1) + "/" + std::to_string(config.runs) + " " +
                        world::episode_status_name(r.status) + ", route " +
                        std::to_string(static_cast<int>(100.0 * r.route_completion)) + "%");
  }
  result.summary = summarize(result.runs);
  return result;
}

BenchmarkSummary summarize(const std::vector<RunResult>& runs) {
  BenchmarkSummary s;
  s.runs = static_cast<int>(runs.size());
  std::vector<double> completion, minor, moderate, severe, catastrophic;
  double score = 0;
  for (const RunResult& r : runs) {
    s.completions += r.completed ? 1 : 0;
    completion.push_back(r.route_completion);
    minor.push_back(r.failures.minor);
    moderate.push_back(r.failures.moderate);
    severe.push_back(r.failures.severe);
    catastrophic.push_back(r.failures.catastrophic);
    score += r.driving_score;
    for (std::size_t k = 0; k < r.infractions.size(); ++k)
      s.infractions_per_run[k] += r.infractions[k];
  }
  s.route_completion = mean_std(completion);
  s.minor = mean_std(minor);
  s.moderate = mean_std(moderate);
  s.severe = mean_std(severe);
  s.catastrophic = mean_std(catastrophic);
  if (!runs.empty()) {
    s.driving_score_mean = score / static_cast<double>(runs.size());
    for (double& v : s.infractions_per_run) v /= static_cast<double>(runs.size());
  }
  return s;
}

}  // namespace e2e::eval
