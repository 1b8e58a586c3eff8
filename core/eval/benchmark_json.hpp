#pragma once
// A route benchmark's result as the JSON `./e2e evaluate --json` prints and evaluation.json holds:
// {"runs": [...], "summary": {...}} (docs/EVALUATE.md has the keys), built once here for the C
// ABI's last result, the Python package and C++ users alike.
#include <string>

#include "core/eval/route_benchmark.hpp"

namespace e2e::eval {

// video_frames >= 0 adds "video_frames" (the frames written to a video); < 0 leaves it out.
std::string benchmark_result_json(const BenchmarkResult& result, int video_frames = -1);

}  // namespace e2e::eval
