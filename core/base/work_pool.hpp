#pragma once
// Independent items (the worlds of a VecEnv step) on a few threads that sleep between calls.
//
// OpenMP's threads spin between parallel regions before they sleep (libgomp: about 300,000
// rounds, unless OMP_WAIT_POLICY says otherwise, which it reads once at load). Between two world
// steps that spinning burns the time slice another thread needs whenever the machine is not
// idle. A WorkPool's workers spin only briefly (kSpinRounds, some tens of microseconds: about
// what a caller takes between two steps) and then block on a condition variable, so the
// library's own waiting policy holds whatever the process's environment says.
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace e2e {

class WorkPool {
 public:
  WorkPool() = default;
  ~WorkPool();
  WorkPool(const WorkPool&) = delete;
  WorkPool& operator=(const WorkPool&) = delete;

  // The process's pool (its workers are started on first use and grow to the largest count
  // asked for).
  static WorkPool& shared();

  // body(i) for every i < count, on up to `threads` threads of which the caller is one, each
  // taking the next item in turn; returns when all are done. An exception from the body is
  // rethrown here after the other items ran (the first one, if several threw). A call made
  // while the pool serves another caller (another thread, or a body calling back in) runs its
  // items on the calling thread instead.
  void run(int threads, std::size_t count, const std::function<void(std::size_t)>& body);

  // Workers started so far (for tests).
  int workers() const;

 private:
  void grow(int workers);
  void work(int index);
  void take_items(const std::function<void(std::size_t)>& body, std::size_t count);

  std::mutex run_mutex_;  // one caller at a time
  mutable std::mutex mutex_;
  std::condition_variable start_, done_;
  std::vector<std::thread> threads_;
  std::uint64_t generation_ = 0;
  bool stopping_ = false;
  // The current call: guarded by mutex_ except next_, which the takers share under it too.
  const std::function<void(std::size_t)>* body_ = nullptr;
  std::size_t count_ = 0, next_ = 0;
  int helpers_ = 0;  // workers wanted for this call
  int busy_ = 0;     // workers still in this call
  std::exception_ptr error_;
  // generation_ and busy_ as the spinning threads read them without the mutex.
  std::atomic<std::uint64_t> posted_{0};
  std::atomic<int> busy_spin_{0};
};

}  // namespace e2e
