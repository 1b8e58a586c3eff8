#include "core/base/work_pool.hpp"

#include <algorithm>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define E2E_SPIN_PAUSE() _mm_pause()
#else
#define E2E_SPIN_PAUSE() std::this_thread::yield()
#endif

namespace e2e {
namespace {

// Rounds of a pause instruction (tens of cycles each) a thread waits actively before it sleeps.
constexpr int kSpinRounds = 2000;

// Spins until ready() or kSpinRounds have passed; true if ready.
template <typename Ready>
bool spin_until(Ready&& ready) {
  for (int i = 0; i < kSpinRounds; ++i) {
    if (ready()) return true;
    E2E_SPIN_PAUSE();
  }
  return ready();
}

}  // namespace

WorkPool::~WorkPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  start_.notify_all();
  for (auto& t : threads_) t.join();
}

WorkPool& WorkPool::shared() {
  static WorkPool pool;
  return pool;
}

int WorkPool::workers() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<int>(threads_.size());
}

void WorkPool::grow(int workers) {
  std::lock_guard<std::mutex> lock(mutex_);
  while (static_cast<int>(threads_.size()) < workers) {
    const int index = static_cast<int>(threads_.size());
    threads_.emplace_back([this, index] { work(index); });
  }
}

// Items are handed out under the mutex: they are whole world steps (a quarter of a millisecond
// and more), so one lock per item costs nothing next to them.
void WorkPool::take_items(const std::function<void(std::size_t)>& body, std::size_t count) {
  for (;;) {
    std::size_t i;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (next_ >= count) return;
      i = next_++;
    }
    try {
      body(i);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!error_) error_ = std::current_exception();
    }
  }
}

void WorkPool::work(int index) {
  std::uint64_t seen = 0;
  for (;;) {
    const std::function<void(std::size_t)>* body;
    std::size_t count;
    spin_until([&] { return posted_.load(std::memory_order_acquire) != seen; });
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stopping_ || (generation_ != seen && index < helpers_); });
      if (stopping_) return;
      seen = generation_;
      body = body_;
      count = count_;
    }
    take_items(*body, count);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      busy_spin_.store(--busy_, std::memory_order_release);
      if (busy_ == 0) done_.notify_one();
    }
  }
}

void WorkPool::run(int threads, std::size_t count, const std::function<void(std::size_t)>& body) {
  if (count == 0) return;
  const int helpers = static_cast<int>(std::min<std::size_t>(
                          static_cast<std::size_t>(std::max(threads, 1)), count)) -
                      1;
  std::unique_lock<std::mutex> caller(run_mutex_, std::try_to_lock);
  if (helpers == 0 || !caller.owns_lock()) {
    std::exception_ptr error;
    for (std::size_t i = 0; i < count; ++i) try {
        body(i);
      } catch (...) {
        if (!error) error = std::current_exception();
      }
    if (error) std::rethrow_exception(error);
    return;
  }
  grow(helpers);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    body_ = &body;
    count_ = count;
    next_ = 0;
    helpers_ = helpers;
    busy_ = helpers;
    error_ = nullptr;
    ++generation_;
    busy_spin_.store(helpers, std::memory_order_relaxed);
    posted_.store(generation_, std::memory_order_release);
  }
  start_.notify_all();
  take_items(body, count);
  std::exception_ptr error;
  spin_until([&] { return busy_spin_.load(std::memory_order_acquire) == 0; });
  {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return busy_ == 0; });
    body_ = nullptr;
    error = error_;
    error_ = nullptr;
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace e2e
