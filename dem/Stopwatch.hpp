// Stopwatch: the one timer of porebench. Wall seconds (steady clock) and process CPU seconds
// (all threads, CLOCK_PROCESS_CPUTIME_ID) since construction or the last restart(); used for the run
// summary's wall_s/cpu_s, the per-effect and per-stage timings and the suites' cost figures.
#pragma once

#include <chrono>
#include <ctime>
#include <time.h>

namespace dem {

// Process CPU seconds so far (all threads).
inline double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

class Stopwatch {
public:
  Stopwatch() { restart(); }
  void restart() {
    wall0_ = std::chrono::steady_clock::now();
    cpu0_ = processCpuSeconds();
  }
  double wallSeconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
  }
  double cpuSeconds() const { return processCpuSeconds() - cpu0_; }

private:
  std::chrono::steady_clock::time_point wall0_;
  double cpu0_ = 0.0;
};

} // namespace dem
