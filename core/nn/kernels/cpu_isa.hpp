#pragma once
// Which instruction set the float kernels use. The best one the CPU supports is chosen at run
// time (the build has no -march), so one binary runs fast on AVX-512 machines and still runs on
// CPUs with only AVX2 or SSE2. E2E_NN_ISA=portable|avx2|avx512 in the environment or
// force_isa() (tests, benchmarks) select a path explicitly.
#include <optional>
#include <string_view>

namespace e2e::nn {

enum class Isa { kPortable, kAvx2, kAvx512 };

std::string_view isa_name(Isa isa);

// Whether this CPU can run `isa`.
bool cpu_supports(Isa isa);

// The path in use: the forced one if any, else E2E_NN_ISA, else the best supported.
Isa active_isa();

// Forces a path (std::nullopt restores the automatic choice). Throws Error(kInvalidArg) for a
// path this CPU cannot run. Meant for tests and benchmarks; not for use while kernels run.
void force_isa(std::optional<Isa> isa);

}  // namespace e2e::nn
