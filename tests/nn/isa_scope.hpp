#pragma once
// Forces one kernel path for the lifetime of a scope, so a test can run the same computation on
// every instruction set the CPU has and compare.
#include "core/nn/kernels/cpu_isa.hpp"

namespace e2e::nn {

class IsaScope {
 public:
  explicit IsaScope(Isa isa) { force_isa(isa); }
  IsaScope(const IsaScope&) = delete;
  IsaScope& operator=(const IsaScope&) = delete;
  ~IsaScope() { force_isa(std::nullopt); }
};

}  // namespace e2e::nn
