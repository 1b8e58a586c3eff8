#pragma once
// The first exception thrown in a parallel body, kept to be rethrown on the calling thread. An
// exception that leaves an OpenMP region or a thread's function ends the process
// (std::terminate); caught here, an allocation failure or a library's exception in a worker
// becomes the error of the call that started the work.
#include <exception>
#include <mutex>

namespace e2e {

class FirstException {
 public:
  // Runs body(); an exception it throws is kept (the first one in time) instead of escaping.
  template <typename Body>
  void run(Body&& body) noexcept {
    try {
      body();
    } catch (...) {
      keep(std::current_exception());
    }
  }
  void keep(std::exception_ptr e) noexcept {
    std::lock_guard lock(mutex_);
    if (!first_) first_ = std::move(e);
  }
  // Rethrows the kept exception, if any (call after the region or the join).
  void rethrow() {
    std::lock_guard lock(mutex_);
    if (first_) std::rethrow_exception(first_);
  }

 private:
  std::mutex mutex_;
  std::exception_ptr first_;
};

}  // namespace e2e
