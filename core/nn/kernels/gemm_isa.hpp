#pragma once
// The per-instruction-set GEMM entry points; gemm() in gemm.cpp picks one at run time. Each is
// defined in its own translation unit compiled with that instruction set's flags.
#include "core/nn/kernels/gemm.hpp"

namespace e2e::nn::gemm_detail {

void gemm_portable(const GemmArgs<float>& args);
void gemm_portable(const GemmArgs<double>& args);
void gemm_avx2(const GemmArgs<float>& args);
void gemm_avx512(const GemmArgs<float>& args);

}  // namespace e2e::nn::gemm_detail
