#pragma once
// Counts operator new calls on this thread while an AllocationCounter lives (the replacement
// operators are in allocation_counter.cpp, linked into the nn test program).
#include <cstddef>

namespace e2e::nn::testing {

class AllocationCounter {
 public:
  AllocationCounter();
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
  std::size_t allocations() const;
};

}  // namespace e2e::nn::testing
