// FirstException: an exception thrown in an OpenMP region's body or a thread reaches the caller
// (escaping the region it would end the process).
#include "core/base/first_exception.hpp"

#include <gtest/gtest.h>

#include <new>
#include <stdexcept>
#include <thread>
#include <vector>

namespace {

TEST(FirstException, AnExceptionInAParallelRegionIsRethrownAfterIt) {
  e2e::FirstException thrown;
  std::vector<int> done(64, 0);
#pragma omp parallel for num_threads(2)
  for (int i = 0; i < 64; ++i) {
    thrown.run([&] {
      if (i == 17) throw std::bad_alloc();
      done[static_cast<std::size_t>(i)] = 1;
    });
  }
  EXPECT_THROW(thrown.rethrow(), std::bad_alloc);
  int count = 0;
  for (const int d : done) count += d;
  EXPECT_EQ(count, 63);  // the other iterations ran
}

TEST(FirstException, TheFirstOfSeveralIsKeptAndNoneIsNothing) {
  e2e::FirstException none;
  none.run([] {});
  EXPECT_NO_THROW(none.rethrow());
  e2e::FirstException thrown;
  std::thread a([&] { thrown.run([] { throw std::runtime_error("first"); }); });
  a.join();
  std::thread b([&] { thrown.run([] { throw std::logic_error("second"); }); });
  b.join();
  try {
    thrown.rethrow();
    FAIL() << "nothing rethrown";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "first");
  }
}

}  // namespace
