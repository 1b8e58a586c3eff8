// Every GEMM path (AVX-512, AVX2, portable) against a naive product, over shapes that exercise
// the row, column and depth tails and both layouts of A.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/nn/kernels/cpu_isa.hpp"
#include "core/nn/kernels/gemm.hpp"
#include "tests/nn/isa_scope.hpp"

namespace e2e::nn {
namespace {

struct Case {
  int m, n, k;
  bool col_major, accumulate, bias, relu;
};

template <typename T>
void run_case(const Case& cs, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int ldb = round_up_to_pad(cs.n) + 16;
  const int lda = cs.col_major ? cs.m + 3 : cs.k + 5;
  const int ldc = cs.n + 7;
  std::vector<T> a(static_cast<std::size_t>(lda) * (cs.col_major ? cs.k : cs.m) + 1);
  std::vector<T> b(static_cast<std::size_t>(ldb) * cs.k + 1), bias(cs.n);
  std::vector<T> c(static_cast<std::size_t>(ldc) * cs.m + 1);
  for (auto& v : a) v = T(u(rng));
  for (auto& v : b) v = T(u(rng));
  for (auto& v : bias) v = T(u(rng));
  for (auto& v : c) v = T(u(rng));
  const std::vector<T> c0 = c;
  GemmArgs<T> g;
  g.m = cs.m, g.n = cs.n, g.k = cs.k;
  g.a = a.data(), g.lda = lda, g.a_col_major = cs.col_major;
  g.b = b.data(), g.ldb = ldb, g.c = c.data(), g.ldc = ldc;
  g.accumulate = cs.accumulate;
  g.bias = cs.bias ? bias.data() : nullptr;
  g.relu = cs.relu;
  gemm(g);
  for (int i = 0; i < cs.m; ++i) {
    for (int j = 0; j < ldc; ++j) {
      const std::size_t at = static_cast<std::size_t>(i) * ldc + j;
      if (j >= cs.n) {
        ASSERT_EQ(c[at], c0[at]) << "wrote outside C at " << i << "," << j;
        continue;
      }
      double want = cs.accumulate ? double(c0[at]) : (cs.bias ? double(bias[j]) : 0.0);
      double scale = std::abs(want);
      for (int p = 0; p < cs.k; ++p) {
        const double av =
            static_cast<double>(cs.col_major ? a[i + static_cast<std::size_t>(p) * lda]
                                             : a[static_cast<std::size_t>(i) * lda + p]);
        want += av * double(b[static_cast<std::size_t>(p) * ldb + j]);
        scale += std::abs(av * double(b[static_cast<std::size_t>(p) * ldb + j]));
      }
      if (cs.relu) want = std::max(want, 0.0);
      const double tol = (sizeof(T) == 4 ? 1e-5 : 1e-13) * (scale + 1.0);
      ASSERT_NEAR(double(c[at]), want, tol)
          << "m" << cs.m << " n" << cs.n << " k" << cs.k << " at " << i << "," << j;
    }
  }
}

std::vector<Case> cases() {
  std::vector<Case> out;
  for (int m : {1, 3, 8, 9, 17})
    for (int n : {1, 7, 16, 24, 33, 49, 100})
      for (int k : {0, 1, 5, 300})
        for (int flags = 0; flags < 4; ++flags)
          out.push_back(
              {m, n, k, (flags & 1) != 0, flags == 2, flags == 1 || flags == 3, flags == 3});
  return out;
}

TEST(Gemm, EveryPathMatchesNaiveFloat) {
  for (Isa isa : {Isa::kPortable, Isa::kAvx2, Isa::kAvx512}) {
    if (!cpu_supports(isa)) continue;
    IsaScope scope(isa);
    std::mt19937 rng(7);
    for (const Case& cs : cases()) {
      SCOPED_TRACE(std::string(isa_name(isa)));
      run_case<float>(cs, rng);
      if (HasFatalFailure()) return;
    }
  }
}

// Rows of C that overlap in memory (the col2im use) receive every row's product in turn.
TEST(Gemm, AccumulatingRowsInOrderAddsOverlappingRows) {
  for (Isa isa : {Isa::kPortable, Isa::kAvx2, Isa::kAvx512}) {
    if (!cpu_supports(isa)) continue;
    IsaScope scope(isa);
    for (int n : {5, 20, 40, 51}) {
      const int m = 11, k = 7, ldc = 3, ldb = round_up_to_pad(n);
      std::mt19937 rng(static_cast<unsigned>(n));
      std::uniform_real_distribution<float> u(-1, 1);
      std::vector<float> a(m * k), b(k * ldb), c(m * ldc + n);
      for (auto& v : a) v = u(rng);
      for (auto& v : b) v = u(rng);
      for (auto& v : c) v = u(rng);
      std::vector<double> want(c.begin(), c.end());
      for (int i = 0; i < m; ++i)
        for (int j = 0; j < n; ++j) {
          double s = 0;
          for (int p = 0; p < k; ++p) s += double(a[i * k + p]) * double(b[p * ldb + j]);
          want[i * ldc + j] += s;
        }
      GemmArgs<float> g;
      g.m = m, g.n = n, g.k = k, g.a = a.data(), g.lda = k, g.b = b.data(), g.ldb = ldb;
      g.c = c.data(), g.ldc = ldc, g.accumulate_rows_in_order = true;
      gemm(g);
      for (std::size_t i = 0; i < c.size(); ++i)
        ASSERT_NEAR(c[i], want[i], 1e-4) << isa_name(isa) << " n " << n << " at " << i;
    }
  }
}

// A depth of segments: segment s reads A and B from its own offsets (also going backwards).
TEST(Gemm, SegmentedDepthReadsEachSegmentAtItsOffsets) {
  for (Isa isa : {Isa::kPortable, Isa::kAvx2, Isa::kAvx512}) {
    if (!cpu_supports(isa)) continue;
    IsaScope scope(isa);
    for (bool col_major : {false, true})
      for (std::ptrdiff_t sign : {1, -1}) {
        const int m = 13, n = 37, depth = 9, segments = 4, ldb = round_up_to_pad(n) + 3;
        const int lda = col_major ? m + 2 : depth + 1;
        const std::ptrdiff_t a_stride = sign * (col_major ? depth * lda + 5 : m * lda + 5);
        const std::ptrdiff_t b_stride = sign * (depth * ldb + 7);
        const std::size_t a_size = static_cast<std::size_t>(std::abs(a_stride)) * segments;
        const std::size_t b_size = static_cast<std::size_t>(std::abs(b_stride)) * segments;
        std::mt19937 rng(static_cast<unsigned>(lda + sign));
        std::uniform_real_distribution<float> u(-1, 1);
        std::vector<float> a(a_size), b(b_size), c(m * n);
        for (auto& v : a) v = u(rng);
        for (auto& v : b) v = u(rng);
        // Bases so that every segment's offset stays inside the buffers.
        const float* a0 = a.data() + (sign < 0 ? a_size - std::abs(a_stride) : 0);
        const float* b0 = b.data() + (sign < 0 ? b_size - std::abs(b_stride) : 0);
        GemmArgs<float> g;
        g.m = m, g.n = n, g.k = depth * segments;
        g.a = a0, g.lda = lda, g.a_col_major = col_major;
        g.b = b0, g.ldb = ldb, g.c = c.data(), g.ldc = n;
        g.segment_depth = depth, g.a_segment_stride = a_stride, g.b_segment_stride = b_stride;
        gemm(g);
        for (int i = 0; i < m; ++i)
          for (int j = 0; j < n; ++j) {
            double want = 0;
            for (int s = 0; s < segments; ++s)
              for (int q = 0; q < depth; ++q) {
                const float* as = a0 + s * a_stride;
                const double av =
                    static_cast<double>(col_major ? as[i + q * lda] : as[i * lda + q]);
                want += av * double(b0[s * b_stride + q * ldb + j]);
              }
            ASSERT_NEAR(c[i * n + j], want, 1e-4) << isa_name(isa) << " col " << col_major;
          }
      }
  }
}

TEST(Gemm, DoubleMatchesNaive) {
  std::mt19937 rng(8);
  for (const Case& cs : cases()) {
    run_case<double>(cs, rng);
    if (HasFatalFailure()) return;
  }
}

TEST(CpuIsa, PortableIsAlwaysAvailableAndForcingRestores) {
  EXPECT_TRUE(cpu_supports(Isa::kPortable));
  const Isa automatic = active_isa();
  force_isa(Isa::kPortable);
  EXPECT_EQ(active_isa(), Isa::kPortable);
  force_isa(std::nullopt);
  EXPECT_EQ(active_isa(), automatic);
}

}  // namespace
}  // namespace e2e::nn
