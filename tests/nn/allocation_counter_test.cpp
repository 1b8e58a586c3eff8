// The global operator new replacement behind AllocationCounter, and a check that it counts.
// (A *_test.cpp file so that the test program's glob links it.)
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <new>
#include <vector>

#include "tests/nn/allocation_counter.hpp"

namespace {
thread_local bool g_counting = false;
thread_local std::size_t g_count = 0;
}  // namespace

void* operator new(std::size_t n) {
  if (g_counting) ++g_count;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
// The matching replacement delete: GCC cannot see that this new allocates with malloc.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
#pragma GCC diagnostic pop

namespace e2e::nn::testing {

AllocationCounter::AllocationCounter() {
  g_count = 0;
  g_counting = true;
}
AllocationCounter::~AllocationCounter() {
  g_counting = false;
}
std::size_t AllocationCounter::allocations() const {
  return g_count;
}

TEST(AllocationCounter, CountsNew) {
  AllocationCounter c;
  auto v = std::make_unique<std::vector<int>>(10);
  EXPECT_GE(c.allocations(), 2u);
}

}  // namespace e2e::nn::testing
