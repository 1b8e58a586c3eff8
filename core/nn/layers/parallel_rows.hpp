#pragma once
// Splits `items` into one contiguous range per thread. The split depends only on the number of
// threads that actually run, so per-thread partial sums (and therefore trained weights) are the
// same from run to run at a fixed thread count. The body must not throw.
#include <omp.h>

namespace e2e::nn {

template <class Body>
void parallel_ranges(int threads, int items, Body&& body) {
  if (threads <= 1 || items <= 1) {
    if (items > 0) body(0, 0, items);
    return;
  }
#pragma omp parallel num_threads(threads)
  {
    const int nt = omp_get_num_threads(), tid = omp_get_thread_num();
    const int begin = static_cast<int>(static_cast<long long>(items) * tid / nt);
    const int end = static_cast<int>(static_cast<long long>(items) * (tid + 1) / nt);
    if (begin < end) body(tid, begin, end);
  }
}

}  // namespace e2e::nn
