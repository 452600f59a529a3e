// StageProfile: an optional split of the coupled step's cost into its sub-stages (issue 13), for
// the benchmarks: wall seconds (steady clock) and process CPU seconds (all threads) of each stage,
// summed over steps. Off by default: Solver::step() then times only its four components
// (componentSeconds) with the wall clock. On, each lap reads the process CPU clock too (a system
// call, ~3 us: Stopwatch.hpp), about 30 us per step, against the >= 10 ms of a coupled step.
#pragma once

#include "dem/Stopwatch.hpp"

#include <array>
#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace lbm {

enum class Stage : int {
  Halo,            // the slab halo exchange (MPI only)
  Geometry,        // which nodes changed side, the link lists (Mapping*.cpp)
  CoverRefill,     // covered nodes' momentum and ledger, uncovered nodes refilled
  Ledger,          // the ledger spread over a particle's link nodes
  BounceParticles, // particle links: bounce-back, momentum exchange, mass shift
  ForceSum,        // per-sphere exchange sums into the force and torque arrays
  BounceWalls,     // static wall links
  Sweep,           // collide and stream
  Open,            // open planes
  Count
};

inline const char* stageName(Stage s) {
  static const char* names[] = {"halo",      "geometry",     "cover_refill", "ledger", "bounce_particles",
                                "force_sum", "bounce_walls", "sweep",        "open"};
  return names[static_cast<int>(s)];
}

class StageProfile {
public:
  struct Time {
    double wall = 0.0, cpu = 0.0;
  };
  void enable(bool on) { on_ = on; }
  bool enabled() const { return on_; }
  // Starts a step's first lap.
  void start() {
    if (!on_)
      return;
    wall0_ = std::chrono::steady_clock::now();
    cpu0_ = dem::processCpuSeconds();
  }
  // Ends the lap of stage s; the next lap starts now.
  void lap(Stage s) {
    if (!on_)
      return;
    const auto now = std::chrono::steady_clock::now();
    const double cpu = dem::processCpuSeconds();
    Time& t = times_[static_cast<int>(s)];
    t.wall += std::chrono::duration<double>(now - wall0_).count();
    t.cpu += cpu - cpu0_;
    wall0_ = now;
    cpu0_ = cpu;
  }
  std::vector<std::pair<std::string, Time>> times() const {
    std::vector<std::pair<std::string, Time>> r;
    for (int k = 0; k < static_cast<int>(Stage::Count); ++k)
      r.emplace_back(stageName(static_cast<Stage>(k)), times_[k]);
    return r;
  }

private:
  bool on_ = false;
  std::chrono::steady_clock::time_point wall0_;
  double cpu0_ = 0.0;
  std::array<Time, static_cast<int>(Stage::Count)> times_{};
};

} // namespace lbm
