// The library's own worker threads for independent items (VecEnv's worlds).
#include "core/base/work_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

namespace e2e {
namespace {

TEST(WorkPool, RunsEveryItemOnceOnSeveralThreads) {
  WorkPool pool;
  std::vector<std::atomic<int>> runs(100);
  for (int call = 0; call < 50; ++call) pool.run(3, runs.size(), [&](std::size_t i) { runs[i]++; });
  for (auto& r : runs) EXPECT_EQ(r.load(), 50);
  EXPECT_EQ(pool.workers(), 2);  // the caller is the third
}

TEST(WorkPool, OneThreadOrOneItemStaysOnTheCaller) {
  WorkPool pool;
  const auto me = std::this_thread::get_id();
  pool.run(1, 5, [&](std::size_t) { EXPECT_EQ(std::this_thread::get_id(), me); });
  pool.run(4, 1, [&](std::size_t) { EXPECT_EQ(std::this_thread::get_id(), me); });
  EXPECT_EQ(pool.workers(), 0);
}

TEST(WorkPool, AnExceptionComesBackAfterTheOtherItemsRan) {
  WorkPool pool;
  std::atomic<int> done{0};
  EXPECT_THROW(pool.run(2, 20,
                        [&](std::size_t i) {
                          if (i == 3) throw std::runtime_error("item 3");
                          done++;
                        }),
               std::runtime_error);
  EXPECT_EQ(done.load(), 19);
  // The pool is whole afterwards.
  done = 0;
  pool.run(2, 20, [&](std::size_t) { done++; });
  EXPECT_EQ(done.load(), 20);
}

TEST(WorkPool, ANestedOrConcurrentCallRunsOnItsOwnThread) {
  WorkPool pool;
  std::atomic<int> inner{0};
  pool.run(2, 4, [&](std::size_t) { pool.run(2, 3, [&](std::size_t) { inner++; }); });
  EXPECT_EQ(inner.load(), 12);
  std::atomic<int> total{0};
  std::vector<std::thread> callers;
  for (int c = 0; c < 4; ++c)
    callers.emplace_back([&] {
      for (int k = 0; k < 100; ++k) pool.run(2, 5, [&](std::size_t) { total++; });
    });
  for (auto& t : callers) t.join();
  EXPECT_EQ(total.load(), 4 * 100 * 5);
}

}  // namespace
}  // namespace e2e
