#include "core/nn/kernels/cpu_isa.hpp"

#include <atomic>
#include <cstdlib>
#include <string>

#include "core/base/error.hpp"

namespace e2e::nn {
namespace {

// -1: automatic; otherwise the forced Isa's value.
std::atomic<int> g_forced{-1};

Isa best_supported() {
  if (cpu_supports(Isa::kAvx512)) return Isa::kAvx512;
  if (cpu_supports(Isa::kAvx2)) return Isa::kAvx2;
  return Isa::kPortable;
}

// E2E_NN_ISA, read once. An unknown or unsupported value falls back to the best path rather
// than failing inside a kernel; the bench reports which path ran.
Isa environment_choice() {
  const char* env = std::getenv("E2E_NN_ISA");
  if (env != nullptr) {
    const std::string_view v(env);
    for (Isa isa : {Isa::kPortable, Isa::kAvx2, Isa::kAvx512})
      if (v == isa_name(isa) && cpu_supports(isa)) return isa;
  }
  return best_supported();
}

}  // namespace

std::string_view isa_name(Isa isa) {
  switch (isa) {
    case Isa::kPortable:
      return "portable";
    case Isa::kAvx2:
      return "avx2";
    case Isa::kAvx512:
      return "avx512";
  }
  return "portable";
}

bool cpu_supports(Isa isa) {
  switch (isa) {
    case Isa::kPortable:
      return true;
    case Isa::kAvx2:
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case Isa::kAvx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
             __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq") &&
             __builtin_cpu_supports("fma");
  }
  return false;
}

Isa active_isa() {
  static const Isa automatic = environment_choice();
  const int forced = g_forced.load(std::memory_order_relaxed);
  return forced < 0 ? automatic : static_cast<Isa>(forced);
}

void force_isa(std::optional<Isa> isa) {
  if (isa && !cpu_supports(*isa))
    fail(ErrorCode::kInvalidArg,
         "force_isa: this CPU cannot run the " + std::string(isa_name(*isa)) + " kernels");
  g_forced.store(isa ? static_cast<int>(*isa) : -1, std::memory_order_relaxed);
}

}  // namespace e2e::nn
