// Stopwatch: the one timer of porebench. Wall seconds (steady clock) and process CPU seconds
// (all threads, CLOCK_PROCESS_CPUTIME_ID) since construction or the last restart(); used for the run
// summary's wall_s/cpu_s, the per-effect and per-stage timings and the suites' cost figures.
//
// Reading the process CPU clock is a system call (CLOCK_PROCESS_CPUTIME_ID has no vDSO fast path):
// 3.4 us per call measured on the 2-core development container, against ~20 ns for the steady
// clock. A timer inside a step loop (the LBM stage split, the pore network's per-exchange stages)
// therefore measures wall time only: Stopwatch(Stopwatch::Clocks::Wall) never reads the CPU clock,
// and lapSeconds() splits a sequence of stages with one steady-clock read per stage.
#pragma once

#include <cassert>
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
  enum class Clocks { WallAndCpu, Wall };
  explicit Stopwatch(Clocks clocks = Clocks::WallAndCpu) : cpu_(clocks == Clocks::WallAndCpu) { restart(); }
  void restart() {
    wall0_ = std::chrono::steady_clock::now();
    if (cpu_)
      cpu0_ = processCpuSeconds();
  }
  double wallSeconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
  }
  double cpuSeconds() const {
    assert(cpu_ && "a Clocks::Wall stopwatch has no CPU time");
    return processCpuSeconds() - cpu0_;
  }
  // Wall seconds since the last restart() or lapSeconds(), and the next lap starts now (the CPU
  // origin stays where restart() put it).
  double lapSeconds() {
    const auto now = std::chrono::steady_clock::now();
    const double lap = std::chrono::duration<double>(now - wall0_).count();
    wall0_ = now;
    return lap;
  }

private:
  std::chrono::steady_clock::time_point wall0_;
  double cpu0_ = 0.0;
  bool cpu_ = true;
};

} // namespace dem
