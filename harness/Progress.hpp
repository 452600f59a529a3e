// Progress: the one-line progress report on stderr for long runs (design.md): simulated time,
// steps per second and the estimated time left. Silent for the first `delay` seconds of wall
// time, so short runs print nothing; then refreshes the line at most once per second
// (carriage return on a terminal, a new line every 10 s otherwise, so logs stay readable).
#pragma once

#include "harness/Output.hpp"

#include <cstddef>
#include <string>

namespace harness {

class Progress {
public:
  Progress(std::string label, std::size_t totalSteps, double delaySeconds = 2.0);
  // Call every step or every few steps; cheap when no line is due.
  void update(std::size_t step, double simulatedTime);
  void finish(); // ends the line if one was printed

private:
  std::string label_;
  std::size_t total_;
  double delay_;
  double lastPrint_ = -1e9;
  bool printed_ = false;
  bool terminal_;
  Stopwatch clock_;
};

} // namespace harness
