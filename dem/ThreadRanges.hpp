// ThreadRanges: the two OpenMP helpers the particle loops of the DEM engine share (Integrator,
// ContactKernel): equal particle ranges per thread, and per-thread reduction slots on separate
// cache lines (no atomics, no false sharing; reduced in thread order, so results are deterministic
// for a given thread count).
#pragma once

#include <omp.h>

#include <cstddef>
#include <vector>

namespace dem {

// body(thread, begin, end) over [0, n) split into `threads` equal ranges; on the calling thread
// alone when threads == 1.
template <class Body> void forEachRange(int threads, std::size_t n, Body&& body) {
  if (threads == 1) {
    body(std::size_t{0}, std::size_t{0}, n);
    return;
  }
#pragma omp parallel num_threads(threads)
  {
    const std::size_t th = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t nt = static_cast<std::size_t>(threads);
    body(th, n * th / nt, n * (th + 1) / nt);
  }
}

// One value per thread, 64 bytes apart.
template <class Value_T> class ThreadSlots {
public:
  ThreadSlots(int threads, Value_T initial) : values_(static_cast<std::size_t>(threads) * kStride, initial) {}
  void fill(Value_T value) {
    for (Value_T& v : values_)
      v = value;
  }
  Value_T& operator[](std::size_t thread) { return values_[thread * kStride]; }

private:
  static constexpr std::size_t kStride = sizeof(Value_T) < 64 ? 64 / sizeof(Value_T) : 1;
  std::vector<Value_T> values_;
};

} // namespace dem
