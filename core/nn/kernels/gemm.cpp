#include "core/nn/kernels/gemm.hpp"

#include "core/nn/kernels/cpu_isa.hpp"
#include "core/nn/kernels/gemm_isa.hpp"

namespace e2e::nn {

void gemm(const GemmArgs<float>& args) {
  switch (active_isa()) {
    case Isa::kAvx512:
      gemm_detail::gemm_avx512(args);
      return;
    case Isa::kAvx2:
      gemm_detail::gemm_avx2(args);
      return;
    case Isa::kPortable:
      gemm_detail::gemm_portable(args);
      return;
  }
}

void gemm(const GemmArgs<double>& args) {
  gemm_detail::gemm_portable(args);
}

}  // namespace e2e::nn
