#pragma once
// Every run of a benchmark on the town map (map::draw_map, the look of `e2e map draw`): each run's
// trajectory (RunResult::trajectory) as a line in its own colour from a ring at its start to a
// cross where it ended, the route when all runs share one, and a legend with each run's
// completion and how it ended.
#include <string>

#include <opencv2/core.hpp>

#include "core/eval/route_benchmark.hpp"

namespace e2e::eval {

// BGR, north up. Error(kInvalidArg) for a result without runs or routes, or pixels_per_m outside
// (0, 20].
cv::Mat draw_trajectories(const BenchmarkResult& result, double pixels_per_m);

// draw_trajectories as PNG, written atomically; Error(kIo) naming the path.
void write_trajectories_png(const BenchmarkResult& result, double pixels_per_m,
                            const std::string& path);

}  // namespace e2e::eval
